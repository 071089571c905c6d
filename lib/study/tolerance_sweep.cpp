#include "study/tolerance_sweep.h"

#include "core/progress.h"
#include "irradiance/open_irradiance.h"
#include "simulate/pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

struct SkyRun {
  SpectralField E_sky, E_sky_err;
  double seconds = 0;
  std::uint64_t rays = 0;
};

// The pipeline's sky stage (and what it needs) with `sky` and `tolerance` in the scene.
SkyRun runSky(const StudyContext& context, const SkySampling& sky, double tolerance) {
  Scene scene = context.scene;
  scene.sky = sky;
  scene.accuracy.tolerance = tolerance;
  RunState run(scene, false);
  run.useTracer(context.tracer);
  Pipeline::standard().run(run, {Product::SkyIrradiance});
  SkyRun result;
  for (const StageStats& s : run.stages) {
    if (s.name != "sky") continue;
    result.seconds += s.seconds;
    result.rays += s.rays;
  }
  result.E_sky = std::move(run.E_sky);
  result.E_sky_err = std::move(run.E_sky_err);
  return result;
}

SkySampling errorControl(const SkySampling& base, int maxDepth) {
  SkySampling s = base;
  s.method = SkyMethod::ErrorControlled;
  s.maxDepth = maxDepth;
  s.tolerance = 0;  // the share of accuracy.tolerance
  return s;
}

double skyShareOf(double tolerance) {
  AccuracySettings accuracy;
  accuracy.tolerance = tolerance;
  return accuracy.componentShare();
}

class FacetErrors {
 public:
  FacetErrors(const StudyContext& context, const SkyRun& reference)
      : context_(context), reference_(reference), floor_(openHorizontalIrradiance(context.scene)) {
    for (double& E : floor_) E *= AccuracySettings::kDarkFloor;
  }

  // The true error and the estimate of every valid facet, and their summary.
  void measure(const SkyRun& run, ToleranceSweepRow& row) const {
    const FacetTable& facets = context_.scene.facets;
    const SpectralField& E_dir = context_.baseline.E_dir;
    std::size_t n = 0, honest = 0, above = 0;
    double trueSquares = 0, estimateSquares = 0;
    for (std::size_t f = 0; f < facets.size(); ++f) {
      if (!facets.valid[f]) continue;
      double trueError = 0, estimate = 0;
      for (std::size_t c = 0; c < floor_.size(); ++c) {
        const double ref = reference_.E_sky.at(f, c), E = run.E_sky.at(f, c);
        trueError = std::max(trueError, std::abs(E - ref) / std::max(E_dir.at(f, c) + ref, floor_[c]));
        if (!run.E_sky_err.values.empty())
          estimate = std::max(estimate, run.E_sky_err.at(f, c) / std::max(E_dir.at(f, c) + E, floor_[c]));
      }
      ++n;
      honest += trueError <= estimate;
      above += trueError > row.skyShare;
      trueSquares += trueError * trueError;
      estimateSquares += estimate * estimate;
      row.trueLargest = std::max(row.trueLargest, trueError);
      row.estimatedLargest = std::max(row.estimatedLargest, estimate);
    }
    if (n == 0) return;
    row.trueRms = std::sqrt(trueSquares / n);
    row.estimatedRms = std::sqrt(estimateSquares / n);
    row.honestShare = double(honest) / n;
    row.shareAboveShare = double(above) / n;
    row.meanRaysPerFacet = double(run.rays) / n;
    row.seconds = run.seconds;
  }

 private:
  const StudyContext& context_;
  const SkyRun& reference_;
  std::vector<double> floor_;
};

}  // namespace

ToleranceSweep runToleranceSweep(const StudyContext& context) {
  const bool quick = context.options.quick;
  const std::vector<double> tolerances =
      quick ? std::vector<double>{2e-2, 5e-3} : std::vector<double>{5e-2, 2e-2, 1e-2, 5e-3, 2e-3, 1e-3};
  const std::vector<long> fixed = quick ? std::vector<long>{180, 1620} : std::vector<long>{180, 720, 1620, 6480};
  const SkySampling& base = context.scene.sky;
  const double finest = *std::min_element(tolerances.begin(), tolerances.end());
  const int referenceDepth = base.maxDepth + (quick ? 2 : 3);

  ToleranceSweep sweep;
  for (std::size_t c = 0; c < context.scene.grid.size(); ++c)
    sweep.channels += (c ? ", " : "") + context.scene.grid.label(c);
  Progress progress("study: tolerance", 1 + tolerances.size() + 2 * fixed.size(), context.options.showProgress);
  const SkyRun reference = runSky(context, errorControl(base, referenceDepth), finest / 5);
  progress.add(1);
  sweep.referenceMethod =
      fmt::format("error control at accuracy.tolerance {:g}, max_depth {}", finest / 5, referenceDepth);
  sweep.referenceSeconds = reference.seconds;
  const FacetErrors errors(context, reference);
  {
    ToleranceSweepRow self{"reference", "", finest / 5, skyShareOf(finest / 5)};
    errors.measure(reference, self);
    sweep.referenceEstimatedRms = self.estimatedRms;
  }
  for (double t : tolerances) {
    ToleranceSweepRow row{"error control", fmt::format("tolerance {:g}", t), t, skyShareOf(t)};
    errors.measure(runSky(context, errorControl(base, base.maxDepth), t), row);
    sweep.rows.push_back(row);
    progress.add(1);
  }
  for (QuadratureRule rule : {QuadratureRule::GaussLegendre}) {
    for (long n : fixed) {
      ToleranceSweepRow row{nameOf(rule), fmt::format("{} directions", n)};
      errors.measure(runSky(context, SkySampling::fromTotal(rule, n), context.scene.accuracy.tolerance), row);
      sweep.rows.push_back(row);
      progress.add(1);
    }
  }
  for (long n : fixed) {
    SkySampling lattice = base;
    lattice.method = SkyMethod::Lattice;
    lattice.latticeDirections = static_cast<int>(n);
    ToleranceSweepRow row{"fibonacci", fmt::format("{} directions", n)};
    errors.measure(runSky(context, lattice, context.scene.accuracy.tolerance), row);
    sweep.rows.push_back(row);
    progress.add(1);
  }
  return sweep;
}

StudySection ToleranceSweep::section() const {
  StudySection section;
  section.title = "One tolerance: the sky under error control (accuracy.tolerance)";
  using T = StudyTable;
  StudyTable table({"series", "setting", "accuracy.tolerance", "sky share", "estimated RMS", "estimated largest",
                    "true RMS", "true largest", "share true <= estimate", "share true > sky share",
                    "mean rays per facet", "time, all facets (s)"});
  for (const ToleranceSweepRow& r : rows) {
    const bool controlled = r.tolerance > 0;
    const auto orDash = [&](double v, const char* format) { return controlled ? T::number(v, format) : T::text("-"); };
    table.addRow({T::text(r.series), T::text(r.setting), orDash(r.tolerance, "{:g}"), orDash(r.skyShare, "{:.2e}"),
                  orDash(r.estimatedRms, "{:.2e}"), orDash(r.estimatedLargest, "{:.2e}"),
                  T::number(r.trueRms, "{:.2e}"), T::number(r.trueLargest, "{:.2e}"), orDash(r.honestShare, "{:.3f}"),
                  orDash(r.shareAboveShare, "{:.3f}"), T::number(r.meanRaysPerFacet, "{:.0f}"),
                  T::number(r.seconds, "{:.2f}")});
  }
  section.csvFiles.emplace_back("tolerance.csv", table);
  section.markdown = fmt::format(
      "The sky stage (formula 5) as `simulate` runs it, on every facet: error control at each accuracy.tolerance "
      "(the sky gets the share tolerance/sqrt(3)) and fixed rules for comparison. Errors are per facet, relative to "
      "max(E_dir + E_sky, 5 % of an open horizontal facet's E_in), the largest over the channels ({}); the true "
      "error is against {} ({:.2f} s; its own estimated RMS {:.2e}). \"estimated\" is E_sky_err (two standard "
      "errors).\n\n{}\n",
      channels, referenceMethod, referenceSeconds, referenceEstimatedRms, table.markdown());
  LogLogPlot plot;
  plot.file = "tolerance_time.png";
  plot.title = "E_sky on every facet: RMS error against time";
  plot.xLabel = "wall time of the sky stage, all facets (s)";
  plot.yLabel = "RMS relative error over the facets (dimensionless)";
  PlotSeries estimated{"error control, estimated", {}}, measured{"error control, true", {}};
  std::vector<PlotSeries> fixedSeries;
  for (const ToleranceSweepRow& r : rows) {
    if (r.tolerance > 0) {
      estimated.points.emplace_back(r.seconds, r.estimatedRms);
      measured.points.emplace_back(r.seconds, r.trueRms);
      continue;
    }
    if (fixedSeries.empty() || fixedSeries.back().name != r.series + ", true")
      fixedSeries.push_back({r.series + ", true", {}});
    fixedSeries.back().points.emplace_back(r.seconds, r.trueRms);
  }
  estimated.dash = Dash::Dashed;
  plot.series = {measured, estimated};
  plot.series.insert(plot.series.end(), fixedSeries.begin(), fixedSeries.end());
  section.plots.push_back(plot);
  return section;
}

}  // namespace plenoscene
