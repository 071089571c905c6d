#include "atmosphere/sunward_columns.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

constexpr double kBelowSurface_m = 1000;
constexpr double kScaleHeightsAbove = 30;  // the air column left above is e^-30 of the whole
constexpr double kFirstStep_m = 50;
constexpr double kStepGrowth = 1.04;
constexpr double kLargestStepInOzone_m = 200;  // below 4 widths above the ozone peak (its column bends)
constexpr double kSmallestColumn = 1e-300;     // ln is taken of max(column, this)

// Weights of the polynomial through x[0..n) at `at` (Lagrange).
template <int n>
void lagrangeWeights(const double* x, double at, double* w) {
  for (int i = 0; i < n; ++i) {
    w[i] = 1;
    for (int j = 0; j < n; ++j) {
      if (j != i) w[i] *= (at - x[j]) / (x[i] - x[j]);
    }
  }
}

// The sun's zenith angle at a point whose upward vertical is `up` (unit), accurate near 0.
double zenithAngle(const Vec3d& up, const Vec3d& towardSun) {
  return std::atan2((up % towardSun).length(), up ^ towardSun);
}

}  // namespace

SunwardColumns::SunwardColumns(const SlantPath& slant, const Vec3d& towardSun_world)
    : slant_(slant), towardSun_(towardSun_world) {
  const double sunZenith = zenithAngle(Vec3d(0, 0, 1), towardSun_);
  centreAngle_rad_ = std::max(sunZenith, kAngleStep_rad);
  if (centreAngle_rad_ + kAngleStep_rad > kLowestSunZenith_rad) return;
  const VerticalProfiles& p = slant.profiles();
  const double lowest = p.surfaceAltitude_m - kBelowSurface_m;
  const double largestScaleHeight_m = std::max({p.airScaleHeight_m, p.aerosolScaleHeight_m, p.waterScaleHeight_m});
  const double highest = p.surfaceAltitude_m + kScaleHeightsAbove * largestScaleHeight_m;
  const double ozoneTop = p.ozonePeakAltitude_m + 4 * p.ozoneLayerWidth_m;
  for (double h = lowest, step = kFirstStep_m;; h += step) {
    altitude_m_.push_back(h);
    step = h < ozoneTop ? std::min(step * kStepGrowth, kLargestStepInOzone_m) : step * kStepGrowth;
    if (h + 1.5 * step > highest) break;  // the last interval: from half a step to 1.5 steps
  }
  altitude_m_.push_back(highest);
  // Directions at the three angles, in the vertical plane of the sun (any plane at the zenith).
  const Vec3d horizontal(towardSun_.x, towardSun_.y, 0);
  const Vec3d across = horizontal.length() > 1e-12 ? horizontal.normalized() : Vec3d(1, 0, 0);
  std::array<Vec3d, 3> directions;
  for (int j = 0; j < 3; ++j) {
    const double theta = centreAngle_rad_ + (j - 1) * kAngleStep_rad;
    directions[static_cast<std::size_t>(j)] = across * std::sin(theta) + Vec3d(0, 0, std::cos(theta));
    lnCosine_[j] = std::log(std::cos(theta));
  }
  lnColumns_.assign(altitude_m_.size() * 12, 0.0);
  // Isolated: path() builds this lazily, possibly from inside a parallel loop over paths.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(std::size_t{0}, altitude_m_.size() * 3, [&](std::size_t n) {
      const Vec3d point(0, 0, altitude_m_[n / 3] - p.surfaceAltitude_m);  // on the origin's vertical
      const Columns c =
          slant_.columns(point, directions[n % 3], std::numeric_limits<double>::infinity(), nullptr, kCoarseSpacing);
      double* out = &lnColumns_[n * 4];
      out[0] = std::log(std::max(c.air, kSmallestColumn));
      out[1] = std::log(std::max(c.aerosol, kSmallestColumn));
      out[2] = std::log(std::max(c.water, kSmallestColumn));
      out[3] = std::log(std::max(c.ozone, kSmallestColumn));
    });
  });
}

bool SunwardColumns::at(const Vec3d& world_m, Columns& out) const {
  if (empty()) return false;
  const double h = slant_.altitude_m(world_m);
  if (!(h >= altitude_m_.front() && h <= altitude_m_.back())) return false;
  const double R = SlantPath::kEarthRadius_m + slant_.profiles().surfaceAltitude_m;
  const Vec3d up = Vec3d(world_m.x, world_m.y, world_m.z + R).normalized();
  const double lnCosine = std::log(std::min(1.0, up ^ towardSun_));  // falls as the angle grows
  if (!(lnCosine <= lnCosine_[0] && lnCosine >= lnCosine_[2])) return false;
  double wAngle[3];
  lagrangeWeights<3>(lnCosine_, lnCosine, wAngle);
  const std::size_t n = altitude_m_.size();
  const std::size_t upper =
      static_cast<std::size_t>(std::upper_bound(altitude_m_.begin(), altitude_m_.end(), h) - altitude_m_.begin());
  const std::size_t first = std::min(n - 4, upper < 2 ? 0 : upper - 2);
  double wAltitude[4];
  lagrangeWeights<4>(&altitude_m_[first], h, wAltitude);
  double ln[4] = {0, 0, 0, 0};
  for (int m = 0; m < 4; ++m) {
    for (int j = 0; j < 3; ++j) {
      const double w = wAltitude[m] * wAngle[j];
      const double* v = &lnColumns_[((first + static_cast<std::size_t>(m)) * 3 + static_cast<std::size_t>(j)) * 4];
      for (int c = 0; c < 4; ++c) ln[c] += w * v[c];
    }
  }
  out.air = std::exp(ln[0]), out.aerosol = std::exp(ln[1]), out.water = std::exp(ln[2]), out.ozone = std::exp(ln[3]);
  return true;
}

}  // namespace plenoscene
