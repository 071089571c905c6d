// The share of the ground's sky radiance (Atmosphere::skyShareAbove, sky_share.h) that the
// sensors of one query see along their rays that go up and meet no surface. A direct call
// integrates single scattering along two rays from the top of the atmosphere (0.3–0.5 ms
// with the built-in sky), and an image can have a million sky rays.
//
// The atmospheres are horizontally uniform: the share is taken above the origin, at the
// sensor's altitude, for the ray's world direction. A query whose sky rays come from at
// most 8 altitudes (a pinhole; a pushbroom) and outnumber its call budget has it
// tabulated, per altitude, on a grid of zenith angle θ over the sky rays' range [θ₀, θ₁] ×
// azimuth over the full circle, even in t where θ = θ₀ + (θ₁ − θ₀)·t(2 − t): the intervals
// shrink toward the horizon, where the share varies fastest (the last is (θ₁ − θ₀)/(n − 1)²
// for n nodes), and the grid is smooth through the zenith, where one in cos θ is not. It is
// read by Catmull–Rom splines. Both axes' intervals are halved while the error exceeds the
// tolerance and the call budget allows; the error is the larger of a Richardson estimate
// (the previous grid's error at the new nodes, times the ratio the last halving achieved,
// ¼ after one, times Roache's safety factor 1.25) and the kept grid's error at 24 of the
// query's sky rays, checked against
// direct calls. It is |Δshare|, the error of the sky radiance seen relative to the ground's;
// quality() states what was reached (the query warns above the tolerance). Other queries
// (point lists, sensors at more than 8 altitudes, a budget too small for the first grids)
// call the atmosphere for each sky ray.
// Shared read-only once built; at() is thread-safe.
#pragma once

#include "atmosphere/atmosphere.h"

#include <functional>
#include <vector>

namespace plenoscene {

struct SkyRayGeometry {
  Vec3d sensor_m;   // local frame
  Vec3d direction;  // unit, going up
};

struct SkyShareQuality {
  bool direct = false;  // every sky ray's share called for, none tabulated
  int altitudeNodes = 0, zenithNodes = 0, azimuthNodes = 0;
  std::size_t atmosphereCalls = 0;  // building and checking
  std::size_t checkedRays = 0;
  double largestError = 0;  // |Δshare| over the check rays and channels
  double tolerance = 0;
};

class SkyShareTable {
 public:
  // `rayOf(i)`, i < count: the query's sky rays. `localToWorld_m` is added to local points
  // before the atmosphere sees them.
  SkyShareTable(const Atmosphere& atmosphere, const Vec3d& localToWorld_m, std::size_t count,
                const std::function<SkyRayGeometry(std::size_t)>& rayOf, std::vector<std::size_t> channels,
                double tolerance, std::size_t callBudget);

  // The share for the table's channels into share[c].
  void at(const SkyRayGeometry& ray, double* share) const;
  const SkyShareQuality& quality() const { return quality_; }

 private:
  // Nodes over the sensors' altitudes × zenith angle × azimuth, values [node · channels + c].
  struct Grid {
    std::vector<double> altitudes_m;                // local z, increasing
    double zenithLow_rad = 0, zenithHigh_rad = 0;  // θ₀, θ₁
    std::size_t zenith = 1, azimuth = 1;
    std::vector<double> values;
    Vec3d direction(std::size_t zenithNode, std::size_t azimuthNode) const;
    // At the nearest altitude node, Catmull–Rom in t and azimuth.
    void at(double altitude_m, const Vec3d& direction, std::size_t channels, double* share) const;
  };
  // Without altitudes when the sky rays come from more than 8.
  Grid firstGrid(std::size_t count, const std::function<SkyRayGeometry(std::size_t)>& rayOf);
  static Grid refined(const Grid& grid);
  void fill(const Atmosphere& atmosphere, Grid& grid);
  double refinementError(const Grid& coarse, const Grid& fine) const;
  double checkError(const Grid& grid, const std::vector<SkyRayGeometry>& checks,
                    const std::vector<std::vector<double>>& reference) const;
  std::vector<double> direct(const Atmosphere& atmosphere, const SkyRayGeometry& ray) const;

  const Atmosphere* directCalls_ = nullptr;  // set when every ray's share is called for
  Vec3d localToWorld_m_;
  std::vector<std::size_t> channels_;
  Grid grid_;
  SkyShareQuality quality_;
};

}  // namespace plenoscene
