#include "irradiance/sky_lattice.h"

#include "core/error.h"
#include "core/units.h"
#include "irradiance/cosine_weighted_lattice.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace plenoscene {
namespace {

// Node k of the lattice has u1 = (k + ½)/N: the nodes within `reach` of u1 in u1.
std::pair<int, int> nodesNear(double u1, double reach, int N) {
  const int lo = std::max(0, static_cast<int>(std::floor((u1 - reach) * N - 0.5)));
  const int hi = std::min(N - 1, static_cast<int>(std::ceil((u1 + reach) * N - 0.5)));
  return {lo, hi};
}

// For each cell of a grid uniform in zenith and azimuth whose cells are at most a quarter
// of the node spacing s = √(π/N) on a side, the node of largest cosine to the cell's centre
// among the nodes close in u1 (a node nearest in angle lies within two spacings, so within
// 2 sin 2θ·s + 4s² ≤ 4/√N + 4/N in u1): the search reaches that far.
void buildLookup(SkyQuadrature& q) {
  const int N = static_cast<int>(q.size());
  const double spacing = std::sqrt(kPi / N);
  const int rows = std::max(2, static_cast<int>(std::ceil(2 * kPi / spacing))), columns = 4 * rows;
  const double reach = 4 / std::sqrt(double(N)) + 4.0 / N;
  q.lookupRows = rows;
  q.lookupColumns = columns;
  q.lookup.resize(static_cast<std::size_t>(rows) * columns);
  for (int i = 0; i < rows; ++i) {
    const double theta = (i + 0.5) * (kPi / 2) / rows, u1 = std::sin(theta) * std::sin(theta);
    const auto [lo, hi] = nodesNear(u1, reach, N);
    for (int j = 0; j < columns; ++j) {
      const Vec3d centre = directionFromAngles(theta, (j + 0.5) * 2 * kPi / columns);
      int best = lo;
      for (int k = lo; k <= hi; ++k) {
        if (q.localDirections[k].dot(centre) > q.localDirections[best].dot(centre)) best = k;
      }
      q.lookup[static_cast<std::size_t>(i) * columns + j] = static_cast<std::uint32_t>(best);
    }
  }
}

}  // namespace

SkyQuadrature makeFibonacciSkyQuadrature(int directions) {
  if (directions < 1)
    throw InputError("Fibonacci sky rule: expected at least 1 direction, got " + std::to_string(directions));
  const CosineWeightedLattice lattice(directions);
  SkyQuadrature q;
  q.layout = SkyQuadrature::Layout::Lattice;
  for (int k = 0; k < directions; ++k) {
    q.localDirections.push_back(lattice.direction(k, 0.0, 1.0, 0.0));
    q.weights.push_back(kPi / directions);  // (5): ∫ cos θ dω = π in equal shares
  }
  buildLookup(q);
  return q;
}

std::size_t nearestLatticeNode(const SkyQuadrature& q, const Vec3d& local) {
  const double theta = std::acos(std::clamp(local.z, 0.0, 1.0));
  double phi = std::atan2(local.y, local.x);
  if (phi < 0) phi += 2 * kPi;
  const int i = std::min(q.lookupRows - 1, static_cast<int>(theta / (kPi / 2) * q.lookupRows));
  const int j = std::min(q.lookupColumns - 1, static_cast<int>(phi / (2 * kPi) * q.lookupColumns));
  return q.lookup[static_cast<std::size_t>(i) * q.lookupColumns + j];
}

}  // namespace plenoscene
