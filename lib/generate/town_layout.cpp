#include "generate/town_layout.h"

#include "core/error.h"
#include "core/units.h"
#include "generate/random_stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

constexpr double kStreetGap_m = 3;      // between building footprints' bounding circles
constexpr double kTreeClearance_m = 1;  // between a crown and anything else
constexpr double kSiteMargin_m = 2;     // between any object and the site's edge
constexpr double kFoundation_m = 0.5;   // walls reach this far below the lowest ground
constexpr double kFieldBlend_m = 8;     // the relief returns over this distance around the field

struct Disc {
  double x, y, r;
};

bool overlaps(const Disc& a, const Disc& b, double gap) { return std::hypot(a.x - b.x, a.y - b.y) < a.r + b.r + gap; }

bool insideSite(const Disc& d, const AxisRectangle& site) {
  return d.x - d.r >= site.x0 + kSiteMargin_m && d.x + d.r <= site.x1 - kSiteMargin_m &&
         d.y - d.r >= site.y0 + kSiteMargin_m && d.y + d.r <= site.y1 - kSiteMargin_m;
}

// The lowest ground over a building's footprint, from a 9 × 9 grid of samples.
double lowestGround(const Building& b, const TerrainRelief& relief) {
  double lowest = INFINITY;
  const double c = std::cos(b.rotation_rad), s = std::sin(b.rotation_rad);
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      const double u = (i / 8.0 - 0.5) * b.length_m, v = (j / 8.0 - 0.5) * b.width_m;
      lowest = std::min(lowest, relief.height(b.x + c * u - s * v, b.y + s * u + c * v));
    }
  }
  return lowest;
}

AxisRectangle placeSportsGround(const AxisRectangle& site, double siteSize, RandomStream& random) {
  const double length = std::min(60.0, 0.375 * siteSize), width = 0.6 * length;
  const double margin = 10;
  if (siteSize < length + 2 * margin)
    throw InputError(fmt::format("a site of {} m is too small for a sports ground", siteSize));
  const double cx = random.uniform(site.x0 + margin + length / 2, site.x1 - margin - length / 2);
  const double cy = random.uniform(site.y0 + margin + width / 2, site.y1 - margin - width / 2);
  return {cx - length / 2, cy - width / 2, cx + length / 2, cy + width / 2};
}

}  // namespace

void Building::corners(double xs[4], double ys[4]) const {
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  const double us[4] = {-0.5, 0.5, 0.5, -0.5}, vs[4] = {-0.5, -0.5, 0.5, 0.5};
  for (int k = 0; k < 4; ++k) {
    const double u = us[k] * length_m, v = vs[k] * width_m;
    xs[k] = x + c * u - s * v;
    ys[k] = y + s * u + c * v;
  }
}

bool Building::footprintContains(double px, double py) const {
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  const double u = c * (px - x) + s * (py - y), v = -s * (px - x) + c * (py - y);
  return std::abs(u) <= 0.5 * length_m && std::abs(v) <= 0.5 * width_m;
}

TownLayout placeTown(const TownOptions& options, TerrainRelief& relief) {
  TownLayout town;
  const double L = options.siteSize_m;
  town.siteSize_m = L;
  town.site = {-L / 2, -L / 2, L / 2, L / 2};
  RandomStream random(splitMix64Hash(options.seed));
  town.sportsGround = placeSportsGround(town.site, L, random);
  relief.flatten(town.sportsGround, kFieldBlend_m);

  const double hectares = L * L / 1e4;
  const auto buildingCount = static_cast<std::size_t>(std::lround(options.buildingsPerHectare * hectares));
  const auto treeCount = static_cast<std::size_t>(std::lround(options.treesPerHectare * hectares));
  const double streetAngle = random.uniform(0, kPi / 2);  // the town's street grid
  std::vector<Disc> buildingDiscs;
  for (std::size_t attempt = 0; town.buildings.size() < buildingCount && attempt < 400 * buildingCount; ++attempt) {
    Building b;
    b.length_m = random.uniform(8, 18);
    b.width_m = std::min(b.length_m, random.uniform(6, 12));
    b.rotation_rad = streetAngle + (random.uniform() < 0.5 ? 0 : kPi / 2) + radiansFromDegrees(random.uniform(-5, 5));
    b.x = random.uniform(town.site.x0, town.site.x1);
    b.y = random.uniform(town.site.y0, town.site.y1);
    const Disc disc{b.x, b.y, 0.5 * std::hypot(b.length_m, b.width_m)};
    const double storeys = std::floor(random.uniform(1, 5));  // 1 to 4, 3 m each
    const bool gable = random.uniform() < 0.6;
    const double pitch = radiansFromDegrees(random.uniform(25, 40));
    if (!insideSite(disc, town.site) || town.sportsGround.distanceTo(b.x, b.y) < disc.r + kStreetGap_m) continue;
    if (std::any_of(buildingDiscs.begin(), buildingDiscs.end(),
                    [&](const Disc& o) { return overlaps(disc, o, kStreetGap_m); })) {
      continue;
    }
    const double ground = lowestGround(b, relief);
    b.base_z = ground - kFoundation_m;
    b.eave_z = ground + 3 * storeys;
    b.roof = gable ? RoofShape::Gable : RoofShape::Flat;
    b.ridge_z = gable ? b.eave_z + 0.5 * b.width_m * std::tan(pitch) : b.eave_z;
    town.buildings.push_back(b);
    buildingDiscs.push_back(disc);
  }
  std::vector<Disc> treeDiscs;
  for (std::size_t attempt = 0; town.trees.size() < treeCount && attempt < 400 * treeCount; ++attempt) {
    TreeCrown t;
    t.radius_m = random.uniform(1.5, 3.5);
    t.halfHeight_m = t.radius_m * random.uniform(1.1, 1.6);
    t.x = random.uniform(town.site.x0, town.site.x1);
    t.y = random.uniform(town.site.y0, town.site.y1);
    const double trunk = random.uniform(1.5, 3.5);
    const Disc disc{t.x, t.y, t.radius_m};
    if (!insideSite(disc, town.site) || town.sportsGround.distanceTo(t.x, t.y) < disc.r + kTreeClearance_m) continue;
    const auto clash = [&](const Disc& o) { return overlaps(disc, o, kTreeClearance_m); };
    if (std::any_of(buildingDiscs.begin(), buildingDiscs.end(), clash) ||
        std::any_of(treeDiscs.begin(), treeDiscs.end(), clash)) {
      continue;
    }
    t.centre_z = relief.height(t.x, t.y) + trunk + t.halfHeight_m;
    town.trees.push_back(t);
    treeDiscs.push_back(disc);
  }
  return town;
}

}  // namespace plenoscene
