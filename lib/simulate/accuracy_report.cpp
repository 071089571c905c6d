#include "simulate/accuracy_report.h"

#include <algorithm>

namespace plenoscene {
namespace {

const StageStats* stageNamed(const RunState& run, const std::string& name) {
  const auto it =
      std::find_if(run.stages.begin(), run.stages.end(), [&](const StageStats& s) { return s.name == name; });
  return it == run.stages.end() ? nullptr : &*it;
}

nlohmann::json skyAccuracy(const RunState& run) {
  const StageStats* stage = stageNamed(run, "sky");
  if (run.scene.sky.method != SkyMethod::ErrorControlled) {
    return {{"error_control", false}, {"reason", "a fixed sky rule (accuracy.sky.rule) has no error estimate"}};
  }
  const SkyErrorSummary& e = run.skyError;
  const SkyErrorControl control = SkyErrorControl::of(run.scene);
  return {{"error_control", true},
          {"tolerance", control.tolerance},
          {"estimate", "E_sky_err: two standard errors of the stratified estimate (about 95 %)"},
          {"largest_estimated_error", e.largest},
          {"rms_estimated_error", e.rms},
          {"share_of_facets_above_tolerance", e.facets ? double(e.aboveTolerance) / e.facets : 0.0},
          {"facets_above_tolerance", e.shortFacets},
          {"mean_rays_per_facet", e.meanDirections},
          {"rays", stage ? stage->rays : 0},
          {"seconds", stage ? stage->seconds : 0.0},
          {"visibility_bytes_per_facet", run.skyVisibility.bytesPerFacet()}};
}

nlohmann::json directAccuracy(const RunState& run) {
  if (!run.scene.accuracy.areaAveragedShadowEdges) {
    return {{"error_control", false}, {"reason", "accuracy.shadow_edges \"centroid\": one shadow ray per facet"}};
  }
  const LitFractionSummary& e = run.litFraction;
  return {{"error_control", true},
          {"tolerance", run.scene.accuracy.componentShare()},
          {"estimate", "E_dir_err: two standard errors of the stratified lit fraction, on facets a shadow edge cuts"},
          {"facets_cut_by_a_shadow_edge", e.facetsCut},
          {"largest_estimated_error", e.largest},
          {"rms_estimated_error_over_cut_facets", e.rms},
          {"facets_above_tolerance", e.aboveTolerance}};
}

nlohmann::json backgroundAccuracy(const RunState& run) {
  const BackgroundSettings& b = run.scene.background;
  if (b.estimator != BackgroundSettings::Estimator::Gathering || run.background.transport.rows() == 0) {
    return {{"error_control", false},
            {"reason", b.estimator == BackgroundSettings::Estimator::Exact ? "the exact pair sum has no sampling error"
                                                                           : "no background gathered"}};
  }
  const GatheringErrorSummary& e = run.background.gatheringError;
  const StageStats* stage = stageNamed(run, "background transport (gathering)");
  return {{"error_control", b.errorControlledRays},
          {"reason", b.errorControlledRays ? "rays per facet from the estimate" : "accuracy.background.rays fixes K"},
          {"tolerance", e.share},
          {"estimate", "2 E_bkg_stderr: two standard errors of the first bounce, rays taken as independent samples"},
          {"largest_estimated_error", e.largest},
          {"rms_estimated_error", e.rms},
          {"share_of_facets_above_tolerance", e.facets ? double(e.aboveTolerance) / e.facets : 0.0},
          {"facets_above_tolerance", e.shortFacets},
          {"mean_rays_per_facet", e.meanRays},
          {"most_rays_per_facet", e.mostRays},
          {"rounds_of_tracing_again", e.rounds},
          {"rays", stage ? stage->rays : 0},
          {"seconds", stage ? stage->seconds : 0.0}};
}

}  // namespace

nlohmann::json accuracyReport(const RunState& run) {
  return {{"tolerance", run.scene.accuracy.tolerance},
          {"reference",
           "each facet's error relative to max(E_in, 5 % of an open horizontal facet's E_in), "
           "components in quadrature, each effect a share tolerance/sqrt(3)"},
          {"direct", directAccuracy(run)},
          {"sky", skyAccuracy(run)},
          {"background", backgroundAccuracy(run)}};
}

}  // namespace plenoscene
