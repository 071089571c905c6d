// `plenoscene simulate`: scene file → the pipeline's stages (simulate/pipeline.h) →
// facets.ply, previews/*.png, lightfield.vdb and report.json in the output folder.
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"
#include "simulate/run_state.h"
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
  bool writePreviews = true;     // and the scene's own setting must allow them
  RunProgress::Listener listener = nullptr;  // told each step and the run's share done (may throw to stop)
};

// Runs the whole command and returns the report it wrote to OUTDIR/report.json.
nlohmann::json runSimulate(const std::string& scenePath, const std::string& outputDirectory,
                           const SimulateOptions& options);

// The same on a scene already read (`reading`: that step's record, `secondsBefore` the time
// it took): every stage on `run`, which keeps the fields, and the files written to
// `outputDirectory` at once at the end (nothing appears there if anything fails).
nlohmann::json simulateInto(RunState& run, const StageStats& reading, const std::string& outputDirectory,
                            const SimulateOptions& options, double secondsBefore);

// The stages up to formula (13) toward the scene's views on `run`, which keeps the fields;
// no file is written. The report has no store part and no outputs.
nlohmann::json simulateFields(RunState& run, const StageStats& reading, const SimulateOptions& options,
                              double secondsBefore);

// The fields facets.ply holds, in its order (without the sun's share of E_bkg, which the
// file adds after E_bkg_sky).
std::vector<const SpectralField*> outputFields(const RunState& run);

// report.json of a run (docs/design.md) for `fields`, without the store's part.
nlohmann::json runReport(const RunState& run, const std::vector<const SpectralField*>& fields,
                         const std::vector<std::string>& outputs, double wallSeconds);

}  // namespace plenoscene
