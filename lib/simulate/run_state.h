// What a run holds in memory: the scene, the ray tracer and every product of the stages
// (docs/design.md, "The pipeline"). The pipeline's stages read and fill it; a caller (the
// `simulate` command, a benchmark, a study) reads the products it asked for.
#pragma once

#include "core/run_progress.h"
#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "core/work_range.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/lit_fraction.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "irradiance/stratified_sky_irradiance.h"
#include "lightfield/lobe_basis.h"
#include "lightfield/surface_sheets.h"
#include "lightfield/voxel_lobes.h"
#include "store/spectral_basis_fit.h"
#include "radiance/outgoing_radiance.h"
#include "scene/scene.h"
#include "simulate/effects_planner.h"
#include "simulate/product.h"
#include "store/lobe_error.h"
#include "trace/ray_tracer.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <vector>

namespace plenoscene {

struct RunState {
  explicit RunState(const Scene& runScene, bool progress = true)
      : scene(runScene), facets(WorkRange::all(runScene.facets.size())), showProgress(progress) {}
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;

  const Scene& scene;
  WorkRange facets;  // the facets whose rows the stages compute (every facet by default)
  bool showProgress;
  RunProgress* runProgress = nullptr;  // the whole run's line, when the caller keeps one

  const RayTracer* tracer = nullptr;  // the run's own (ownedTracer) or a caller's (useTracer)
  std::unique_ptr<RayTracer> ownedTracer;
  std::unique_ptr<const EffectsPlanner> planner;
  SpectralField E_dir;      // (2)
  SpectralField E_dir_err;  // its estimated error where a shadow edge cuts a facet (accuracy.shadow_edges "area")
  LitFractionSummary litFraction;
  SkyQuadrature quadrature;
  SkyVisibility skyVisibility;  // V per facet and quadrature node, for (13)
  SpectralField E_sky;          // (5)
  SpectralField E_sky_err;      // its estimated error, under error control (accuracy.sky.rule "adaptive")
  SkyErrorSummary skyError;     // what error control achieved
  BackgroundDecision backgroundDecision;
  BackgroundResult background;                       // (6)-(12)
  SpectralField E_in;                                // (1) = E_dir + E_sky + E_bkg
  nlohmann::json effects;                            // the planner's decisions and bounds (report.json "effects")
  std::unique_ptr<const OutgoingRadiance> radiance;  // (13) toward any direction
  std::vector<SpectralField> L_o;                    // (13) toward the scene's view directions
  std::vector<SpectralField> bandFields;             // the outputs over the sensor bands (band_fields.h)
  std::unique_ptr<const LobeBasis> basis;
  VoxelLobes lobes;      // the store's lobes
  LobeError lobeError;   // their reconstruction error
  SurfaceSheets sheets;  // the store's surface
  SpectralFit spectral;  // the basis its lobes are kept in (rank 0: per channel), residuals of voxels and sheets

  std::vector<StageStats> stages;     // what each stage did and cost, in the order run
  std::vector<std::string> warnings;  // what a stage could not achieve (stderr and report.json)
  std::vector<Product> made;          // the products made so far

  // Traces with a caller's tracer of this scene instead of building one.
  void useTracer(const RayTracer& callerTracer) {
    tracer = &callerTracer;
    made.push_back(Product::Tracer);
  }
  // Frees the run's own tracer (stages after it trace no ray).
  void releaseTracer() {
    ownedTracer.reset();
    tracer = nullptr;
  }
};

}  // namespace plenoscene
