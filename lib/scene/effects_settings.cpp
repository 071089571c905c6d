#include "scene/effects_settings.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "scene/scene.h"

namespace plenoscene {
namespace {

EffectMode readMode(const JsonReader& e, const std::string& key) {
  const std::string mode = e.string(key, "auto");
  if (mode == "auto") return EffectMode::Auto;
  if (mode == "on") return EffectMode::On;
  if (mode == "off") return EffectMode::Off;
  e.fail(key, "\"auto\", \"on\" or \"off\"");
  return EffectMode::Auto;
}

}  // namespace

std::string nameOf(EffectMode mode) {
  switch (mode) {
    case EffectMode::Auto: return "auto";
    case EffectMode::On: return "on";
    case EffectMode::Off: return "off";
  }
  return "auto";
}

EffectsSettings readEffectsSettings(const JsonReader& e) {
  EffectsSettings s;
  s.tolerance = e.numberInRange("tolerance", 1e-12, 1, s.tolerance);
  s.shadows = readMode(e, "shadows");
  s.skyView = readMode(e, "sky_view");
  s.background = readMode(e, "background");
  s.skyViaBackground = readMode(e, "sky_via_background");
  s.furtherBounces = readMode(e, "further_bounces");
  e.finish();
  return s;
}

void checkEffectsAgainstBackground(const EffectsSettings& effects, const BackgroundSettings& background,
                                   const std::string& file) {
  const auto conflict = [&](const std::string& effect, const std::string& accuracyKey) {
    throw InputError(file + ": /effects/" + effect + ": contradicts /accuracy/background/" + accuracyKey +
                     " (give one of them)");
  };
  if (effects.background == EffectMode::On && background.estimator == BackgroundSettings::Estimator::None) {
    conflict("background", "estimator");
  }
  if (effects.skyViaBackground == EffectMode::On && !background.skyViaBackground) {
    conflict("sky_via_background", "sky_via_background");
  }
  if (effects.furtherBounces != EffectMode::Auto && background.bounces > 0) conflict("further_bounces", "bounces");
}

}  // namespace plenoscene
