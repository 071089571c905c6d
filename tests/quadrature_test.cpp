// One-dimensional quadrature rules (core/quadrature.h) against exact integrals of
// polynomials and the textbook error terms of each rule.
#include "core/error.h"
#include "core/quadrature.h"
#include "core/units.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace plenoscene;

namespace {

double integrate(const Quadrature1D& q, int degree) {
  double sum = 0;
  for (std::size_t i = 0; i < q.nodes.size(); ++i) sum += q.weights[i] * std::pow(q.nodes[i], degree);
  return sum;
}

// ∫_a^b x^k dx = (b^{k+1} − a^{k+1}) / (k + 1).
double exactMonomial(int degree, double a, double b) {
  return (std::pow(b, degree + 1) - std::pow(a, degree + 1)) / (degree + 1);
}

double factorial(int n) { return std::tgamma(n + 1.0); }

}  // namespace

TEST_CASE("Gauss-Legendre with n nodes integrates polynomials of degree <= 2n-1 exactly", "[quadrature]") {
  // Reference: ∫ x^k dx in closed form; Gauss–Legendre is exact up to degree 2n−1
  // (Abramowitz & Stegun 25.4.29). Intervals chosen so that no integral is zero.
  for (const auto& [a, b] : {std::pair{0.0, 1.0}, std::pair{-0.3, 1.7}, std::pair{0.0, kPi / 2}}) {
    for (int n : {1, 2, 3, 4, 5, 6, 8, 12, 20}) {
      const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, n, a, b);
      REQUIRE(q.nodes.size() == static_cast<std::size_t>(n));
      for (int k = 0; k <= 2 * n - 1; ++k) {
        CAPTURE(a, b, n, k);
        const double exact = exactMonomial(k, a, b);
        CHECK(integrate(q, k) == Approx(exact).epsilon(1e-13));
      }
    }
  }
}

TEST_CASE("Gauss-Legendre is not exact at degree 2n: the error is the A&S 25.4.30 remainder", "[quadrature]") {
  // Reference: Abramowitz & Stegun 25.4.30 on [a, b]:
  //   ∫f − Σ w f(x_i) = (b−a)^{2n+1} (n!)^4 / ((2n+1) ((2n)!)^3) · f^{(2n)}(ξ),
  // and for f = x^{2n}, f^{(2n)} = (2n)! everywhere. The remainder is positive and large
  // enough against rounding for n <= 8 on [0, 1].
  for (int n = 1; n <= 8; ++n) {
    const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, n, 0.0, 1.0);
    const double remainder =
        std::pow(factorial(n), 4) / ((2 * n + 1) * std::pow(factorial(2 * n), 3)) * factorial(2 * n);
    const double error = exactMonomial(2 * n, 0, 1) - integrate(q, 2 * n);
    CAPTURE(n, error, remainder);
    CHECK(error > 0);
    CHECK(error == Approx(remainder).epsilon(1e-6));
  }
}

TEST_CASE("Gauss-Legendre nodes are increasing, inside the interval and symmetric", "[quadrature]") {
  // Reference: the roots of P_n are simple, lie in (−1, 1) and are symmetric about 0; the
  // weights are positive and sum to b − a (degree 0 exactness).
  for (int n : {1, 2, 7, 16, 64}) {
    const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, n, 2.0, 5.0);
    CAPTURE(n);
    CHECK(std::is_sorted(q.nodes.begin(), q.nodes.end()));
    for (int i = 0; i < n; ++i) {
      CHECK(q.nodes[i] > 2.0);
      CHECK(q.nodes[i] < 5.0);
      CHECK(q.weights[i] > 0);
      CHECK(q.nodes[i] - 2.0 == Approx(5.0 - q.nodes[n - 1 - i]).margin(1e-13));
      CHECK(q.weights[i] == Approx(q.weights[n - 1 - i]).epsilon(1e-13));
    }
  }
  // n = 2: nodes ±1/√3 on [−1, 1], weights 1 (A&S Table 25.4).
  const Quadrature1D two = makeQuadrature(QuadratureRule::GaussLegendre, 2, -1.0, 1.0);
  CHECK(two.nodes[1] == Approx(1 / std::sqrt(3.0)).epsilon(1e-15));
  CHECK(two.weights[0] == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("Rectangle (midpoint) and trapezoid rules: exact for lines, h^2 error term for x^2", "[quadrature]") {
  // Reference: composite midpoint error ∫f − M = (b−a) h² f''/24, composite trapezoid
  // error ∫f − T = −(b−a) h² f''/12 (Euler–Maclaurin); both exact for f'' = 0, and exact
  // equalities for a quadratic, whose higher derivatives vanish.
  const double a = 0.5, b = 2.5;
  for (int n : {2, 3, 10, 37}) {
    CAPTURE(n);
    const Quadrature1D mid = makeQuadrature(QuadratureRule::Rectangle, n, a, b);
    const Quadrature1D trap = makeQuadrature(QuadratureRule::Trapezoid, n, a, b);
    const double hMid = (b - a) / n, hTrap = (b - a) / (n - 1);
    CHECK(integrate(mid, 1) == Approx(exactMonomial(1, a, b)).epsilon(1e-14));
    CHECK(integrate(trap, 1) == Approx(exactMonomial(1, a, b)).epsilon(1e-14));
    CHECK(exactMonomial(2, a, b) - integrate(mid, 2) == Approx((b - a) * hMid * hMid * 2 / 24).epsilon(1e-10));
    CHECK(exactMonomial(2, a, b) - integrate(trap, 2) == Approx(-(b - a) * hTrap * hTrap * 2 / 12).epsilon(1e-10));
    // The trapezoid rule includes both end points.
    CHECK(trap.nodes.front() == a);
    CHECK(trap.nodes.back() == Approx(b).epsilon(1e-15));
  }
}

TEST_CASE("Periodic rule integrates cos(k phi) over a period exactly for k < n, not for k = n", "[quadrature]") {
  // Reference: ∫₀^{2π} cos kφ dφ = 2π for k = 0 and 0 otherwise. With nodes (j + ½)h,
  // h = 2π/n, Σ_j cos(k(j+½)h) vanishes for 0 < k < n, while for k = n every term is
  // cos((2j+1)π) = −1 and the rule returns −2π (aliasing of the mode n onto the mode 0).
  for (int n : {1, 4, 30}) {
    const Quadrature1D q = makePeriodicQuadrature(n, 0.0, 2 * kPi);
    for (int k = 0; k <= n; ++k) {
      double sum = 0;
      for (std::size_t i = 0; i < q.nodes.size(); ++i) sum += q.weights[i] * std::cos(k * q.nodes[i]);
      CAPTURE(n, k);
      const double expected = k == 0 ? 2 * kPi : (k == n ? -2 * kPi : 0.0);
      CHECK(sum == Approx(expected).margin(1e-12));
    }
  }
}

TEST_CASE("Quadrature input errors", "[quadrature]") {
  // Reference: the header's contract (n >= 1, n >= 2 for the trapezoid rule).
  REQUIRE_THROWS_AS(makeQuadrature(QuadratureRule::GaussLegendre, 0, 0, 1), InputError);
  REQUIRE_THROWS_AS(makeQuadrature(QuadratureRule::Rectangle, 0, 0, 1), InputError);
  REQUIRE_THROWS_WITH(makeQuadrature(QuadratureRule::Trapezoid, 1, 0, 1), Catch::Contains("at least 2"));
  REQUIRE_THROWS_WITH(quadratureRuleFromName("simpson"), Catch::Contains("simpson"));
  CHECK(quadratureRuleFromName("gauss") == QuadratureRule::GaussLegendre);
  CHECK(quadratureRuleFromName(nameOf(QuadratureRule::Trapezoid)) == QuadratureRule::Trapezoid);
}
