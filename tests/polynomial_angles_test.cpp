// The polynomial acos and atan2 (core/polynomial_angles.h) against libm's correctly rounded
// std::acos and std::atan2, the reference; Abramowitz & Stegun 4.4.46 and 4.4.49 state
// |error| <= 2e-8 rad, allowed here with the double rounding of the evaluation on top.
#include "core/polynomial_angles.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;

TEST_CASE("Polynomial angles: acos within 2e-8 rad of std::acos over [-1, 1]", "[polynomial_angles]") {
  double largest = 0;
  for (int i = -100000; i <= 100000; ++i) {
    const double x = i / 100000.0;
    largest = std::max(largest, std::abs(polynomialAcos(x) - std::acos(x)));
  }
  CHECK(largest < 2.5e-8);
  CHECK(largest > 0);                     // an approximation, not libm itself
  CHECK(polynomialAcos(1.0000001) == 0);  // clamped, as the sky's rounding may need
  CHECK(polynomialAcos(-1.0000001) == Approx(kPi).margin(2.5e-8));
}

TEST_CASE("Polynomial angles: atan2 within 2e-8 rad of std::atan2 in every quadrant", "[polynomial_angles]") {
  double largest = 0;
  for (int i = 0; i < 200000; ++i) {
    const double angle = -kPi + (i + 0.5) * (2 * kPi / 200000);
    for (double radius : {1e-9, 1.0, 1e6}) {
      const double x = radius * std::cos(angle), y = radius * std::sin(angle);
      largest = std::max(largest, std::abs(polynomialAtan2(y, x) - std::atan2(y, x)));
    }
  }
  CHECK(largest < 2.5e-8);
  // The axes, exactly as std::atan2 gives them.
  CHECK(polynomialAtan2(0, 1) == 0);
  CHECK(polynomialAtan2(1, 0) == Approx(kPi / 2).margin(1e-15));
  CHECK(polynomialAtan2(0, -1) == Approx(kPi).margin(1e-15));
  CHECK(polynomialAtan2(-1, 0) == Approx(-kPi / 2).margin(1e-15));
  CHECK(polynomialAtan2(0, 0) == 0);
}
