#include "generate/town_mesh.h"

#include "core/error.h"
#include "core/units.h"
#include "generate/mesh_patches.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace plenoscene {
namespace {

// Surface area of a spheroid with equatorial semi-axis a and polar semi-axis c (prolate
// for c > a: 2πa²(1 + c/(a e)·asin e), e² = 1 − a²/c²; oblate: 2πa²(1 + (1 − e²)/e·atanh e),
// e² = 1 − c²/a²), used only to share out the facet budget.
double spheroidArea(double a, double c) {
  if (std::abs(c - a) < 1e-9 * a) return 4 * kPi * a * a;
  if (c > a) {
    const double e = std::sqrt(1 - a * a / (c * c));
    return 2 * kPi * a * a * (1 + c / (a * e) * std::asin(e));
  }
  const double e = std::sqrt(1 - c * c / (a * a));
  return 2 * kPi * a * a * (1 + (1 - e * e) / e * std::atanh(e));
}

Vec3d at(double x, double y, double z) { return {x, y, z}; }

// Walls, gables and roof of one building, each with a share of the budget at `facetArea`.
void tessellateBuilding(const Building& b, double facetArea, TriangleMesh& wall, TriangleMesh& roof) {
  double xs[4], ys[4];
  b.corners(xs, ys);
  const double height = b.eave_z - b.base_z;
  for (int k = 0; k < 4; ++k) {  // walls: the footprint is counter-clockwise, so u × up points outward
    const int next = (k + 1) % 4;
    const Vec3d u = at(xs[next] - xs[k], ys[next] - ys[k], 0);
    const auto [nu, nv] = gridCellsFor(u.length() * height / facetArea, u.length(), height);
    appendGridPatch(wall, at(xs[k], ys[k], b.base_z), u, at(0, 0, height), nu, nv);
  }
  const Vec3d c0 = at(xs[0], ys[0], b.eave_z), c1 = at(xs[1], ys[1], b.eave_z), c2 = at(xs[2], ys[2], b.eave_z),
              c3 = at(xs[3], ys[3], b.eave_z);
  if (b.roof == RoofShape::Flat) {
    const auto [nu, nv] = gridCellsFor(b.length_m * b.width_m / facetArea, b.length_m, b.width_m);
    appendGridPatch(roof, c0, c1 - c0, c3 - c0, nu, nv);
    return;
  }
  // Gable: the ridge runs along the length at mid-width; corners 1–2 and 3–0 are the short sides.
  const double rise = b.ridge_z - b.eave_z;
  const Vec3d ridge03 = (c0 + c3) * 0.5 + at(0, 0, rise), ridge12 = (c1 + c2) * 0.5 + at(0, 0, rise);
  const double gableArea = 0.5 * b.width_m * rise;
  appendSubdividedTriangle(wall, c1, c2, ridge12, triangleSubdivisionFor(gableArea / facetArea));
  appendSubdividedTriangle(wall, c3, c0, ridge03, triangleSubdivisionFor(gableArea / facetArea));
  const double slope = std::hypot(0.5 * b.width_m, rise);
  const auto [nu, nv] = gridCellsFor(b.length_m * slope / facetArea, b.length_m, slope);
  appendGridPatch(roof, c0, c1 - c0, ridge03 - c0, nu, nv);
  appendGridPatch(roof, c2, c3 - c2, ridge12 - c2, nu, nv);
}

// Area of everything but the terrain, and the terrain's area less the footprints.
struct AreaBudget {
  double objects_m2 = 0, terrain_m2 = 0;
};

AreaBudget areasOf(const TownLayout& town) {
  AreaBudget a;
  a.terrain_m2 = town.site.area();
  for (const Building& b : town.buildings) {
    a.terrain_m2 -= b.length_m * b.width_m;
    a.objects_m2 += 2 * (b.length_m + b.width_m) * (b.eave_z - b.base_z);
    const double rise = b.ridge_z - b.eave_z;
    a.objects_m2 += b.roof == RoofShape::Flat ? b.length_m * b.width_m
                                              : b.width_m * rise + 2 * b.length_m * std::hypot(0.5 * b.width_m, rise);
  }
  for (const TreeCrown& t : town.trees) a.objects_m2 += spheroidArea(t.radius_m, t.halfHeight_m);
  return a;
}

// Per grid cell (row-major): 1 where its four corners lie inside one building's footprint.
std::vector<std::uint8_t> cellsUnderBuildings(const TownLayout& town, long n) {
  std::vector<std::uint8_t> under(static_cast<std::size_t>(n * n), 0);
  const double h = town.siteSize_m / n;
  const auto gridX = [&](long i) { return town.site.x0 + i * h; };
  const auto gridY = [&](long j) { return town.site.y0 + j * h; };
  for (const Building& b : town.buildings) {
    double xs[4], ys[4];
    b.corners(xs, ys);
    const long i0 = std::max(0L, static_cast<long>(std::floor((*std::min_element(xs, xs + 4) - town.site.x0) / h)));
    const long i1 = std::min(n - 1, static_cast<long>(std::ceil((*std::max_element(xs, xs + 4) - town.site.x0) / h)));
    const long j0 = std::max(0L, static_cast<long>(std::floor((*std::min_element(ys, ys + 4) - town.site.y0) / h)));
    const long j1 = std::min(n - 1, static_cast<long>(std::ceil((*std::max_element(ys, ys + 4) - town.site.y0) / h)));
    for (long j = j0; j <= j1; ++j) {
      for (long i = i0; i <= i1; ++i) {
        if (b.footprintContains(gridX(i), gridY(j)) && b.footprintContains(gridX(i + 1), gridY(j)) &&
            b.footprintContains(gridX(i), gridY(j + 1)) && b.footprintContains(gridX(i + 1), gridY(j + 1))) {
          under[static_cast<std::size_t>(j * n + i)] = 1;
        }
      }
    }
  }
  return under;
}

long countOf(const std::vector<std::uint8_t>& flags) { return std::accumulate(flags.begin(), flags.end(), 0L); }

// The grid size whose kept cells give about `facets` terrain triangles.
long terrainGridFor(const TownLayout& town, double facets) {
  long n = std::max(2L, std::lround(std::sqrt(facets / 2)));
  for (int iteration = 0; iteration < 4; ++iteration) {
    const long removed = countOf(cellsUnderBuildings(town, n));
    n = std::max(2L, std::lround(std::sqrt(facets / 2 + removed)));
  }
  return n;
}

// Keeps only the vertices the triangles use, in order of first use.
void dropUnusedVertices(TriangleMesh& mesh) {
  std::vector<std::uint32_t> newIndex(mesh.vertices.size(), ~0u);
  std::vector<Vec3d> kept;
  for (auto& t : mesh.triangles) {
    for (std::uint32_t& v : t) {
      if (newIndex[v] == ~0u) {
        newIndex[v] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(mesh.vertices[v]);
      }
      v = newIndex[v];
    }
  }
  mesh.vertices = std::move(kept);
}

void tessellateTerrain(const TownLayout& town, const TerrainRelief& relief, long n, TownMesh& out) {
  const double h = town.siteSize_m / n;
  out.gridCells = n;
  out.cell_m = h;
  const AxisRectangle& field = town.sportsGround;
  // The field's cells: grid lines inside the nominal rectangle, where the relief is flat.
  const long fi0 = static_cast<long>(std::ceil((field.x0 - town.site.x0) / h - 1e-9));
  const long fi1 = static_cast<long>(std::floor((field.x1 - town.site.x0) / h + 1e-9));
  const long fj0 = static_cast<long>(std::ceil((field.y0 - town.site.y0) / h - 1e-9));
  const long fj1 = static_cast<long>(std::floor((field.y1 - town.site.y0) / h + 1e-9));
  out.sportsGround = {town.site.x0 + fi0 * h, town.site.y0 + fj0 * h, town.site.x0 + fi1 * h, town.site.y0 + fj1 * h};
  const std::vector<std::uint8_t> under = cellsUnderBuildings(town, n);
  out.cellsUnderBuildings = countOf(under);
  TriangleMesh grid;
  for (long j = 0; j <= n; ++j) {
    for (long i = 0; i <= n; ++i) {
      const double x = town.site.x0 + i * h, y = town.site.y0 + j * h;
      grid.vertices.emplace_back(x, y, relief.height(x, y));
    }
  }
  TriangleMesh& soil = out.byMaterial[std::size_t(TownMaterial::Soil)];
  TriangleMesh& grass = out.byMaterial[std::size_t(TownMaterial::Grass)];
  soil.vertices = grid.vertices;
  grass.vertices = grid.vertices;
  const auto vertex = [&](long i, long j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (long j = 0; j < n; ++j) {
    for (long i = 0; i < n; ++i) {
      if (under[static_cast<std::size_t>(j * n + i)]) continue;
      const bool inField = i >= fi0 && i < fi1 && j >= fj0 && j < fj1;
      TriangleMesh& m = inField ? grass : soil;
      m.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      m.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
  dropUnusedVertices(soil);
  dropUnusedVertices(grass);
}

}  // namespace

const char* nameOf(TownMaterial material) {
  switch (material) {
    case TownMaterial::Soil: return "soil";
    case TownMaterial::Grass: return "grass";
    case TownMaterial::Wall: return "wall";
    case TownMaterial::Roof: return "roof";
    case TownMaterial::Canopy: return "canopy";
  }
  return "";
}

std::size_t TownMesh::facetCount() const {
  std::size_t n = 0;
  for (const TriangleMesh& m : byMaterial) n += m.triangleCount();
  return n;
}

// Walls, roofs and crowns at `targetFacets` over the whole town; their triangle count.
std::size_t tessellateObjects(const TownLayout& town, long targetFacets, TownMesh& out) {
  const AreaBudget areas = areasOf(town);
  const double facetArea = (areas.objects_m2 + areas.terrain_m2) / static_cast<double>(targetFacets);
  TriangleMesh& wall = out.byMaterial[std::size_t(TownMaterial::Wall)];
  TriangleMesh& roof = out.byMaterial[std::size_t(TownMaterial::Roof)];
  TriangleMesh& canopy = out.byMaterial[std::size_t(TownMaterial::Canopy)];
  for (const Building& b : town.buildings) tessellateBuilding(b, facetArea, wall, roof);
  for (const TreeCrown& t : town.trees) {
    const long m = spheroidBandsFor(spheroidArea(t.radius_m, t.halfHeight_m) / facetArea);
    appendSpheroid(canopy, at(t.x, t.y, t.centre_z), t.radius_m, t.halfHeight_m, m);
  }
  return wall.triangleCount() + roof.triangleCount() + canopy.triangleCount();
}

// The terrain keeps at least a quarter of the facets.
bool leavesTerrain(std::size_t objects, long targetFacets) {
  return static_cast<double>(objects) <= 0.75 * static_cast<double>(targetFacets);
}

// The smallest count from `from` up whose objects leave the terrain its quarter (the objects'
// tessellation grows more slowly than the count, so the iteration stops).
long leastFacetsFor(const TownLayout& town, long from) {
  long n = from;
  for (int step = 0; step < 64; ++step) {
    TownMesh trial;
    const std::size_t objects = tessellateObjects(town, n, trial);
    if (leavesTerrain(objects, n)) return n;
    n = std::max(n + 1, static_cast<long>(std::ceil(static_cast<double>(objects) / 0.75)));
  }
  return n;
}

TownMesh tessellateTown(const TownLayout& town, const TerrainRelief& relief, long targetFacets) {
  TownMesh out;
  const std::size_t objects = tessellateObjects(town, targetFacets, out);
  if (!leavesTerrain(objects, targetFacets)) {
    throw InputError(fmt::format("--facets: {} facets are too few for this site: its {} buildings and {} crowns "
                                 "take {} and the terrain needs a quarter, so the site needs --facets {} or more (or a "
                                 "smaller --site-size)",
                                 targetFacets, town.buildings.size(), town.trees.size(), objects,
                                 leastFacetsFor(town, targetFacets)));
  }
  const double terrainFacets = static_cast<double>(targetFacets) - static_cast<double>(objects);
  tessellateTerrain(town, relief, terrainGridFor(town, terrainFacets), out);
  for (std::size_t m = 0; m < kTownMaterialCount; ++m) {
    out.byMaterial[m].materialOfTriangle.assign(out.byMaterial[m].triangleCount(), static_cast<std::uint32_t>(m));
  }
  return out;
}

}  // namespace plenoscene
