// Direct-sun irradiance on every facet, formula (2):
//   E_dir = F · τd(θs) · E0 · cos θs'
// θs: sun zenith in the world (the atmosphere's path); θs': sun angle to the facet
// normal; F from one shadow ray toward the sun per facet that faces it.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// τd(θs) · E0 per channel, W m-2 nm-1 on a surface normal to the sun; 0 with the sun at or
// below the horizon. A facet's E_dir is F · this · cos θs'.
std::vector<double> sunBeamIrradiance(const Scene& scene);

// E_dir of the facets in `facets`, written into their rows of `E_dir` (the caller's field
// of every facet; other rows are left as they are). `shadowRayFacets`: the facets whose
// shadow ray is traced (the effects planner's list of those facing the sun whose sun ray
// may be blocked; those outside the range are ignored); every other facet facing the sun
// is lit (F = 1) without a ray. Null: a shadow ray from every facet facing the sun.
void computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, WorkRange facets,
                             const std::vector<std::uint32_t>* shadowRayFacets, SpectralField& E_dir,
                             StageStats& stats);

// The same on every facet, into a new field.
SpectralField computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, StageStats& stats,
                                      const std::vector<std::uint32_t>* shadowRayFacets = nullptr);

}  // namespace plenoscene
