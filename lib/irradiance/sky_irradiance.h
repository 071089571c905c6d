// Sky irradiance on every facet, formula (5), with V from one visibility ray per
// quadrature direction that the sky model covers (directions below the world horizon
// bring no sky unless the model defines radiance there, and need no ray).
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"
#include "trace/ray_filter.h"
#include "trace/ray_tracer.h"

namespace plenoscene {

// E_sky of the facets in `facets`, written into their rows of `E_sky` (the caller's field
// of every facet). When `visibility` is given (sized for every facet and node), it
// receives V for those facets and every quadrature node. Rays `filter` leaves out count as
// seeing the sky (V = 1) without tracing.
void computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature,
                          WorkRange facets, const RayFilter* filter, SpectralField& E_sky, SkyVisibility* visibility,
                          StageStats& stats, bool showProgress);

// The same on every facet, into a new field (and `visibility`, resized, when given).
SpectralField computeSkyIrradiance(const Scene& scene, const RayTracer& tracer, const SkyQuadrature& quadrature,
                                   StageStats& stats, bool showProgress, SkyVisibility* visibility = nullptr,
                                   const RayFilter* filter = nullptr);

}  // namespace plenoscene
