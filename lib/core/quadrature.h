// One-dimensional quadrature rules on an interval [a, b]: nodes and weights such that
// ∫_a^b f(x) dx ≈ Σ w_i f(x_i). The sky integral (5) is a product of two such rules.
#pragma once

#include <string>
#include <vector>

namespace plenoscene {

enum class QuadratureRule {
  Rectangle,     // composite midpoint rule; error O(h²) for smooth f
  Trapezoid,     // composite trapezoid rule (end points included); error O(h²)
  GaussLegendre  // n-point Gauss–Legendre; exact for polynomials of degree ≤ 2n−1
};

struct Quadrature1D {
  std::vector<double> nodes;
  std::vector<double> weights;
};

// Throws InputError for n < 1 (n < 2 for the trapezoid rule).
Quadrature1D makeQuadrature(QuadratureRule rule, int n, double a, double b);

// Equally spaced nodes a + (i + ½)h with equal weights: for a periodic integrand over a
// full period this is the trapezoid rule, which converges spectrally.
Quadrature1D makePeriodicQuadrature(int n, double a, double b);

// By the names of quadratureRules() (core/quadrature_rules.h); InputError for another name.
QuadratureRule quadratureRuleFromName(const std::string& name);
std::string nameOf(QuadratureRule rule);

}  // namespace plenoscene
