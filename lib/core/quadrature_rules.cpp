#include "core/quadrature_rules.h"

namespace plenoscene {

const Registry<QuadratureRule>& quadratureRules() {
  static const Registry<QuadratureRule> rules = [] {
    Registry<QuadratureRule> r("zenith rules", "scene file: /accuracy/sky/rule");
    r.add("rectangle", "composite midpoint rule, θ_i = (i + ½)·90°/n", QuadratureRule::Rectangle);
    r.add("trapezoid", "composite trapezoid rule including both end points, n ≥ 2", QuadratureRule::Trapezoid);
    r.add("gauss", "n-point Gauss–Legendre rule", QuadratureRule::GaussLegendre);
    return r;
  }();
  return rules;
}

const Registry<SkyRule>& skyRules() {
  static const Registry<SkyRule> rules = [] {
    Registry<SkyRule> r("sky rules", "scene file: /accuracy/sky/rule");
    for (const auto& e : quadratureRules().entries()) {
      r.add(e.name, "product rule: " + e.doc + " in zenith × periodic azimuth", {SkyMethod::ProductRule, e.value});
    }
    r.add("fibonacci", "one cosine-weighted Fibonacci lattice of N directions for every facet", {SkyMethod::Lattice});
    r.add("adaptive", "per facet, randomised lattices refined until the estimated error meets the tolerance",
          {SkyMethod::ErrorControlled});
    return r;
  }();
  return rules;
}

QuadratureRule quadratureRuleFromName(const std::string& name) {
  return quadratureRules().get(name, "quadrature rule");
}

std::string nameOf(QuadratureRule rule) { return quadratureRules().nameOf(rule); }

}  // namespace plenoscene
