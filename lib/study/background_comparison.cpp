#include "study/background_comparison.h"

#include "core/wall_clock.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_refinement.h"
#include "irradiance/gathering_transport.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>

namespace plenoscene {

namespace {

// The matrix `build` returns, with its wall time and rays.
BackgroundReference timedBuild(std::string method, const std::function<TransportMatrix(StageStats&)>& build) {
  BackgroundReference r;
  r.method = std::move(method);
  StageStats stats;
  const auto start = std::chrono::steady_clock::now();
  r.matrix = build(stats);
  r.buildSeconds = secondsSince(start);
  r.rays = stats.rays;
  return r;
}

}  // namespace

BackgroundReference buildBackgroundReference(const StudyContext& context) {
  const Scene& scene = context.scene;
  const bool progress = context.options.showProgress;
  if (scene.facets.size() <= kExactReferenceFacets) {
    return timedBuild("exact pair sum", [&](StageStats& stats) {
      return buildExactTransport(scene, context.tracer, scene.background.nearFieldRatio, stats, progress);
    });
  }
  const int K = 4096;
  return timedBuild("gathering, K = " + std::to_string(K), [&](StageStats& stats) {
    return buildGatheringTransport(scene, context.tracer, K, scene.background.seed + 1, stats, progress);
  });
}

BackgroundReference buildSceneGathering(const StudyContext& context) {
  const Scene& scene = context.scene;
  const BackgroundSettings& b = scene.background;
  const std::string method = b.errorControlledRays ? fmt::format("gathering, K = {} to {} (the scene's error control)",
                                                                 b.raysPerFacet, b.maxRaysPerFacet)
                                                   : fmt::format("gathering, K = {} (the scene's)", b.raysPerFacet);
  return timedBuild(method, [&](StageStats& stats) {
    GatheringErrorSummary summary;
    return buildSceneGatheringTransport(scene, context.tracer, context.baseline.E_dir, context.baseline.E_sky, nullptr,
                                        stats, false, summary);
  });
}

OneBounce bounceOnce(const Scene& scene, const TransportMatrix& matrix, const SpectralField& E_dir,
                     const SpectralField* E_sky) {
  const std::size_t n = scene.facets.size();
  const std::string unit = "W m-2 nm-1";
  OneBounce b{{"E_bkg_sun", unit, scene.grid, n},
              {"E_bkg_sky", unit, scene.grid, n},
              {"E_bkg", unit, scene.grid, n},
              {"E_bkg_stderr", unit, scene.grid, n},
              0};
  std::vector<BounceTerm> terms{{&E_dir, true, &b.sun}};
  if (E_sky) terms.push_back({E_sky, false, &b.sky});
  const auto start = std::chrono::steady_clock::now();
  gatherBounce(scene, matrix, terms, &b.stderr_);  // (6)–(12)
  b.seconds = secondsSince(start);
  for (std::size_t i = 0; i < b.total.values.size(); ++i) b.total.values[i] = b.sun.values[i] + b.sky.values[i];
  return b;
}

FieldError errorAgainst(const Scene& scene, const SpectralField& E, const SpectralField& reference,
                        const SpectralField* stderr_, std::size_t c) {
  FieldError e;
  for (std::size_t f = 0; f < E.facetCount; ++f) e.largest = std::max(e.largest, double(reference.at(f, c)));
  if (e.largest <= 0) return e;
  double area = 0, sum = 0, sumReference = 0;
  for (std::size_t f = 0; f < E.facetCount; ++f) {
    const double s = scene.facets.area_m2[f];
    sum += s * E.at(f, c), sumReference += s * reference.at(f, c);
    if (reference.at(f, c) <= 0) continue;
    area += s;
    e.rms += s * std::pow((E.at(f, c) - reference.at(f, c)) / e.largest, 2);
    if (stderr_) e.meanStderr += s * stderr_->at(f, c) / e.largest;
  }
  e.rms = std::sqrt(e.rms / area);
  e.meanStderr /= area;
  e.total = sum / sumReference - 1;
  return e;
}

}  // namespace plenoscene
