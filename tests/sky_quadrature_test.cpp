// The product rule for the sky integral (irradiance/sky_quadrature.h): its weights
// against the closed-form hemisphere integrals of formula (5).
#include "core/units.h"
#include "irradiance/sky_quadrature.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;

namespace {

SkySampling sampling(QuadratureRule rule, int zenith, int azimuth) {
  return SkySampling::productRule(rule, zenith, azimuth);
}

}  // namespace

TEST_CASE("Sky quadrature: Gauss weights integrate cos(theta) d(omega) to pi to 1e-12", "[sky_quadrature]") {
  // Reference: ∫_hemisphere cos θ dω = 2π ∫₀^{π/2} cos θ sin θ dθ = π, and (the weights
  // carry cos θ dω) ∫ cos θ · cos θ dω = 2π/3, ∫ cos θ · sin²θ cos²φ dω = π/4. The zenith integrands are
  // entire functions of θ, for which 12 Gauss nodes are exact to rounding; the periodic
  // azimuth rule is exact for cos²φ with more than 2 nodes.
  const SkyQuadrature q = SkyQuadrature::make(sampling(QuadratureRule::GaussLegendre, 12, 8));
  REQUIRE(q.size() == 12 * 8);
  double sum = 0, cos2 = 0, x2 = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Vec3d& d = q.localDirections[k];
    REQUIRE(d.length() == Approx(1).epsilon(1e-15));
    REQUIRE(d.z > 0);
    sum += q.weights[k];
    cos2 += q.weights[k] * d.z;
    x2 += q.weights[k] * d.x * d.x;
  }
  CHECK(std::abs(sum - kPi) < 1e-12 * kPi);
  CHECK(std::abs(cos2 - 2 * kPi / 3) < 1e-12);
  CHECK(std::abs(x2 - kPi / 4) < 1e-12);
}

TEST_CASE("Sky quadrature: rectangle and trapezoid weights sum to pi with an h^2 error", "[sky_quadrature]") {
  // Reference: Σw = 2π Σ_i w_i cos θ_i sin θ_i approximates 2π ∫₀^{π/2} sin 2θ / 2 dθ = π.
  // Euler–Maclaurin with f = sin 2θ / 2, f'(π/2) − f'(0) = −2: the midpoint error is
  // ∫f − M ≈ −h²/12 and the trapezoid error ∫f − T ≈ +h²/6, times 2π.
  for (int n : {16, 32, 64}) {
    CAPTURE(n);
    const SkyQuadrature mid = SkyQuadrature::make(sampling(QuadratureRule::Rectangle, n, 3));
    const SkyQuadrature trap = SkyQuadrature::make(sampling(QuadratureRule::Trapezoid, n + 1, 3));
    double sumMid = 0, sumTrap = 0;
    for (double w : mid.weights) sumMid += w;
    for (double w : trap.weights) sumTrap += w;
    const double h = (kPi / 2) / n;
    CHECK(kPi - sumMid == Approx(-2 * kPi * h * h / 12).epsilon(0.01));
    CHECK(kPi - sumTrap == Approx(2 * kPi * h * h / 6).epsilon(0.01));
  }
}

TEST_CASE("Sky quadrature: trapezoid end points carry no directions", "[sky_quadrature]") {
  // Reference: formula (5)'s weight cos θ sin θ vanishes at θ = 0 and θ = π/2, so those
  // trapezoid nodes need no rays. (cos(π/2) evaluates to 6e-17 in floating point, so a
  // test of w_θ <= 0 alone would keep the horizon node: one useless ray per azimuth.)
  const SkyQuadrature trap = SkyQuadrature::make(sampling(QuadratureRule::Trapezoid, 9, 10));
  CHECK(trap.size() == (9 - 2) * 10);
}
