// What leaving an effect out can cost: the effects planner's bounds (docs/scene-format.md
// §8c), largest over facets and channels.
#pragma once

#include <limits>

namespace plenoscene {

struct EffectBound {
  double absolute = 0;  // W m-2 nm-1
  // bound / E, E what the facet receives without the effect; +inf where E = 0 and the bound is not.
  double relative = 0;
  bool rigorous = true;  // false where a bound rests on a sampled maximum (directional BRFs)

  // Takes one facet and channel into account.
  void include(double bound, double received) {
    if (!(bound > 0)) return;
    absolute = bound > absolute ? bound : absolute;
    const double r = received > 0 ? bound / received : std::numeric_limits<double>::infinity();
    relative = r > relative ? r : relative;
  }
  void include(const EffectBound& other) {
    absolute = other.absolute > absolute ? other.absolute : absolute;
    relative = other.relative > relative ? other.relative : relative;
    rigorous = rigorous && other.rigorous;
  }
  bool below(double tolerance) const { return relative < tolerance; }
};

}  // namespace plenoscene
