#include "study/background_estimator_sweep.h"

#include "core/progress.h"
#include "irradiance/gathering_transport.h"

#include <fmt/format.h>

namespace plenoscene {

BackgroundEstimatorSweep runBackgroundEstimatorSweep(const StudyContext& context, const BackgroundReference& reference,
                                                     const OneBounce& referenceBounce) {
  const Scene& scene = context.scene;
  const std::size_t c = context.channel;
  const IrradianceResult& light = context.baseline;
  BackgroundEstimatorSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = scene.grid.label(c);
  sweep.referenceMethod = reference.method;
  const FieldError self = errorAgainst(scene, referenceBounce.total, referenceBounce.total, nullptr, c);
  for (const Probe& p : context.probes) sweep.reference.push_back(referenceBounce.total.at(p.facet, c));

  const auto addRow = [&](BackgroundEstimatorRow row, const OneBounce& b) {
    row.scene = errorAgainst(scene, b.total, referenceBounce.total, &b.stderr_, c);
    row.atProbes = valuesAtProbes(
        context.probes, [&](std::size_t f) { return b.total.at(f, c); }, sweep.reference, self.largest);
    sweep.rows.push_back(row);
  };
  addRow({reference.method,
          0,
          {},
          {},
          reference.rays,
          reference.matrix.entries(),
          reference.buildSeconds + referenceBounce.seconds},
         referenceBounce);

  const std::vector<int> Ks =
      context.options.quick ? std::vector<int>{16, 64, 256} : std::vector<int>{16, 32, 64, 128, 256, 512, 1024};
  Progress progress("study: background estimators", Ks.size(), context.options.showProgress);
  for (int K : Ks) {
    StageStats stats;
    const TransportMatrix m = buildGatheringTransport(scene, context.tracer, K, scene.background.seed, stats, false);
    const OneBounce b = bounceOnce(scene, m, light.E_dir, &light.E_sky);
    addRow({"gathering", K, {}, {}, stats.rays, m.entries(), stats.seconds + b.seconds}, b);
    progress.add(1);
  }
  return sweep;
}

StudySection BackgroundEstimatorSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Background estimator (formulas 6–12, one bounce)";
  SweepTables tables(csvHeadersPerProbe({"estimator", "K"}, probes, {"_E_bkg_W_m-2_nm-1", "_relative_error"},
                                        {"rms_error_over_max", "total_error", "mean_stated_stderr_over_max", "rays",
                                         "matrix_entries", "wall_seconds"}),
                     shownHeadersPerProbe({"estimator", "K"}, probes, "E_bkg ", " (error)",
                                          {"RMS error / max E_bkg", "error of the scene total",
                                           "stated standard error / max", "rays", "time (s)"}));
  for (const BackgroundEstimatorRow& r : rows) {
    std::vector<T::Cell> full{T::text(r.estimator), T::number(r.raysPerFacet, "{:.0f}")};
    std::vector<T::Cell> brief{T::text(r.estimator), T::text(r.raysPerFacet ? std::to_string(r.raysPerFacet) : "-")};
    for (std::size_t i = 0; i < probes.size(); ++i) {
      full.insert(full.end(), {T::number(r.atProbes.value[i], "{:.5g}"), T::number(r.atProbes.error[i], "{:+.2e}")});
      brief.push_back(T::text(fmt::format("{:.4g} ({:+.1e})", r.atProbes.value[i], r.atProbes.error[i])));
    }
    full.insert(full.end(), {T::number(r.scene.rms, "{:.3e}"), T::number(r.scene.total, "{:+.2e}"),
                             T::number(r.scene.meanStderr, "{:.3e}"), T::number(double(r.rays), "{:.0f}"),
                             T::number(double(r.entries), "{:.0f}"), T::number(r.seconds, "{:.3f}")});
    brief.insert(brief.end(), {T::number(r.scene.rms, "{:.2e}"), T::number(r.scene.total, "{:+.1e}"),
                               T::number(r.scene.meanStderr, "{:.2e}"), T::number(double(r.rays), "{:.3g}"),
                               T::number(r.seconds, "{:.3f}")});
    tables.addRow(full, brief);
  }
  section.csvFiles.emplace_back("background_estimator.csv", tables.csv);

  LogLogPlot plot{"background_estimator_time.png",
                  "E_bkg by gathering against the " + referenceMethod + ", " + channelLabel,
                  "wall time, matrix + one bounce (s)",
                  "relative error (dimensionless)",
                  {}};
  PlotSeries rms{"RMS over facets / max E_bkg", {}}, stated{"stated standard error / max", {}};
  std::vector<PlotSeries> probeSeries = probeErrorSeries(probes);
  for (const BackgroundEstimatorRow& r : rows) {
    if (r.raysPerFacet == 0) continue;
    rms.points.emplace_back(r.seconds, r.scene.rms);
    stated.points.emplace_back(r.seconds, r.scene.meanStderr);
    addProbeErrors(probeSeries, r.seconds, r.atProbes.error);
  }
  plot.series = {rms, stated};
  plot.series.insert(plot.series.end(), probeSeries.begin(), probeSeries.end());
  section.plots.push_back(plot);

  const double exactSeconds = rows.front().seconds;
  section.markdown = fmt::format(
      "E_bkg after one bounce (sun and sky parts of formula 6) at {}, against the {} in the same run ({:.3g} s). "
      "Gathering errors are random (one seed); the RMS over all facets is the steadier figure. Probe errors "
      "are relative to the probe's reference (to the scene's largest E_bkg where the probe's is 0).\n\n{}",
      channelLabel, referenceMethod, exactSeconds, tables.shown.markdown());
  return section;
}

}  // namespace plenoscene
