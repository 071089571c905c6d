#include "core/quadrature.h"

#include "core/error.h"
#include "core/units.h"

#include <cmath>

namespace plenoscene {
namespace {

// Nodes on [-1, 1] by Newton's iteration on P_n from the Chebyshev-like initial guess
// cos(π(i + 3/4)/(n + 1/2)); weights 2 / ((1 − x²) P_n'(x)²) (Abramowitz & Stegun 25.4.29).
Quadrature1D gaussLegendreOnUnitInterval(int n) {
  Quadrature1D q;
  q.nodes.resize(n);
  q.weights.resize(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;  // Bonnet's recursion for P_n(x)
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      // p1 = P_n(x), p0 = P_{n-1}(x)
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2 / ((1 - x * x) * derivative * derivative);
    q.nodes[i] = -x;
    q.nodes[n - 1 - i] = x;
    q.weights[i] = w;
    q.weights[n - 1 - i] = w;
  }
  return q;
}

}  // namespace

Quadrature1D makeQuadrature(QuadratureRule rule, int n, double a, double b) {
  const int minimum = rule == QuadratureRule::Trapezoid ? 2 : 1;
  if (n < minimum) {
    throw InputError("quadrature rule '" + nameOf(rule) + "' needs at least " + std::to_string(minimum) +
                     " nodes, got " + std::to_string(n));
  }
  Quadrature1D q;
  const double length = b - a;
  switch (rule) {
    case QuadratureRule::Rectangle: return makePeriodicQuadrature(n, a, b);
    case QuadratureRule::Trapezoid: {
      const double h = length / (n - 1);
      for (int i = 0; i < n; ++i) {
        q.nodes.push_back(a + i * h);
        q.weights.push_back((i == 0 || i == n - 1) ? h / 2 : h);
      }
      return q;
    }
    case QuadratureRule::GaussLegendre: {
      q = gaussLegendreOnUnitInterval(n);
      for (int i = 0; i < n; ++i) {
        q.nodes[i] = a + (q.nodes[i] + 1) * length / 2;
        q.weights[i] *= length / 2;
      }
      return q;
    }
  }
  return q;
}

Quadrature1D makePeriodicQuadrature(int n, double a, double b) {
  if (n < 1) throw InputError("a quadrature needs at least 1 node, got " + std::to_string(n));
  Quadrature1D q;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    q.nodes.push_back(a + (i + 0.5) * h);
    q.weights.push_back(h);
  }
  return q;
}

}  // namespace plenoscene
