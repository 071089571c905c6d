// report.json: what a run did and cost — versions, settings, facet counts, rays traced
// per effect, wall time per stage, rays per second, peak memory, value ranges.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/background_irradiance.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

namespace plenoscene {

nlohmann::json makeReport(const Scene& scene, const std::vector<const SpectralField*>& fields,
                          const std::vector<StageStats>& stages, const std::vector<std::string>& outputs,
                          double wallSeconds);

// The versions of the libraries a run uses (report.json "libraries", `plenoscene --version`).
nlohmann::json libraryVersions();

// report.json settings.sky: the sky rule and its parameters as used.
nlohmann::json skySettingsReport(const Scene& scene);

// report.json "sensor_bands": the file, each band's centroid, support and integration
// error, how the wavelengths were chosen.
nlohmann::json sensorBandsReport(const SensorBandSettings& bands);

// The background estimator, bounces and the sun/sky shares of E_bkg.
void addBackgroundToReport(nlohmann::json& report, const Scene& scene, const BackgroundResult& background);

}  // namespace plenoscene
