// The background estimators of formulas (6)–(12) by their scene-file names
// (accuracy.background.estimator, docs/scene-format.md §8b). The irradiance stage builds
// the transport matrix the chosen estimator names (irradiance/background_irradiance.h).
#pragma once

#include "core/registry.h"
#include "scene/scene.h"

namespace plenoscene {

// "gathering", "exact", "none".
const Registry<BackgroundSettings::Estimator>& backgroundEstimators();

}  // namespace plenoscene
