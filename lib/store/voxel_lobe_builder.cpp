#include "store/voxel_lobe_builder.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

struct Part {
  std::uint64_t key;  // the voxel's packed coordinates, for sorting
  std::uint32_t facet;
  float area;
};

std::uint64_t packed(const std::array<std::int32_t, 3>& v) {
  const auto u = [](std::int32_t x) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(x + (1 << 20))) & 0x1FFFFF;
  };
  return (u(v[0]) << 42) | (u(v[1]) << 21) | u(v[2]);
}

std::array<std::int32_t, 3> voxelOf(const Vec3d& p, double h) {
  return {static_cast<std::int32_t>(std::floor(p.x / h + 0.5)), static_cast<std::int32_t>(std::floor(p.y / h + 0.5)),
          static_cast<std::int32_t>(std::floor(p.z / h + 0.5))};
}

int partsPerEdge(double longestEdge_m, double h) {
  return std::max(1, static_cast<int>(std::ceil(longestEdge_m / (0.5 * h))));
}

double longestEdge(const std::array<Vec3d, 3>& p) {
  return std::sqrt(std::max({(p[1] - p[0]).length2(), (p[2] - p[1]).length2(), (p[0] - p[2]).length2()}));
}

std::array<Vec3d, 3> cornersOf(const Scene& scene, std::size_t f) {
  const auto& t = scene.mesh.triangles[f];
  return {toDouble(scene.mesh.vertices_m[t[0]]), toDouble(scene.mesh.vertices_m[t[1]]),
          toDouble(scene.mesh.vertices_m[t[2]])};
}

// Before anything is allocated: voxel indices within the 21 bits per axis that `packed`
// keeps, and the parts' memory within what the machine has.
void requireBinnable(const Scene& scene, double h) {
  const std::string where = fmt::format("output.store.voxel_size_m = {:g} m", h);
  double parts = 0, farthest = 0;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    if (!scene.facets.valid[f]) continue;
    const std::array<Vec3d, 3> p = cornersOf(scene, f);
    const double m = partsPerEdge(std::min(longestEdge(p), 1e12 * h), h);
    parts += m * m;
    for (const Vec3d& v : p) farthest = std::max({farthest, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  }
  constexpr double kLargestIndex = (1 << 20) - 1;
  if (farthest / h + 0.5 > kLargestIndex) {
    throw InputError(fmt::format("{}: the scene reaches {:g} m from the origin, {:.3g} voxels; expected at most {:g} "
                                 "voxels along each axis (a larger voxel size)",
                                 where, farthest, farthest / h, kLargestIndex));
  }
  requireMemory(parts * 2 * sizeof(Part), where, fmt::format("binning the facets into voxels ({:.3g} parts)", parts));
}


}  // namespace

double defaultVoxelSize(const FacetTable& facets) {
  std::vector<float> areas;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets.valid[f]) areas.push_back(facets.area_m2[f]);
  }
  if (areas.empty()) return 1.0;
  std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
  const double size = 2 * std::sqrt(2.0 * areas[areas.size() / 2]);
  const double scale = std::pow(10.0, std::floor(std::log10(size)) - 2);  // three significant digits
  return std::round(size / scale) * scale;
}

// Each facet is split into m² sub-triangles no longer than half a voxel; each part's area
// goes to the voxel holding its centroid, so a facet larger than a voxel covers all the
// voxels it crosses.
VoxelMembers binFacets(const Scene& scene, double h) {
  requireBinnable(scene, h);
  const FacetTable& facets = scene.facets;
  std::vector<Part> parts;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    const auto [a, b, c] = cornersOf(scene, f);
    const int m = partsPerEdge(longestEdge({a, b, c}), h);
    const float partArea = facets.area_m2[f] / static_cast<float>(m * m);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; i + j < m; ++j) {  // the m² sub-triangles of the barycentric grid
        for (int upside = 0; upside < (i + j + 1 < m ? 2 : 1); ++upside) {
          const double u = (i + (upside ? 2.0 / 3 : 1.0 / 3)) / m, v = (j + (upside ? 2.0 / 3 : 1.0 / 3)) / m;
          const Vec3d p = a + (b - a) * u + (c - a) * v;
          parts.push_back({packed(voxelOf(p, h)), static_cast<std::uint32_t>(f), partArea});
        }
      }
    }
  }
  tbb::parallel_sort(parts.begin(), parts.end(),
                     [](const Part& x, const Part& y) { return x.key != y.key ? x.key < y.key : x.facet < y.facet; });
  VoxelMembers members;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i == 0 || parts[i].key != parts[i - 1].key) {
      members.start.push_back(members.facet.size());
      const std::uint64_t k = parts[i].key;
      members.voxels.push_back({static_cast<std::int32_t>((k >> 42) & 0x1FFFFF) - (1 << 20),
                                static_cast<std::int32_t>((k >> 21) & 0x1FFFFF) - (1 << 20),
                                static_cast<std::int32_t>(k & 0x1FFFFF) - (1 << 20)});
    }
    if (!members.facet.empty() && members.facet.size() > members.start.back() &&
        members.facet.back() == parts[i].facet) {
      members.areaInVoxel.back() += parts[i].area;  // the same facet again in this voxel
    } else {
      members.facet.push_back(parts[i].facet);
      members.areaInVoxel.push_back(parts[i].area);
    }
  }
  members.start.push_back(members.facet.size());
  return members;
}

VoxelSamples sampleVoxel(const Scene& scene, const OutgoingRadiance& radiance, const VoxelMembers& members,
                         std::size_t voxel, const std::vector<Vec3d>& directions) {
  const std::size_t channels = scene.grid.size(), D = directions.size();
  VoxelSamples s{std::vector<float>(D * channels, 0.f), std::vector<float>(D, 0.f)};
  std::vector<float> L(D * channels);
  for (std::uint64_t e = members.start[voxel]; e < members.start[voxel + 1]; ++e) {
    const std::uint32_t f = members.facet[e];
    const Vec3d n = toDouble(scene.facets.normal[f]);
    radiance.toward(f, directions, L.data());
    for (std::size_t d = 0; d < D; ++d) {
      const double projected = members.areaInVoxel[e] * std::max(0.0, n ^ directions[d]);
      if (projected <= 0) continue;
      s.area[d] += static_cast<float>(projected);
      for (std::size_t c = 0; c < channels; ++c)
        s.radiance[d * channels + c] += static_cast<float>(projected) * L[d * channels + c];
    }
  }
  for (std::size_t d = 0; d < D; ++d) {
    if (s.area[d] <= 0) continue;
    for (std::size_t c = 0; c < channels; ++c) s.radiance[d * channels + c] /= s.area[d];
  }
  return s;
}

namespace {

// A voxel's facets that share a material and a normal: their L_vox terms
// a_i max(0, n·ω) Lo_i(ω) sum to max(0, n·ω) Σ a_i Lo_i(ω), which towardSum evaluates at the
// cost of one facet.
struct FacetGroup {
  std::uint32_t material;
  Vec3f normal;
  std::vector<std::uint32_t> facets;
  std::vector<float> areas;
};

std::vector<FacetGroup> groupFacets(const Scene& scene, const VoxelMembers& members, std::size_t voxel) {
  std::vector<FacetGroup> groups;
  for (std::uint64_t e = members.start[voxel]; e < members.start[voxel + 1]; ++e) {
    const std::uint32_t f = members.facet[e];
    const std::uint32_t material = scene.facets.material[f];
    const Vec3f& normal = scene.facets.normal[f];
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const FacetGroup& x) { return x.material == material && x.normal == normal; });
    if (g == groups.end()) g = groups.insert(groups.end(), FacetGroup{material, normal, {}, {}});
    g->facets.push_back(f);
    g->areas.push_back(members.areaInVoxel[e]);
  }
  return groups;
}

// sampleVoxel's L_vox and A, from the voxel's facet groups.
VoxelSamples sampleVoxelByGroups(const Scene& scene, const OutgoingRadiance& radiance, const VoxelMembers& members,
                                 std::size_t voxel, const std::vector<Vec3d>& directions) {
  const std::size_t channels = scene.grid.size(), D = directions.size();
  VoxelSamples s{std::vector<float>(D * channels, 0.f), std::vector<float>(D, 0.f)};
  std::vector<float> L(D * channels);
  for (const FacetGroup& g : groupFacets(scene, members, voxel)) {
    const Vec3d n = toDouble(g.normal);
    double area = 0;
    for (float a : g.areas) area += a;
    radiance.towardSum(g.facets.data(), g.areas.data(), g.facets.size(), directions, L.data());
    for (std::size_t d = 0; d < D; ++d) {
      const double cosine = std::max(0.0, n ^ directions[d]);
      if (!(cosine * area > 0)) continue;
      s.area[d] += static_cast<float>(cosine * area);
      for (std::size_t c = 0; c < channels; ++c)
        s.radiance[d * channels + c] += static_cast<float>(cosine) * L[d * channels + c];
    }
  }
  for (std::size_t d = 0; d < D; ++d) {
    if (s.area[d] <= 0) continue;
    for (std::size_t c = 0; c < channels; ++c) s.radiance[d * channels + c] /= s.area[d];
  }
  return s;
}

}  // namespace

VoxelLobes emptyVoxelLobes(const VoxelMembers& members, std::size_t channels, const LobeBasis& basis,
                           double voxelSize_m) {
  VoxelLobes lobes;
  lobes.voxelSize_m = voxelSize_m;
  lobes.channels = channels;
  lobes.coefficients = basis.size();
  lobes.voxels = members.voxels;
  const std::size_t V = members.voxels.size(), N = basis.size();
  lobes.radiance.assign(V * channels * N, 0.f);
  lobes.area.assign(V * N, 0.f);
  lobes.surfaceArea.assign(V, 0.f);
  return lobes;
}

void fitVoxelLobes(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                   const VoxelMembers& members, WorkRange voxels, VoxelLobes& lobes) {
  const std::size_t N = basis.size(), C = lobes.channels;
  const std::vector<Vec3d>& directions = basis.sampleDirections();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(voxels.begin, voxels.end, 16), [&](const auto& range) {
    const std::vector<float> ones(directions.size(), 1.f);
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      lobes.surfaceArea[v] = 0;
      for (std::uint64_t e = members.start[v]; e < members.start[v + 1]; ++e)
        lobes.surfaceArea[v] += members.areaInVoxel[e];
      const VoxelSamples s = sampleVoxelByGroups(scene, radiance, members, v, directions);
      basis.fit(s.area.data(), ones.data(), &lobes.area[v * N]);
      basis.fit(s.radiance.data(), C, s.area.data(), &lobes.radiance[v * C * N]);
    }
  });
}

VoxelLobes buildVoxelLobes(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                           double voxelSize_m) {
  const VoxelMembers members = binFacets(scene, voxelSize_m);
  VoxelLobes lobes = emptyVoxelLobes(members, scene.grid.size(), basis, voxelSize_m);
  fitVoxelLobes(scene, radiance, basis, members, WorkRange::all(members.voxels.size()), lobes);
  return lobes;
}

}  // namespace plenoscene
