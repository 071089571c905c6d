// Sky irradiance on every facet, formula (5), with V from one visibility ray per
// quadrature direction that the sky model covers (directions below the world horizon
// bring no sky unless the model defines radiance there, and need no ray).
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

namespace plenoscene {

// When `visibility` is given, it receives V for every facet and quadrature node. Rays
// `filter` leaves out count as seeing the sky (V = 1) without tracing.
SpectralField computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature,
                                   StageStats& stats, bool showProgress, SkyVisibility* visibility = nullptr,
                                   const RayFilter* filter = nullptr);

}  // namespace plenoscene
