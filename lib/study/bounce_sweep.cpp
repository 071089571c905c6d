#include "study/bounce_sweep.h"

#include "core/progress.h"
#include "core/wall_clock.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene {
namespace {

constexpr double kConverged = 1e-9;
constexpr int kMostBounces = 60;

// One bounce's sun and sky parts from the previous bounce's (formula 6 for bounce 1).
struct Bounce {
  SpectralField sun, sky;
};

Bounce next(const Scene& scene, const TransportMatrix& m, const SpectralField& sunBefore,
            const SpectralField& skyBefore, bool first) {
  const std::size_t n = scene.facets.size();
  Bounce b{{"sun", "W m-2 nm-1", scene.grid, n}, {"sky", "W m-2 nm-1", scene.grid, n}};
  gatherBounce(scene, m, {{&sunBefore, first, &b.sun}, {&skyBefore, false, &b.sky}}, nullptr);
  return b;
}

}  // namespace

BounceSweep runBounceSweep(const StudyContext& context, const BackgroundReference& matrix) {
  const Scene& scene = context.scene;
  const std::size_t c = context.channel, n = scene.facets.size(), C = scene.grid.size();
  const IrradianceResult& light = context.baseline;
  BounceSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = scene.grid.label(c);
  sweep.referenceMethod = matrix.method;
  sweep.tolerance = scene.background.tolerance;

  // E_in so far and E_bkg after each bounce, every channel; bounces until converged.
  std::vector<double> E_in(n * C), E_bkg(n * C, 0.0);
  for (std::size_t i = 0; i < E_in.size(); ++i) E_in[i] = double(light.E_dir.values[i]) + light.E_sky.values[i];
  std::vector<std::vector<double>> bkgAfter;  // at channel c, per bounce
  std::vector<double> shares, seconds;
  Progress progress("study: bounces", kMostBounces, context.options.showProgress);
  Bounce previous{light.E_dir, light.E_sky};
  double elapsed = 0;
  for (int b = 1; b <= kMostBounces; ++b) {
    const auto start = std::chrono::steady_clock::now();
    Bounce bounce = next(scene, matrix.matrix, previous.sun, previous.sky, b == 1);
    elapsed += secondsSince(start);
    double share = 0;
    for (std::size_t i = 0; i < E_in.size(); ++i) {
      const double added = double(bounce.sun.values[i]) + bounce.sky.values[i];
      E_bkg[i] += added;
      E_in[i] += added;
      if (E_in[i] > 0) share = std::max(share, added / E_in[i]);
    }
    std::vector<double> atChannel(n);
    for (std::size_t f = 0; f < n; ++f) atChannel[f] = E_bkg[f * C + c];
    bkgAfter.push_back(atChannel);
    shares.push_back(share);
    seconds.push_back(elapsed);
    previous = std::move(bounce);
    progress.add(1);
    if (share < kConverged) break;
  }
  sweep.convergedBounces = int(bkgAfter.size());
  const std::vector<double>& converged = bkgAfter.back();
  double largest = 0;
  for (double v : converged) largest = std::max(largest, v);
  for (const Probe& p : context.probes) sweep.converged.push_back(converged[p.facet]);

  const int shown = std::min<int>(context.options.quick ? 5 : 8, sweep.convergedBounces);
  bool stopped = false;
  for (int b = 1; b <= shown; ++b) {
    BounceRow row;
    row.bounces = b;
    const std::vector<double>& E = bkgAfter[b - 1];
    row.atProbes = valuesAtProbes(
        context.probes, [&](std::size_t f) { return E[f]; }, sweep.converged, largest);
    for (std::size_t f = 0; f < n; ++f) {
      if (E_in[f * C + c] > 0)
        row.largestMissing = std::max(row.largestMissing, (converged[f] - E[f]) / E_in[f * C + c]);
    }
    row.lastBounceShare = shares[b - 1];
    row.autoStopsHere = !stopped && row.lastBounceShare < sweep.tolerance;
    stopped |= row.autoStopsHere;
    row.seconds = seconds[b - 1];
    sweep.rows.push_back(row);
  }
  return sweep;
}

StudySection BounceSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Background bounces";
  SweepTables tables(csvHeadersPerProbe({"bounces"}, probes, {"_E_bkg_W_m-2_nm-1", "_relative_error"},
                                        {"largest_missing_share_of_E_in", "last_bounce_largest_share",
                                         "auto_stops_here", "wall_seconds"}),
                     shownHeadersPerProbe({"bounces"}, probes, "E_bkg ", " (error)",
                                          {"largest missing share of E_in", "last bounce's largest share",
                                           fmt::format("auto (tolerance {:g}) stops", tolerance), "time (s)"}));
  for (const BounceRow& r : rows) {
    std::vector<T::Cell> full{T::number(r.bounces, "{:.0f}")}, brief{T::number(r.bounces, "{:.0f}")};
    for (std::size_t i = 0; i < probes.size(); ++i) {
      full.insert(full.end(), {T::number(r.atProbes.value[i], "{:.6g}"), T::number(r.atProbes.error[i], "{:+.2e}")});
      brief.push_back(T::text(fmt::format("{:.5g} ({:+.1e})", r.atProbes.value[i], r.atProbes.error[i])));
    }
    full.insert(full.end(), {T::number(r.largestMissing, "{:.2e}"), T::number(r.lastBounceShare, "{:.2e}"),
                             T::text(r.autoStopsHere ? "yes" : "no"), T::number(r.seconds, "{:.3f}")});
    brief.insert(brief.end(), {T::number(r.largestMissing, "{:.2e}"), T::number(r.lastBounceShare, "{:.2e}"),
                               T::text(r.autoStopsHere ? "here" : ""), T::number(r.seconds, "{:.3f}")});
    tables.addRow(full, brief);
  }
  section.csvFiles.emplace_back("bounces.csv", tables.csv);
  LogLogPlot plot{"bounces_time.png",
                  "Background bounces, " + referenceMethod + ", " + channelLabel,
                  "wall time of the bounces (s)",
                  "relative error (dimensionless)",
                  {}};
  PlotSeries missing{"largest missing share of E_in", {}};
  std::vector<PlotSeries> probeSeries = probeErrorSeries(probes);
  for (const BounceRow& r : rows) {
    missing.points.emplace_back(r.seconds, r.largestMissing);
    addProbeErrors(probeSeries, r.seconds, r.atProbes.error);
  }
  plot.series.push_back(missing);
  plot.series.insert(plot.series.end(), probeSeries.begin(), probeSeries.end());
  section.plots.push_back(plot);
  section.markdown = fmt::format(
      "E_bkg (sun and sky parts) after b bounces through the matrix of the {} at {}, against the bounces run to "
      "convergence in the same run ({} bounces, until a bounce added less than {:g} of any facet's E_in). "
      "\"Largest missing share\" is max over facets of (converged − b bounces) / E_in.\n\n{}",
      referenceMethod, channelLabel, convergedBounces, kConverged, tables.shown.markdown());
  return section;
}

}  // namespace plenoscene
