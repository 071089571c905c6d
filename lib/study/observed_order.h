// The observed order of convergence p of a sequence of (cost, error) pairs, from the
// least-squares slope of log |error| against log cost: error ∝ cost^-p. Pairs with a
// zero error (exact to rounding) or cost ≤ 0 are left out.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace plenoscene {

// Nothing when fewer than two pairs remain or their costs are all equal.
std::optional<double> observedOrder(const std::vector<std::pair<double, double>>& costAndError);

}  // namespace plenoscene
