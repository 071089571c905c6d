#include "simulate/standard_stages.h"

#include "irradiance/direct_irradiance.h"
#include "irradiance/lit_fraction.h"
#include "irradiance/open_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "simulate/band_fields.h"
#include "simulate/invariants.h"
#include "store/sheet_builder.h"
#include "store/voxel_lobe_builder.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene {
namespace {

SpectralField emptyField(const RunState& run, const char* name) {
  return SpectralField(name, "W m-2 nm-1", run.scene.grid, run.scene.facets.size());
}

class TracerStage final : public Stage {
 public:
  std::string name() const override { return "build Embree scene"; }
  std::vector<Product> inputs() const override { return {}; }
  std::vector<Product> outputs() const override { return {Product::Tracer}; }
  double expectedWork(const RunState& run) const override { return 3 * double(run.scene.facets.size()); }
  std::vector<StageStats> run(RunState& run) const override {
    run.ownedTracer = std::make_unique<RayTracer>(run.scene.mesh, run.scene.facets);
    run.tracer = run.ownedTracer.get();
    return {stageRecord(name())};
  }
};

class PlanningStage final : public Stage {
 public:
  std::string name() const override { return "effects planner"; }
  std::vector<Product> inputs() const override { return {}; }
  std::vector<Product> outputs() const override { return {Product::Plan}; }
  double expectedWork(const RunState& run) const override { return 15 * double(run.scene.facets.size()); }
  std::vector<StageStats> run(RunState& run) const override {
    run.planner = std::make_unique<const EffectsPlanner>(run.scene);
    StageStats stats = stageRecord(name());
    stats.method = fmt::format("occluder bounds ({:.1f} MiB), {} of {} facets with no geometry above their plane",
                               run.planner->bytes() / 1048576.0, run.planner->openFacets(),
                               run.scene.facets.size() - run.scene.facets.degenerateCount);
    return {stats};
  }
};

// The facets whose sun ray may be blocked: the planner's list, or every facet.
std::vector<std::uint32_t> shadowRayList(const RunState& run) {
  if (const std::vector<std::uint32_t>* listed = run.planner->shadowRayFacets()) return *listed;
  std::vector<std::uint32_t> all(run.scene.facets.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<std::uint32_t>(f);
  return all;
}

class DirectStage final : public Stage {
 public:
  std::string name() const override { return "direct"; }
  std::vector<Product> inputs() const override { return {Product::Tracer, Product::Plan}; }
  std::vector<Product> outputs() const override { return {Product::DirectIrradiance}; }
  // One ray per facet, and the lit fraction's 64 to 4 096 per facet a shadow may reach
  double expectedWork(const RunState& run) const override {
    const double facets = double(run.scene.facets.size());
    if (!run.scene.accuracy.areaAveragedShadowEdges) return facets;
    const double listed = run.planner ? double(shadowRayList(run).size()) : facets;
    return facets + 64 * listed;
  }
  std::vector<StageStats> run(RunState& run) const override {
    StageStats stats;
    run.E_dir = emptyField(run, "E_dir");
    // Area-averaged shadow edges replace the centroid's ray on every facet that may be
    // shadowed: (2) unshadowed first, then the lit fraction of those facets.
    static const std::vector<std::uint32_t> noShadowRays;
    const bool byArea = run.scene.accuracy.areaAveragedShadowEdges;
    computeDirectIrradiance(run.scene, *run.tracer, run.facets, byArea ? &noShadowRays : run.planner->shadowRayFacets(),
                            run.E_dir, stats);
    if (byArea) {
      run.E_dir_err = emptyField(run, "E_dir_err");
      std::vector<double> floor;
      for (double E : openHorizontalIrradiance(run.scene)) floor.push_back(AccuracySettings::kDarkFloor * E);
      run.litFraction =
          averageOverShadowEdges(run.scene, *run.tracer, run.facets, shadowRayList(run),
                                 run.scene.accuracy.componentShare(), floor, run.E_dir, run.E_dir_err, stats);
      stats.method +=
          fmt::format("; lit fraction averaged over {} facets a shadow edge cuts", run.litFraction.facetsCut);
      stats.errorEstimate = run.litFraction.largest;
      stats.errorMeaning = "largest E_dir_err (2 standard errors) relative to max(E_dir, 5 % of open E_in)";
      warnIfShort(run);
      requireFiniteNonNegative(name(), run.E_dir_err, run.facets);
    }
    requireFiniteNonNegative(name(), run.E_dir, run.facets);
    return {stats};
  }

 private:
  static void warnIfShort(RunState& run) {
    const LitFractionSummary& e = run.litFraction;
    if (e.aboveTolerance == 0) return;
    run.warnings.push_back(fmt::format(
        "direct: {} of {} facets a shadow edge cuts stay above the tolerance {:g} at strata of 1/{} of the facet's "
        "side or {} strata (largest "
        "estimated error {:.3g}, RMS {:.3g}; E_dir_err in facets.ply); raise accuracy.tolerance or accept the estimate",
        e.aboveTolerance, e.facetsCut, run.scene.accuracy.componentShare(), kLitFractionMaxPoints,
        kLitFractionMaxStrata, e.largest, e.rms));
  }
};

class SkyStage final : public Stage {
 public:
  std::string name() const override { return "sky"; }
  std::vector<Product> inputs() const override { return {Product::Tracer, Product::Plan, Product::DirectIrradiance}; }
  std::vector<Product> outputs() const override { return {Product::SkyIrradiance}; }
  // Every facet's directions; error control adds the two points of each starting stratum.
  double expectedWork(const RunState& run) const override {
    const double facets = double(run.scene.facets.size());
    const double nodes = double(SkyQuadrature::make(run.scene.sky).size());
    const double strata = 4.0 * run.scene.sky.zenithStrata * run.scene.sky.zenithStrata;
    return facets * (nodes + (run.scene.sky.method == SkyMethod::ErrorControlled ? 2 * strata : 0));
  }
  std::vector<StageStats> run(RunState& run) const override {
    StageStats stats;
    run.quadrature = SkyQuadrature::make(run.scene.sky);
    run.skyVisibility.resize(run.scene.facets.size(), run.quadrature.size());
    run.E_sky = emptyField(run, "E_sky");
    const RayFilter* filter = &run.planner->skyRays();
    if (run.scene.sky.method != SkyMethod::ErrorControlled) {
      computeSkyIrradiance(run.scene, *run.tracer, run.quadrature, run.facets, filter, run.E_sky, &run.skyVisibility,
                           stats, run.showProgress);
    } else {
      // (13) keeps V at the lattice's nodes; E_sky itself comes from error control.
      SpectralField E_nodes = emptyField(run, "E_sky");
      StageStats visibility;
      computeSkyIrradiance(run.scene, *run.tracer, run.quadrature, run.facets, filter, E_nodes, &run.skyVisibility,
                           visibility, false);
      run.E_sky_err = emptyField(run, "E_sky_err");
      const SkyErrorControl control = SkyErrorControl::of(run.scene);
      const KnownVisibility known{&run.quadrature, &run.skyVisibility};
      run.skyError = computeSkyIrradianceToTolerance(run.scene, *run.tracer, control, run.facets, filter, run.E_dir,
                                                     run.E_sky, run.E_sky_err, stats, run.showProgress, &known);
      stats.rays += visibility.rays;
      stats.raysSkipped += visibility.raysSkipped;
      stats.seconds += visibility.seconds;
      stats.method += fmt::format("; V of (13) at {} Fibonacci-lattice directions ({} bytes per facet)",
                                  run.quadrature.size(), run.skyVisibility.bytesPerFacet());
      warnIfShort(run, control);
      requireFiniteNonNegative(name(), run.E_sky_err, run.facets);
    }
    requireFiniteNonNegative(name(), run.E_sky, run.facets);
    return {stats};
  }

 private:
  static void warnIfShort(RunState& run, const SkyErrorControl& control) {
    const SkyErrorSummary& e = run.skyError;
    if (e.aboveTolerance == 0) return;
    std::string facets;
    for (std::uint32_t f : e.shortFacets) facets += (facets.empty() ? "" : ", ") + std::to_string(f);
    run.warnings.push_back(fmt::format(
        "sky: {} of {} facets stay above the tolerance {:g} at max_depth {} (largest estimated error {:.3g}); "
        "facets {}{}; raise accuracy.sky.max_depth or the tolerance",
        e.aboveTolerance, e.facets, control.tolerance, control.maxDepth, e.largest, facets,
        e.aboveTolerance > e.shortFacets.size() ? ", ..." : ""));
  }
};

// The planner's bound decides whether the background is computed; inside the stage the
// transport's bounds decide sky-via-background and the bounce count (bounce_bounds.h).
class BackgroundStage final : public Stage {
 public:
  std::string name() const override { return "background"; }
  std::vector<Product> inputs() const override {
    return {Product::Tracer, Product::Plan, Product::DirectIrradiance, Product::SkyIrradiance};
  }
  std::vector<Product> outputs() const override { return {Product::Background}; }
  // Gathering: K rays per facet; the exact pair sum: a visibility test per pair of facets.
  double expectedWork(const RunState& run) const override {
    const double facets = double(run.scene.facets.size());
    switch (run.scene.background.estimator) {
      case BackgroundSettings::Estimator::None: return 1;
      case BackgroundSettings::Estimator::Gathering: return facets * run.scene.background.raysPerFacet;
      case BackgroundSettings::Estimator::Exact: return facets * facets;
    }
    return facets;
  }
  std::vector<StageStats> run(RunState& run) const override {
    run.backgroundDecision = run.planner->planBackground(run.E_dir, run.E_sky);
    if (!run.backgroundDecision.compute) {
      run.background = noBackground(run.scene);
      StageStats stats = stageRecord(name());
      stats.method = "not computed: " + run.backgroundDecision.reason;
      return {stats};
    }
    run.background = computeBackgroundIrradiance(run.scene, *run.tracer, run.E_dir, run.E_sky, run.showProgress,
                                                 &run.planner->gatheringRays());
    requireFiniteNonNegative(name(), run.background.E_bkg, run.facets);
    // Gathering estimates E_bkg from K rays: it may exceed the bound by its noise.
    requireWithinBound(name(), run.background.E_bkg, run.background.E_bkg_stderr, run.backgroundDecision.bound, 6,
                       run.facets);
    warnIfShort(run);
    std::vector<StageStats> parts = run.background.stages;
    if (!parts.empty() && run.scene.background.estimator == BackgroundSettings::Estimator::Gathering) {
      parts.front().errorEstimate = run.background.gatheringError.largest;
      parts.front().errorMeaning = "largest 2 E_bkg_stderr relative to max(E_in, 5 % of open E_in)";
    }
    if (!parts.empty() && run.background.bounces > 0) {
      parts.back().errorEstimate = run.background.furtherBouncesBound.relative;
      parts.back().errorMeaning = "bound on the bounces not computed, relative to E_in";
    }
    return parts;
  }

 private:
  static void warnIfShort(RunState& run) {
    const GatheringErrorSummary& e = run.background.gatheringError;
    if (!run.scene.background.errorControlledRays || e.aboveTolerance == 0) return;
    std::string facets;
    for (std::uint32_t f : e.shortFacets) facets += (facets.empty() ? "" : ", ") + std::to_string(f);
    run.warnings.push_back(fmt::format(
        "background: {} of {} facets stay above the tolerance {:g} at {} rays (largest estimated error {:.3g}); "
        "facets {}{}; raise accuracy.background.max_rays or the tolerance",
        e.aboveTolerance, e.facets, e.share, run.scene.background.maxRaysPerFacet, e.largest, facets,
        e.aboveTolerance > e.shortFacets.size() ? ", ..." : ""));
  }
};

class IncidentStage final : public Stage {
 public:
  std::string name() const override { return "incident"; }
  std::vector<Product> inputs() const override {
    return {Product::Plan, Product::DirectIrradiance, Product::SkyIrradiance, Product::Background};
  }
  std::vector<Product> outputs() const override { return {Product::IncidentIrradiance}; }
  double expectedWork(const RunState& run) const override { return 0.1 * double(run.scene.facets.size()); }
  std::vector<StageStats> run(RunState& run) const override {
    run.E_in = emptyField(run, "E_in");
    const SpectralField& E_bkg = run.background.E_bkg;
    const std::size_t C = run.E_in.channels();
    for (std::size_t i = run.facets.begin * C; i < run.facets.end * C; ++i) {  // (1)
      run.E_in.values[i] = run.E_dir.values[i] + run.E_sky.values[i] + E_bkg.values[i];
    }
    requireFiniteNonNegative(name(), run.E_in, run.facets);
    run.effects = run.planner->report(run.E_dir, run.E_in, run.backgroundDecision, run.background, run.litFraction);
    StageStats stats = stageRecord(name());
    stats.method = "(1): E_in = E_dir + E_sky + E_bkg";
    return {stats};
  }
};

class OutgoingRadianceStage final : public Stage {
 public:
  std::string name() const override { return "outgoing radiance evaluator"; }
  std::vector<Product> inputs() const override {
    return {Product::DirectIrradiance, Product::SkyIrradiance, Product::Background};
  }
  std::vector<Product> outputs() const override { return {Product::OutgoingRadiance}; }
  double expectedWork(const RunState& run) const override { return 0.1 * double(run.scene.facets.size()); }
  std::vector<StageStats> run(RunState& run) const override {
    run.radiance = std::make_unique<const OutgoingRadiance>(run.scene, run.quadrature, run.skyVisibility, run.E_dir,
                                                            run.E_sky, run.background);
    StageStats stats = stageRecord(name());
    stats.method = fmt::format("(13) from the kept incident distribution, {:.0f} bytes per facet",
                               run.radiance->incidentBytesPerFacet());
    return {stats};
  }
};

class ViewRadianceStage final : public Stage {
 public:
  std::string name() const override { return "outgoing radiance"; }
  std::vector<Product> inputs() const override { return {Product::OutgoingRadiance}; }
  std::vector<Product> outputs() const override { return {Product::ViewRadiance}; }
  double expectedWork(const RunState& run) const override {
    return 1.5 * double(run.scene.facets.size() * run.scene.viewDirections_rad.size() * run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    run.L_o = outgoingRadianceFieldsFor(run.scene, run.scene.viewDirections_rad);
    computeOutgoingRadiance(*run.radiance, run.scene.viewDirections_rad, run.facets, run.L_o);
    for (const SpectralField& field : run.L_o) requireFiniteNonNegative(name(), field, run.facets);
    return {stageRecord(name())};
  }
};

class BandFieldsStage final : public Stage {
 public:
  std::string name() const override { return "band fields"; }
  std::vector<Product> inputs() const override { return {Product::IncidentIrradiance, Product::ViewRadiance}; }
  std::vector<Product> outputs() const override { return {Product::BandFields}; }
  double expectedWork(const RunState& run) const override {
    const std::size_t bands = run.scene.sensorBands ? run.scene.sensorBands->channels.size() : 0;
    return 0.05 * double(run.scene.facets.size() * (6 + run.scene.viewDirections_rad.size()) * bands *
                         run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    if (const auto& bands = run.scene.sensorBands) {
      run.bandFields = bandIntegratedFields(*bands, bandIntegrableFields(run), run.facets);
      for (std::size_t b = 0; b < bands->bands.bands.size(); ++b) {
        if (bands->wavelengthsChosen && bands->largestError[b] > bands->tolerance) {
          run.warnings.push_back(fmt::format(
              "sensor band {}: its integral reaches a relative error of {:.2g} at every wavelength of its reference, "
              "above the tolerance {:.2g} (another band's wavelengths inside its response)",
              bands->bands.bands[b].name, bands->largestError[b], bands->tolerance));
        }
      }
    }
    return {stageRecord(name())};
  }
};

class LobesStage final : public Stage {
 public:
  std::string name() const override { return "store lobes"; }
  std::vector<Product> inputs() const override { return {Product::OutgoingRadiance}; }
  std::vector<Product> outputs() const override { return {Product::Lobes}; }
  double expectedWork(const RunState& run) const override {
    return 15 * double(run.scene.facets.size() * run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    const StoreSettings& store = run.scene.store;
    run.basis = makeLobeBasis(store.basis, store.order);
    const double voxelSize = store.voxelSize_m > 0 ? store.voxelSize_m : defaultVoxelSize(run.scene.facets);
    const VoxelMembers members = binFacets(run.scene, voxelSize);
    run.lobes = emptyVoxelLobes(members, run.scene.grid.size(), *run.basis, voxelSize);
    fitVoxelLobes(run.scene, *run.radiance, *run.basis, members, WorkRange::all(members.voxels.size()), run.lobes);
    requireFiniteLobes(name(), run.lobes);
    return {stageRecord(name())};
  }
};

class SheetsStage final : public Stage {
 public:
  std::string name() const override { return "store sheets"; }
  std::vector<Product> inputs() const override { return {Product::OutgoingRadiance, Product::Lobes}; }
  std::vector<Product> outputs() const override { return {Product::Sheets}; }
  double expectedWork(const RunState& run) const override {
    return 4 * double(run.scene.facets.size() * run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    const SphericalHarmonicsBasis basis(run.scene.store.sheetOrder);
    run.sheets =
        buildSurfaceSheets(run.scene, *run.radiance, basis, run.lobes.voxelSize_m, run.scene.accuracy.tolerance);
    requireFiniteSheets(name(), run.sheets);
    StageStats stats = stageRecord(name());
    stats.method = fmt::format("{} sheets of {} triangles, SH degree {} diffuse lobes, sheet tolerance {:g}",
                               run.sheets.size(), run.sheets.triangles.size(), basis.order(), run.sheets.tolerance);
    return {stats};
  }
};

class SpectralBasisStage final : public Stage {
 public:
  std::string name() const override { return "store spectral basis"; }
  std::vector<Product> inputs() const override { return {Product::Lobes, Product::Sheets}; }
  std::vector<Product> outputs() const override { return {Product::SpectralBasis}; }
  // A few passes over every voxel's and sheet's lobes (about one per three facets each).
  double expectedWork(const RunState& run) const override {
    return 2 * double(run.scene.facets.size() * run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    run.spectral = storeSpectralBasis(run.lobes, run.sheets, run.scene.store.spectralTolerance);
    StageStats stats = stageRecord(name());
    const std::size_t R = run.spectral.basis.rank;
    stats.method = R > 0 ? fmt::format("{} basis spectra for {} channels", R, run.scene.grid.size())
                         : "one lobe per channel (no basis of at most half the channels meets the tolerance)";
    if (R > 0) {
      stats.errorEstimate = std::max(run.spectral.residual[0].largest, run.spectral.residual[1].largest);
      stats.errorMeaning = "largest relative RMS residual of a voxel's or sheet's lobes in the basis";
    }
    return {stats};
  }
};

class LobeErrorStage final : public Stage {
 public:
  std::string name() const override { return "store lobe error"; }
  std::vector<Product> inputs() const override { return {Product::OutgoingRadiance, Product::Lobes}; }
  std::vector<Product> outputs() const override { return {Product::LobeError}; }
  double expectedWork(const RunState& run) const override {
    return 1.5 * double(run.scene.facets.size() * run.scene.grid.size());
  }
  std::vector<StageStats> run(RunState& run) const override {
    const std::size_t stride = std::max<std::size_t>(1, run.lobes.voxels.size() / 500);
    run.lobeError = measureLobeError(run.scene, *run.radiance, *run.basis, run.lobes, stride, 64);
    StageStats stats = stageRecord(name());
    stats.errorEstimate = run.lobeError.rms;
    stats.errorMeaning =
        "RMS of the lobes against formula (13) at 64 golden-spiral directions, "
        "relative to each voxel's largest radiance";
    return {stats};
  }
};

}  // namespace

std::vector<std::unique_ptr<const Stage>> standardStages() {
  std::vector<std::unique_ptr<const Stage>> stages;
  stages.push_back(std::make_unique<TracerStage>());
  stages.push_back(std::make_unique<PlanningStage>());
  stages.push_back(std::make_unique<DirectStage>());
  stages.push_back(std::make_unique<SkyStage>());
  stages.push_back(std::make_unique<BackgroundStage>());
  stages.push_back(std::make_unique<IncidentStage>());
  stages.push_back(std::make_unique<OutgoingRadianceStage>());
  stages.push_back(std::make_unique<ViewRadianceStage>());
  stages.push_back(std::make_unique<BandFieldsStage>());
  stages.push_back(std::make_unique<LobesStage>());
  stages.push_back(std::make_unique<LobeErrorStage>());
  stages.push_back(std::make_unique<SheetsStage>());
  stages.push_back(std::make_unique<SpectralBasisStage>());
  return stages;
}

}  // namespace plenoscene
