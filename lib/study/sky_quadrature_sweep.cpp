#include "study/sky_quadrature_sweep.h"

#include "core/local_frame.h"
#include "core/progress.h"
#include "irradiance/adaptive_sky_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "irradiance/sky_lattice.h"
#include "study/observed_order.h"
#include "study/sweep_rows.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>

namespace plenoscene {
namespace {

// Orders are fitted to the rows with at least this many rays at the probe: below it the
// rules have not reached their asymptotic regime.
constexpr std::uint64_t kOrderFitRays = 150;

struct Setting {
  std::string series;
  long samples;
  std::string layout;
  int zenithNodes;
  bool adaptive;
  SkyQuadrature quadrature;        // fixed rules
  AdaptiveSkySettings refinement;  // adaptive rules
};

// E_sky at one facet by a fixed rule, V traced against `tracer`; returns the rays.
std::uint64_t skyAtFacet(const Scene& scene, const RayTracer& tracer, std::size_t f, const SkyQuadrature& q,
                         std::vector<float>& out) {
  const SkyRadiance& sky = scene.atmosphere->sky();
  const Vec3f& n = scene.facets.normal[f];
  const LocalFrame frame = LocalFrame::fromNormal(Vec3d(n.x, n.y, n.z));
  std::vector<Vec3d> world;
  std::vector<Vec3f> directions;
  std::vector<double> weights;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Vec3d d = frame.worldFromLocal(q.localDirections[k]);
    if (!sky.covers(d)) continue;
    world.push_back(d);
    directions.emplace_back(float(d.x), float(d.y), float(d.z));
    weights.push_back(q.weights[k]);
  }
  std::vector<std::uint8_t> occluded(directions.size());
  tracer.occludedFromPoint(rayOriginAbove(scene.facets, f), directions.data(), directions.size(),
                           std::numeric_limits<float>::infinity(), occluded.data());
  const std::unique_ptr<SkyAccumulator> accumulator = sky.makeAccumulator();
  accumulator->addVisible(world.data(), weights.data(), occluded.data(), world.size());  // (4)
  out.assign(scene.grid.size(), 0.f);
  accumulator->finish(out.data());  // (5)
  return directions.size();
}

std::vector<Setting> settingsOf(bool quick) {
  const std::vector<long> counts =
      quick ? std::vector<long>{24, 48, 180, 720, 1620} : std::vector<long>{24, 48, 180, 720, 1620, 6480};
  std::vector<Setting> settings;
  for (QuadratureRule rule : {QuadratureRule::Rectangle, QuadratureRule::Trapezoid, QuadratureRule::GaussLegendre}) {
    for (long n : counts) {
      const SkySampling s = SkySampling::fromTotal(rule, n);
      settings.push_back({nameOf(rule),
                          n,
                          fmt::format("{} x {}", s.zenithSamples, s.azimuthSamples),
                          s.zenithSamples,
                          false,
                          SkyQuadrature::make(s),
                          {}});
    }
  }
  for (long n : counts)
    settings.push_back({"fibonacci", n, "lattice", 0, false, makeFibonacciSkyQuadrature(int(n)), {}});
  // The adaptive rule costs more per ray (its rays graze the edges): fewer settings.
  const int depth = 3;
  for (long n : quick ? std::vector<long>{24, 48, 180} : std::vector<long>{24, 48, 180, 720}) {
    const SkySampling s = SkySampling::fromTotal(QuadratureRule::Rectangle, n);  // the same split into cells
    settings.push_back({fmt::format("adaptive, depth {}", depth),
                        n,
                        fmt::format("{} x {}, depth {}", s.zenithSamples, s.azimuthSamples, depth),
                        s.zenithSamples,
                        true,
                        {},
                        {s.zenithSamples, s.azimuthSamples, depth}});
  }
  for (int d = 0; d <= (quick ? 3 : 4); ++d) {
    settings.push_back({"adaptive 6 x 30", 180, fmt::format("6 x 30, depth {}", d), 6, true, {}, {6, 30, d}});
  }
  return settings;
}

double relativeError(double value, double reference, double openReference) {
  return (value - reference) / (reference > 0 ? reference : openReference);
}

}  // namespace

SkyQuadratureSweep runSkyQuadratureSweep(const StudyContext& context) {
  const Scene& scene = context.scene;
  const std::size_t c = context.channel;
  const RayTracer empty(LocalMesh{}, FacetTable{});  // V = 1 everywhere
  SkyQuadratureSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = scene.grid.label(c);
  const std::size_t openFacet = context.probes.front().facet;

  // References, in the same run.
  const bool quick = context.options.quick;
  // Adaptive refinement far finer than any row, checked on another cell grid.
  const AdaptiveSkySettings fine{quick ? 32 : 64, quick ? 128 : 256, quick ? 5 : 7, 10};
  const AdaptiveSkySettings check{quick ? 24 : 48, quick ? 96 : 192, quick ? 4 : 6, 10};
  const SkySampling openRule =
      SkySampling::productRule(QuadratureRule::GaussLegendre, quick ? 200 : 400, quick ? 800 : 1600);
  const SkySampling openCheck =
      SkySampling::productRule(QuadratureRule::Rectangle, openRule.zenithSamples, openRule.azimuthSamples);
  sweep.referenceMethod = "adaptive " + fine.description();
  sweep.checkMethod = "adaptive " + check.description();
  sweep.openReferenceMethod = fmt::format("gauss {} x {}, V = 1", openRule.zenithSamples, openRule.azimuthSamples);
  sweep.openCheckMethod = fmt::format("rectangle {} x {}, V = 1", openCheck.zenithSamples, openCheck.azimuthSamples);
  std::vector<float> E(scene.grid.size());
  AdaptiveSkyIntegrator reference(scene, context.tracer, fine), referenceCheck(scene, context.tracer, check);
  for (const Probe& p : context.probes) {
    reference.integrate(p.facet, E.data());
    sweep.reference.push_back(E[c]);
    referenceCheck.integrate(p.facet, E.data());
    sweep.referenceCheck.push_back(E[c]);
  }
  skyAtFacet(scene, empty, openFacet, SkyQuadrature::make(openRule), E);
  sweep.openReference = E[c];
  skyAtFacet(scene, empty, openFacet, SkyQuadrature::make(openCheck), E);
  sweep.openReferenceCheck = E[c];

  const std::vector<Setting> settings = settingsOf(quick);
  Progress progress("study: sky quadrature", settings.size(), context.options.showProgress);
  const std::size_t validFacets = scene.facets.size() - scene.facets.degenerateCount;
  for (const Setting& s : settings) {
    SkySweepRow row{s.series, s.samples, s.layout, s.zenithNodes, {}, {}, 0, 0};
    StageStats stats;
    SpectralField field;
    if (s.adaptive) {
      field = computeAdaptiveSkyIrradiance(scene, context.tracer, s.refinement, stats, false);
      AdaptiveSkyIntegrator atProbe(scene, context.tracer, s.refinement), open(scene, empty, s.refinement);
      for (const Probe& p : context.probes)
        row.probes.push_back({field.at(p.facet, c), 0, atProbe.integrate(p.facet, E.data())});
      row.open.rays = open.integrate(openFacet, E.data());
      row.open.value = E[c];
    } else {
      field = computeSkyIrradiance(scene, context.tracer, s.quadrature, stats, false);
      for (const Probe& p : context.probes) {
        row.probes.push_back({field.at(p.facet, c), 0, skyAtFacet(scene, context.tracer, p.facet, s.quadrature, E)});
      }
      row.open.rays = skyAtFacet(scene, empty, openFacet, s.quadrature, E);
      row.open.value = E[c];
    }
    for (std::size_t i = 0; i < row.probes.size(); ++i) {
      row.probes[i].error = relativeError(row.probes[i].value, sweep.reference[i], sweep.openReference);
    }
    row.open.error = relativeError(row.open.value, sweep.openReference, sweep.openReference);
    row.meanRaysPerFacet = validFacets ? double(stats.rays) / double(validFacets) : 0;
    row.seconds = stats.seconds;
    sweep.rows.push_back(row);
    progress.add(1);
  }
  return sweep;
}

StudySection SkyQuadratureSweep::section() const {
  StudySection section;
  section.title = "Sky quadrature (formula 5; the paper's Table 1)";
  const std::string openLabel = probes.front().label + ", V = 1";

  SweepTables tables(csvHeadersPerProbe({"rule", "samples", "layout", "zenith_nodes"}, probes,
                                        {"_E_sky_W_m-2_nm-1", "_relative_error", "_rays"},
                                        {"open_v1_E_sky_W_m-2_nm-1", "open_v1_relative_error", "open_v1_directions",
                                         "mean_rays_per_facet", "wall_seconds_all_facets"}),
                     shownHeadersPerProbe({"rule", "N", "layout"}, probes, "error: ", " (rays)",
                                          {"error: " + openLabel, "mean rays per facet", "time, all facets (s)"}));
  using T = StudyTable;
  for (const SkySweepRow& r : rows) {
    std::vector<T::Cell> full{T::text(r.series), T::number(double(r.samples), "{:.0f}"), T::text(r.layout),
                              T::number(r.zenithNodes, "{:.0f}")};
    std::vector<T::Cell> brief{T::text(r.series), T::number(double(r.samples), "{:.0f}"), T::text(r.layout)};
    for (const SkySweepValue& v : r.probes) {
      full.insert(full.end(),
                  {T::number(v.value, "{:.6g}"), T::number(v.error, "{:+.2e}"), T::number(double(v.rays), "{:.0f}")});
      brief.push_back(T::text(fmt::format("{:+.2e} ({})", v.error, v.rays)));
    }
    full.insert(full.end(), {T::number(r.open.value, "{:.6g}"), T::number(r.open.error, "{:+.2e}"),
                             T::number(double(r.open.rays), "{:.0f}"), T::number(r.meanRaysPerFacet, "{:.1f}"),
                             T::number(r.seconds, "{:.3f}")});
    brief.insert(brief.end(), {T::number(r.open.error, "{:+.2e}"), T::number(r.meanRaysPerFacet, "{:.0f}"),
                               T::number(r.seconds, "{:.3f}")});
    tables.addRow(full, brief);
  }
  section.csvFiles.emplace_back("sky_quadrature.csv", tables.csv);

  StudyTable references({"probe", "facet", "reference E_sky (W m-2 nm-1)", "method", "check (W m-2 nm-1)",
                         "check method", "relative difference"});
  for (std::size_t i = 0; i < probes.size(); ++i) {
    references.addRow({T::text(probes[i].label), T::number(double(probes[i].facet), "{:.0f}"),
                       T::number(reference[i], "{:.7g}"), T::text(referenceMethod),
                       T::number(referenceCheck[i], "{:.7g}"), T::text(checkMethod),
                       T::number(relativeError(referenceCheck[i], reference[i], openReference), "{:+.2e}")});
  }
  references.addRow({T::text(openLabel), T::number(double(probes.front().facet), "{:.0f}"),
                     T::number(openReference, "{:.7g}"), T::text(openReferenceMethod),
                     T::number(openReferenceCheck, "{:.7g}"), T::text(openCheckMethod),
                     T::number(openReferenceCheck / openReference - 1, "{:+.2e}")});
  section.csvFiles.emplace_back("sky_quadrature_references.csv", references);

  // Observed orders per series: error ∝ rays^-p.
  std::vector<std::string> series;
  for (const SkySweepRow& r : rows) {
    if (series.empty() || series.back() != r.series) series.push_back(r.series);
  }
  std::vector<std::string> orderHeaders{"series"};
  for (const Probe& p : probes) orderHeaders.push_back(p.label);
  orderHeaders.push_back(openLabel);
  StudyTable orders(orderHeaders);
  for (const std::string& name : series) {
    std::vector<T::Cell> row{T::text(name)};
    for (std::size_t i = 0; i <= probes.size(); ++i) {
      std::vector<std::pair<double, double>> points;
      bool exact = true;
      for (const SkySweepRow& r : rows) {
        const SkySweepValue& v = i < probes.size() ? r.probes[i] : r.open;
        if (r.series != name || v.rays < kOrderFitRays) continue;
        points.emplace_back(double(v.rays), v.error);
        exact &= std::abs(v.error) < 1e-6;
      }
      const std::optional<double> p = observedOrder(points);
      row.push_back(exact && !points.empty() ? T::text("exact (< 1e-6)") : p ? T::number(*p, "{:.2f}") : T::text("-"));
    }
    orders.addRow(row);
  }
  section.csvFiles.emplace_back("sky_quadrature_orders.csv", orders);

  // Plots: error against the stage's wall time per probe; against rays for V = 1.
  const auto plotOf = [&](std::size_t i, bool againstRays) {
    LogLogPlot plot;
    const std::string label = i < probes.size() ? probes[i].label : openLabel;
    const std::string key = i < probes.size() ? probes[i].key : "open_v1";
    plot.file = fmt::format("sky_{}_{}.png", key, againstRays ? "rays" : "time");
    plot.title = fmt::format("E_sky at {}, {}", label, channelLabel);
    plot.xLabel = againstRays ? "rays (directions) at the facet (count)" : "wall time of the sky stage, all facets (s)";
    plot.yLabel = "|relative error| (dimensionless)";
    for (const std::string& name : series) {
      PlotSeries s{name, {}};
      for (const SkySweepRow& r : rows) {
        if (r.series != name) continue;
        const SkySweepValue& v = i < probes.size() ? r.probes[i] : r.open;
        s.points.emplace_back(againstRays ? double(v.rays) : r.seconds, std::abs(v.error));
      }
      plot.series.push_back(s);
    }
    return plot;
  };
  for (std::size_t i = 0; i < probes.size(); ++i) section.plots.push_back(plotOf(i, false));
  for (std::size_t i = 0; i < probes.size(); ++i) section.plots.push_back(plotOf(i, true));
  section.plots.push_back(plotOf(probes.size(), true));

  section.markdown = fmt::format(
      "E_sky at {} for each rule and count, on every facet (the wall time) and read at the probes with their "
      "true visibility, and at the {} with V = 1 (the smooth integrand of an unoccluded facet). Errors are "
      "relative to the references below (to the V = 1 reference where a reference is 0); the number in "
      "brackets is the rays traced at the probe. `fibonacci` is the cosine-weighted "
      "Fibonacci lattice; `adaptive` traces V at the corners of N cells and refines the cells "
      "whose corner visibilities differ (`lib/irradiance/adaptive_sky_irradiance.h`); at depth 0 it refines "
      "nothing.\n\nReferences (same run):\n\n{}\nRows (time: the sky stage on every facet):\n\n{}\n"
      "Observed order p (error ∝ rays^-p, least squares over the rows with at least {} rays at the probe):\n\n{}",
      channelLabel, probes.front().label, references.markdown(), tables.shown.markdown(), kOrderFitRays,
      orders.markdown());
  return section;
}

}  // namespace plenoscene
