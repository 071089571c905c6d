// Configuration factors against Howell's catalogue (J. R. Howell, A Catalog of Radiation
// Heat Transfer Configuration Factors, 3rd ed.; factor B-3: differential element parallel
// to a rectangle, normal through a corner).
#include "irradiance/form_factor.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;

namespace {

// Howell B-3: F = (1/2π)[A/√(1+A²)·atan(B/√(1+A²)) + B/√(1+B²)·atan(A/√(1+B²))], A = a/c, B = b/c.
double howellParallelRectangle(double a, double b, double c) {
  const double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * M_PI);
}

}  // namespace

TEST_CASE("the contour form factor of a rectangle over an element at its corner is Howell's B-3", "[form_factor]") {
  const Vec3d p(0, 0, 0), n(0, 0, 1);
  for (const auto& [a, b, c] : {std::tuple{1.0, 1.0, 1.0}, {2.0, 0.5, 1.0}, {3.0, 4.0, 0.25}, {0.1, 0.2, 5.0}}) {
    // The rectangle [0, a] × [0, b] at height c, as two triangles.
    const Vec3d v00(0, 0, c), v10(a, 0, c), v11(a, b, c), v01(0, b, c);
    const double F = differentialAreaToTriangle(p, n, v00, v10, v11) + differentialAreaToTriangle(p, n, v00, v11, v01);
    CHECK(F == Approx(howellParallelRectangle(a, b, c)).epsilon(1e-12));
  }
}

TEST_CASE("the point form converges to the contour form as the source is subdivided", "[form_factor]") {
  // 1 m × 1 m at 1 m, split into m × m squares of two triangles each (Howell B-3 = 0.1385).
  const Vec3d p(0, 0, 0), n(0, 0, 1), down(0, 0, -1);
  const double reference = howellParallelRectangle(1, 1, 1);
  double previousError = INFINITY;
  for (int m : {2, 4, 8, 16, 32}) {
    double F = 0;
    const double h = 1.0 / m;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        F += differentialAreaToSmallFacet(p, n, Vec3d((i + 0.5) * h, (j + 0.5) * h, 1), down, h * h);
      }
    }
    const double error = std::abs(F - reference);
    CHECK(error < previousError / 3);  // midpoint rule: error falls as h²
    previousError = error;
  }
  CHECK(previousError < 1e-4 * reference);
}

TEST_CASE("a triangle below the element's plane is clipped away, one straddling it is cut", "[form_factor]") {
  const Vec3d p(0, 0, 0), n(0, 0, 1);
  CHECK(differentialAreaToTriangle(p, n, {0, 0, -1}, {1, 0, -1}, {0, 1, -1}) == 0.0);
  // A vertical square x ∈ [0, 1], y = 1, z ∈ [−1, 1] facing the element (normal −y): only
  // its upper half is seen. Reference: a second estimator, the double integral of
  // cos θp cos θs / (π r²) over the upper half by a 1000 × 1000 midpoint rule.
  const double whole = differentialAreaToTriangle(p, n, {0, 1, -1}, {1, 1, -1}, {1, 1, 1}) +
                       differentialAreaToTriangle(p, n, {0, 1, -1}, {1, 1, 1}, {0, 1, 1});
  const int m = 1000;
  const double h = 1.0 / m;
  double integral = 0;
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < m; ++k) {
      const Vec3d q((i + 0.5) * h, 1, (k + 0.5) * h);
      const double r2 = q.length2(), r = std::sqrt(r2);
      integral += (q.z / r) * (q.y / r) / (M_PI * r2) * h * h;
    }
  }
  CHECK(whole == Approx(integral).epsilon(1e-5));
}

TEST_CASE("an edge through the element contributes nothing and stays finite", "[form_factor]") {
  // A triangle sharing the element's point as a vertex, in the element's upper half-space.
  const double F = differentialAreaToTriangle({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 1}, {0, 1, 1});
  CHECK(std::isfinite(F));
  CHECK(F > 0);
  CHECK(F < 1);
}
