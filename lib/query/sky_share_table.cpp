#include "query/sky_share_table.h"

#include "core/units.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

constexpr std::size_t kCheckRays = 24;
constexpr std::size_t kMostDistinctAltitudes = 8;
constexpr double kSameAltitude_m = 1e-6;
constexpr std::size_t kMaxZenithNodes = 257, kMaxAzimuthNodes = 512;

// Four nodes along one axis and their weights.
struct Stencil {
  std::size_t node[4] = {0, 0, 0, 0};
  double weight[4] = {0, 1, 0, 0};
};

// Catmull–Rom (cubic, interpolating) at x in node units on n nodes. `periodic` wraps node
// n onto node 0; otherwise a node beyond an end is extrapolated linearly from the last two
// (v₋₁ = 2v₀ − v₁), which keeps the end cells second-order.
Stencil catmullRom(double x, std::size_t n, bool periodic) {
  Stencil s;
  if (n == 1) return s;
  const double base = std::floor(x);
  long i = static_cast<long>(base);
  double t = x - base;
  const long N = static_cast<long>(n);
  if (!periodic && i >= N - 1) i = N - 2, t = 1;
  if (!periodic && i < 0) i = 0, t = 0;
  const double t2 = t * t, t3 = t2 * t;
  const double w[4] = {0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t),
                       0.5 * (t3 - t2)};
  for (int k = 0; k < 4; ++k) {
    s.node[k] = static_cast<std::size_t>(periodic ? (((i - 1 + k) % N) + N) % N : i - 1 + k);
    s.weight[k] = w[k];
  }
  if (periodic) return s;
  if (i == 0) {  // node −1 = 2·node 0 − node 1
    s.node[0] = 0, s.weight[0] = 0;
    s.weight[1] += 2 * w[0], s.weight[2] -= w[0];
  }
  if (i + 2 > N - 1) {  // node N = 2·node N−1 − node N−2
    s.node[3] = static_cast<std::size_t>(N - 1), s.weight[3] = 0;
    s.weight[2] += 2 * w[3], s.weight[1] -= w[3];
  }
  return s;
}

// The node of `nodes` (increasing) nearest x.
Stencil nearest(const std::vector<double>& nodes, double x) {
  Stencil s;
  const auto upper = std::lower_bound(nodes.begin(), nodes.end(), x);
  std::size_t i = static_cast<std::size_t>(upper - nodes.begin());
  if (i == nodes.size() || (i > 0 && x - nodes[i - 1] < nodes[i] - x)) --i;
  s.node[1] = i;
  return s;
}

double azimuthOf(const Vec3d& d) {
  const double phi = std::atan2(d.y, d.x);
  return phi < 0 ? phi + 2 * kPi : phi;
}

}  // namespace

Vec3d SkyShareTable::Grid::direction(std::size_t z, std::size_t p) const {
  const double t = zenith == 1 ? 0 : static_cast<double>(z) / static_cast<double>(zenith - 1);
  return directionFromAngles(zenithLow_rad + (zenithHigh_rad - zenithLow_rad) * t * (2 - t),
                             2 * kPi * static_cast<double>(p) / static_cast<double>(azimuth));
}

void SkyShareTable::Grid::at(double altitude_m, const Vec3d& direction, std::size_t C, double* share) const {
  const Stencil a = nearest(altitudes_m, altitude_m);
  double t = 0;  // θ = low + (high − low)·t(2 − t)
  if (zenith > 1) {
    const double theta = std::acos(std::clamp(direction.z, -1.0, 1.0));
    t = 1 - std::sqrt(std::max(0.0, 1 - (theta - zenithLow_rad) / (zenithHigh_rad - zenithLow_rad)));
  }
  const Stencil z = catmullRom(t * static_cast<double>(zenith - 1), zenith, false);
  const Stencil p = catmullRom(azimuthOf(direction) / (2 * kPi) * static_cast<double>(azimuth), azimuth, true);
  std::fill_n(share, C, 0.0);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) {
        const double w = a.weight[i] * z.weight[j] * p.weight[k];
        if (w == 0) continue;
        const double* v = &values[((a.node[i] * zenith + z.node[j]) * azimuth + p.node[k]) * C];
        for (std::size_t c = 0; c < C; ++c) share[c] += w * v[c];
      }
    }
  }
}

SkyShareTable::SkyShareTable(const Atmosphere& atmosphere, const Vec3d& localToWorld_m, std::size_t count,
                             const std::function<SkyRayGeometry(std::size_t)>& rayOf,
                             std::vector<std::size_t> channels, double tolerance, std::size_t callBudget)
    : localToWorld_m_(localToWorld_m), channels_(std::move(channels)) {
  quality_.tolerance = tolerance;
  if (count == 0) return;
  Grid coarse = count > callBudget ? firstGrid(count, rayOf) : Grid{};
  // The first grid and its refinement: 5 × 8 and 9 × 16 nodes per altitude.
  const std::size_t firstCalls = kCheckRays + coarse.altitudes_m.size() * (40 + 144);
  if (coarse.altitudes_m.empty() || firstCalls > callBudget) {
    directCalls_ = &atmosphere;
    quality_.direct = true;
    quality_.atmosphereCalls = count;
    return;
  }
  std::vector<SkyRayGeometry> checks;
  const std::size_t checkCount = std::min(kCheckRays, count);
  for (std::size_t k = 0; k < checkCount; ++k) checks.push_back(rayOf((k * count) / checkCount));
  std::vector<std::vector<double>> reference(checks.size());
  tbb::parallel_for(std::size_t{0}, checks.size(), [&](std::size_t k) { reference[k] = direct(atmosphere, checks[k]); });
  quality_.checkedRays = checks.size();
  quality_.atmosphereCalls = checks.size();

  fill(atmosphere, coarse);
  Grid fine = refined(coarse);
  fill(atmosphere, fine);
  double previousError = 0;  // of the grid before `coarse`
  for (;;) {
    // Richardson: the fine grid's error is the coarse one's times the last observed ratio
    // (a quarter, second order, before there is one), with Roache's (1994) safety factor
    // 1.25 of a three-grid estimate.
    const double coarseError = refinementError(coarse, fine);
    const double ratio = previousError > 0 ? std::min(1.0, coarseError / previousError) : 0.25;
    quality_.largestError = std::max(1.25 * coarseError * ratio, checkError(fine, checks, reference));
    const Grid next = refined(fine);
    const std::size_t nextCalls = next.altitudes_m.size() * next.zenith * next.azimuth;
    if (quality_.largestError <= tolerance || quality_.atmosphereCalls + nextCalls > callBudget ||
        next.zenith > kMaxZenithNodes || next.azimuth > kMaxAzimuthNodes) {
      break;
    }
    previousError = coarseError;
    coarse = std::move(fine);
    fine = next;
    fill(atmosphere, fine);
  }
  grid_ = std::move(fine);
  quality_.altitudeNodes = static_cast<int>(grid_.altitudes_m.size());
  quality_.zenithNodes = static_cast<int>(grid_.zenith);
  quality_.azimuthNodes = static_cast<int>(grid_.azimuth);
}

SkyShareTable::Grid SkyShareTable::firstGrid(std::size_t count,
                                             const std::function<SkyRayGeometry(std::size_t)>& rayOf) {
  std::vector<double> altitudes(count);
  double cosLow = 1, cosHigh = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const SkyRayGeometry ray = rayOf(i);
    altitudes[i] = ray.sensor_m.z;
    cosLow = std::min(cosLow, ray.direction.z), cosHigh = std::max(cosHigh, ray.direction.z);
  }
  std::sort(altitudes.begin(), altitudes.end());
  altitudes.erase(std::unique(altitudes.begin(), altitudes.end(),
                              [](double a, double b) { return b - a < kSameAltitude_m; }),
                  altitudes.end());
  if (altitudes.size() > kMostDistinctAltitudes) return Grid{};
  Grid grid;
  grid.altitudes_m = altitudes;
  grid.zenithLow_rad = std::acos(std::clamp(cosHigh, -1.0, 1.0));
  grid.zenithHigh_rad = std::acos(std::clamp(cosLow, -1.0, 1.0));
  grid.zenith = grid.zenithHigh_rad - grid.zenithLow_rad > 1e-12 ? 5 : 1;
  grid.azimuth = 8;
  return grid;
}

// Every interval of both direction axes halved: the nodes of `grid` are every other node of the result.
SkyShareTable::Grid SkyShareTable::refined(const Grid& grid) {
  Grid next = grid;
  next.values.clear();
  if (grid.zenith > 1) next.zenith = 2 * grid.zenith - 1;
  next.azimuth = 2 * grid.azimuth;
  return next;
}

void SkyShareTable::fill(const Atmosphere& atmosphere, Grid& grid) {
  const std::size_t C = channels_.size(), Z = grid.zenith, P = grid.azimuth, nodes = grid.altitudes_m.size() * Z * P;
  grid.values.assign(nodes * C, 0.0);
  tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
    const std::size_t a = node / (Z * P), z = (node / P) % Z, p = node % P;
    const std::vector<double> share =
        direct(atmosphere, {Vec3d(0, 0, grid.altitudes_m[a]), grid.direction(z, p)});
    std::copy(share.begin(), share.end(), grid.values.begin() + static_cast<std::ptrdiff_t>(node * C));
  });
  quality_.atmosphereCalls += nodes;
}

// The largest |Δshare| of `coarse` at the nodes of `fine`, its refinement.
double SkyShareTable::refinementError(const Grid& coarse, const Grid& fine) const {
  const std::size_t C = channels_.size(), Z = fine.zenith, P = fine.azimuth, nodes = fine.altitudes_m.size() * Z * P;
  std::vector<double> errors(nodes, 0.0);
  tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
    const std::size_t a = node / (Z * P), z = (node / P) % Z, p = node % P;
    std::vector<double> share(C);
    coarse.at(fine.altitudes_m[a], fine.direction(z, p), C, share.data());
    for (std::size_t c = 0; c < C; ++c) errors[node] = std::max(errors[node], std::abs(share[c] - fine.values[node * C + c]));
  });
  return *std::max_element(errors.begin(), errors.end());
}

double SkyShareTable::checkError(const Grid& grid, const std::vector<SkyRayGeometry>& checks,
                                 const std::vector<std::vector<double>>& reference) const {
  const std::size_t C = channels_.size();
  std::vector<double> share(C);
  double largest = 0;
  for (std::size_t k = 0; k < checks.size(); ++k) {
    grid.at(checks[k].sensor_m.z, checks[k].direction, C, share.data());
    for (std::size_t c = 0; c < C; ++c) largest = std::max(largest, std::abs(share[c] - reference[k][c]));
  }
  return largest;
}

std::vector<double> SkyShareTable::direct(const Atmosphere& atmosphere, const SkyRayGeometry& ray) const {
  // Above the origin: the atmospheres are horizontally uniform, and there the ray's direction
  // is measured from the vertical of the sky model.
  const std::vector<double> all =
      atmosphere.skyShareAbove(Vec3d(0, 0, ray.sensor_m.z + localToWorld_m_.z), ray.direction);
  std::vector<double> share(channels_.size());
  for (std::size_t c = 0; c < channels_.size(); ++c) share[c] = all[channels_[c]];
  return share;
}

void SkyShareTable::at(const SkyRayGeometry& ray, double* share) const {
  if (directCalls_) {
    const std::vector<double> called = direct(*directCalls_, ray);
    std::copy(called.begin(), called.end(), share);
    return;
  }
  grid_.at(ray.sensor_m.z, ray.direction, channels_.size(), share);
}

}  // namespace plenoscene
