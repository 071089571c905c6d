// Direct-sun irradiance on every facet, formula (2):
//   E_dir = F · τd(θs) · E0 · cos θs'
// θs: sun zenith in the world (the atmosphere's path); θs': sun angle to the facet
// normal; F from one shadow ray toward the sun per facet that faces it.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

namespace plenoscene {

// A facet whose shadow ray `filter` leaves out is lit (F = 1) without a ray.
SpectralField computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, StageStats& stats,
                                      const RayFilter* filter = nullptr);

}  // namespace plenoscene
