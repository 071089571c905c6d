// The effects planner's settings: the scene's "effects" key (docs/scene-format.md §8c).
// Each effect is decided per run, and per facet where that pays, from cheap conservative
// bounds against one tolerance; "on" and "off" force the decision either way.
#pragma once

#include <string>

namespace plenoscene {

class JsonReader;
struct BackgroundSettings;

enum class EffectMode { Auto, On, Off };

std::string nameOf(EffectMode mode);

struct EffectsSettings {
  double tolerance = 1e-3;                         // what skipping may cost, relative to each facet's E_in
  EffectMode shadows = EffectMode::Auto;           // shadow rays: F of formula (2); off: F = 1
  EffectMode skyView = EffectMode::Auto;           // sky-view rays: V of formula (4); off: V = 1
  EffectMode background = EffectMode::Auto;        // E_bkg, formulas (6)–(12); off: E_bkg = 0
  EffectMode skyViaBackground = EffectMode::Auto;  // the sky part of (6); off: the sun part only
  EffectMode furtherBounces = EffectMode::Auto;    // bounces after the first; off: one bounce
};

// Reads the "effects" object.
EffectsSettings readEffectsSettings(const JsonReader& effects);

// Throws InputError when a forced mode contradicts a key of accuracy.background
// (estimator "none" with background "on", sky_via_background false with "on", a fixed
// bounce count with further_bounces other than "auto").
void checkEffectsAgainstBackground(const EffectsSettings& effects, const BackgroundSettings& background,
                                   const std::string& file);

}  // namespace plenoscene
