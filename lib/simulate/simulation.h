// `plenoscene simulate`: scene file → the pipeline's stages (simulate/pipeline.h) →
// facets.ply, previews/*.png, lightfield.vdb and report.json in the output folder.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace plenoscene {

struct IrradianceResult {
  SpectralField E_dir;
  SpectralField E_sky;
  SpectralField E_sky_err;  // its estimated error under error control (empty for a fixed rule)
  SkyQuadrature quadrature;
  SkyVisibility skyVisibility;  // V per facet and quadrature node, for formula (13)
  BackgroundResult background;
  SpectralField E_in;  // (1) = E_dir + E_sky + E_bkg
  std::vector<StageStats> stages;
  nlohmann::json effects;  // the effects planner's decisions and bounds (report.json "effects")
};

// Formulas (1)–(12) on every facet through the pipeline's stages up to E_in, each effect
// as the effects planner decides (simulate/effects_planner.h), with the caller's tracer.
IrradianceResult computeIrradiance(const Scene& scene, const RayTracer& tracer, bool showProgress);

struct SimulateOptions {
  bool showProgress = true;
  bool writePreviews = true;  // and the scene's own setting must allow them
};

// Runs the whole command and returns the report it wrote to OUTDIR/report.json.
nlohmann::json runSimulate(const std::string& scenePath, const std::string& outputDirectory,
                           const SimulateOptions& options);

}  // namespace plenoscene
