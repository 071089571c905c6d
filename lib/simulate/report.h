// report.json: what a run did and cost — versions, settings, facet counts, rays traced
// per effect, wall time per stage, rays per second, peak memory, value ranges.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

namespace plenoscene {

nlohmann::json makeReport(const Scene& scene, const std::vector<const SpectralField*>& fields,
                          const std::vector<StageStats>& stages, const std::vector<std::string>& outputs,
                          double wallSeconds);

double peakResidentMemory_MiB();

}  // namespace plenoscene
