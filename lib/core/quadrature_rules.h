// The sky rules by their scene-file names (accuracy.sky.rule, docs/scene-format.md §8):
// the product rules, whose zenith rule is a one-dimensional rule of quadrature.h, the
// cosine-weighted Fibonacci lattice, and error control to a tolerance (the default). A
// new product rule is its case in makeQuadrature (quadrature.cpp) and one line in
// quadratureRules() and skyRules() (quadrature_rules.cpp).
#pragma once

#include "core/quadrature.h"
#include "core/registry.h"

namespace plenoscene {

enum class SkyMethod {
  ProductRule,     // n_θ zenith nodes by a QuadratureRule × n_φ periodic azimuth nodes
  Lattice,         // the cosine-weighted Fibonacci lattice, one fixed set of N directions
  ErrorControlled  // stratified random pairs per facet, refined until the estimated error meets the tolerance
};

struct SkyRule {
  SkyMethod method = SkyMethod::ErrorControlled;
  QuadratureRule zenith = QuadratureRule::GaussLegendre;  // of a product rule

  bool operator==(const SkyRule& o) const {
    return method == o.method && (method != SkyMethod::ProductRule || zenith == o.zenith);
  }
};

// The zenith rules of the product rules: "rectangle", "trapezoid", "gauss".
const Registry<QuadratureRule>& quadratureRules();

// Every sky rule: the product rules, "fibonacci" and "adaptive".
const Registry<SkyRule>& skyRules();

}  // namespace plenoscene
