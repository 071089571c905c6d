// Direct-sun irradiance on every facet, formula (2):
//   E_dir = F · τd(θs) · E0 · cos θs'
// θs: sun zenith in the world (the atmosphere's path); θs': sun angle to the facet
// normal; F from one shadow ray toward the sun per facet that faces it.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// `shadowRayFacets`: the facets whose shadow ray is traced (the effects planner's list of
// those facing the sun whose sun ray may be blocked); every other facet facing the sun is
// lit (F = 1) without a ray. Null: a shadow ray from every facet facing the sun.
SpectralField computeDirectIrradiance(const Scene& scene, const RayTracer& tracer, StageStats& stats,
                                      const std::vector<std::uint32_t>* shadowRayFacets = nullptr);

}  // namespace plenoscene
