// LocalFrame::fromNormal (core/local_frame.h): a right-handed orthonormal frame whose
// zenith is the normal and whose East follows world East (METHOD.md §1).
#include "core/direction.h"
#include "core/local_frame.h"
#include "core/units.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace plenoscene;

namespace {

// `tolerance`: 1e-12 in general. Within a small angle α of ±x, East is world East minus
// its normal component, (1 − n_x², …), and 1 − n_x² = sin²α loses 1e-16 to cancellation,
// so East tilts out of the tangent plane by up to 1e-16/α: 1e-10 at the 1e-6 rad
// threshold of the fallback branch.
void requireRightHandedOrthonormal(const LocalFrame& f, const Vec3d& n, double tolerance) {
  // Reference: definition of a right-handed orthonormal basis: unit vectors, pairwise
  // orthogonal, east × north = normal.
  CAPTURE(n.x, n.y, n.z);
  CHECK((f.normal - n).length() < 1e-15);
  CHECK(f.east.length() == Approx(1).epsilon(1e-12));
  CHECK(f.north.length() == Approx(1).epsilon(1e-12));
  CHECK(std::abs(f.east ^ f.north) < tolerance);
  CHECK(std::abs(f.east ^ f.normal) < tolerance);
  CHECK(std::abs(f.north ^ f.normal) < tolerance);
  CHECK(((f.east % f.north) - f.normal).length() < tolerance);
  // Round trip local → world → local.
  const Vec3d v(0.3, -0.5, 0.81);
  CHECK((f.localFromWorld(f.worldFromLocal(v)) - v).length() < tolerance);
}

}  // namespace

TEST_CASE("LocalFrame::fromNormal is right-handed orthonormal for random normals and the axes", "[local_frame]") {
  std::vector<Vec3d> normals = {{1, 0, 0},
                                {-1, 0, 0},
                                {0, 1, 0},
                                {0, -1, 0},
                                {0, 0, 1},
                                {0, 0, -1},
                                // within 1e-7 rad of ±x: the fallback branch
                                Vec3d(1, 1e-7, 0).normalized(),
                                Vec3d(-1, 0, 1e-7).normalized(),
                                // just outside the fallback threshold
                                Vec3d(1, 0, 2e-6).normalized()};
  std::mt19937 random(12345);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 1000; ++i) {
    Vec3d v(gauss(random), gauss(random), gauss(random));
    normals.push_back(v.normalized());
  }
  for (const Vec3d& n : normals) {
    const double alpha = std::sqrt(n.y * n.y + n.z * n.z);  // sine of the angle to ±x
    const double tolerance = alpha > 0 && alpha < 1e-4 ? 2e-16 / std::max(alpha, 1e-6) + 1e-12 : 1e-12;
    requireRightHandedOrthonormal(LocalFrame::fromNormal(n), n, tolerance);
  }
}

TEST_CASE("LocalFrame of an upward normal is world East, North, Up", "[local_frame]") {
  // Reference: METHOD.md §1 — for a horizontal facet the local azimuth is the world
  // azimuth from East counter-clockwise toward North.
  const LocalFrame up = LocalFrame::fromNormal({0, 0, 1});
  CHECK((up.east - Vec3d(1, 0, 0)).length() < 1e-15);
  CHECK((up.north - Vec3d(0, 1, 0)).length() < 1e-15);
  // A direction at azimuth 90° in the facet frame points to world North.
  const Vec3d d = up.worldFromLocal(directionFromAngles(radiansFromDegrees(30), radiansFromDegrees(90)));
  CHECK(d.x == Approx(0).margin(1e-15));
  CHECK(d.y == Approx(std::sin(radiansFromDegrees(30))).epsilon(1e-14));
  // East stays in the plane spanned by world East and the normal when it can (header).
  const Vec3d n = Vec3d(0.3, 0.4, 0.5).normalized();
  const LocalFrame f = LocalFrame::fromNormal(n);
  CHECK(std::abs(f.east ^ (Vec3d(1, 0, 0) % n)) < 1e-12);
  CHECK((f.east ^ Vec3d(1, 0, 0)) > 0);
}
