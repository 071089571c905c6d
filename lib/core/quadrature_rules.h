// The zenith rules of the sky quadrature by their scene-file names (accuracy.sky.rule,
// docs/scene-format.md §8). A new rule is its case in makeQuadrature (quadrature.cpp) and
// one line in quadratureRules() (quadrature_rules.cpp).
#pragma once

#include "core/quadrature.h"
#include "core/registry.h"

namespace plenoscene {

// "rectangle", "trapezoid", "gauss".
const Registry<QuadratureRule>& quadratureRules();

}  // namespace plenoscene
