// acos and atan2 by the polynomial approximations of Abramowitz & Stegun, Handbook of
// Mathematical Functions (1964), 4.4.46 (acos on [0, 1], |error| <= 2e-8) and 4.4.49
// (atan on [0, 1], |error| <= 2e-8 for the reduced argument; 1e-5 in 4.4.47 is the short form).
// For table lookups in hot loops (the gridded sky's interpolation), where libm's
// correctly rounded versions cost several times more and an error of 2e-8 rad moves a
// bilinear weight by far less than the tables' own precision.
#pragma once

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {

// acos(x) in [0, π] for x in [-1, 1] (clamped); A&S 4.4.46: sqrt(1 − x)·Σ a_k x^k for x ≥ 0.
inline double polynomialAcos(double x) {
  const double a = std::min(1.0, std::abs(x));
  const double p = 1.5707963050 +
                   a * (-0.2145988016 +
                        a * (0.0889789874 +
                             a * (-0.0501743046 +
                                  a * (0.0308918810 + a * (-0.0170881256 + a * (0.0066700901 + a * -0.0012624911))))));
  const double r = std::sqrt(1 - a) * p;
  return x >= 0 ? r : kPi - r;
}

// atan(y / x) in (−π, π], the quadrant from the signs as std::atan2 (but +π, not −π, for
// y = −0 and x < 0); 0 for (0, 0).
// A&S 4.4.49 on t = min/max of |x|, |y| in [0, 1]: t·(1 + Σ a_2k t^2k).
inline double polynomialAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double largest = std::max(ax, ay);
  const double t = std::min(ax, ay) / (largest > 0 ? largest : 1.0), s = t * t;  // branch-free: loops vectorize
  double r =
      t *
      (1 + s * (-0.3333314528 +
                s * (0.1999355085 +
                     s * (-0.1420889944 +
                          s * (0.1065626393 +
                               s * (-0.0752896400 + s * (0.0429096138 + s * (-0.0161657367 + s * 0.0028662257))))))));
  if (ay > ax) r = kPi / 2 - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

}  // namespace plenoscene
