#include "irradiance/gathering_refinement.h"

#include "irradiance/background_irradiance.h"
#include "irradiance/gathering_transport.h"
#include "irradiance/open_irradiance.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace plenoscene {
namespace {

constexpr int kMostRounds = 4;
constexpr std::uint32_t kSmallestGrowth = 4, kLargestGrowth = 64;
constexpr std::size_t kListedFacets = 20;

// The power of two at least x, within [kSmallestGrowth, kLargestGrowth].
std::uint32_t growthFor(double x) {
  std::uint32_t g = kSmallestGrowth;
  while (g < kLargestGrowth && g < x) g *= 2;
  return g;
}

// Traces again the rows of `matrix` above the share, as the header says.
TransportMatrix refineGathering(const Scene& scene, const RayTracer& tracer, TransportMatrix matrix,
                                const SpectralField& E_dir, const SpectralField& E_sky, const RayFilter* filter,
                                StageStats& stats, GatheringErrorSummary& summary) {
  const std::size_t n = scene.facets.size();
  const double share = scene.accuracy.componentShare();
  const auto most = static_cast<std::uint32_t>(scene.background.maxRaysPerFacet);
  const std::string unit = "W m-2 nm-1";
  SpectralField sun("sun", unit, scene.grid, n), sky("sky", unit, scene.grid, n), stderrOf("se", unit, scene.grid, n);
  const std::vector<BounceTerm> firstBounce{{&E_dir, true, &sun}, {&E_sky, false, &sky}};
  gatherBounce(scene, matrix, firstBounce, &stderrOf);
  for (int round = 0; round < kMostRounds; ++round) {
    SpectralField first = sun;  // the first bounce, formula (6): its sun and sky parts
    for (std::size_t i = 0; i < first.values.size(); ++i) first.values[i] += sky.values[i];
    const std::vector<double> relative = relativeGatheringError(scene, stderrOf, E_dir, E_sky, first);
    std::vector<std::uint32_t> more(n, 0), traced;
    for (std::size_t t = 0; t < n; ++t) {
      if (relative[t] <= share || matrix.raysOfRow[t] == 0 || matrix.raysOfRow[t] >= most) continue;
      const double needed = relative[t] / share;  // the error falls as 1/√K
      more[t] = std::min<std::uint32_t>(most, matrix.raysOfRow[t] * growthFor(needed * needed));
      traced.push_back(static_cast<std::uint32_t>(t));
    }
    if (traced.empty()) break;
    const TransportMatrix again =
        buildGatheringTransport(scene, tracer, more, scene.background.seed, stats, false, filter);
    matrix = replaceRows(matrix, again);
    summary.rounds = round + 1;
    if (round + 1 < kMostRounds) gatherBounce(scene, matrix, firstBounce, &stderrOf, traced);  // the other rows hold
  }
  return matrix;
}

}  // namespace

std::vector<double> relativeGatheringError(const Scene& scene, const SpectralField& E_bkg_stderr,
                                           const SpectralField& E_dir, const SpectralField& E_sky,
                                           const SpectralField& E_bkg) {
  std::vector<double> floor = openHorizontalIrradiance(scene);
  for (double& E : floor) E *= AccuracySettings::kDarkFloor;
  const FacetTable& facets = scene.facets;
  std::vector<double> relative(facets.size(), 0.0);
  for (std::size_t t = 0; t < facets.size(); ++t) {
    if (!facets.valid[t]) continue;
    for (std::size_t c = 0; c < floor.size(); ++c) {
      const double reference = std::max(double(E_dir.at(t, c)) + E_sky.at(t, c) + E_bkg.at(t, c), floor[c]);
      relative[t] = std::max(relative[t], AccuracySettings::kCoverage * E_bkg_stderr.at(t, c) / reference);
    }
  }
  return relative;
}

TransportMatrix buildSceneGatheringTransport(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                                             const SpectralField& E_sky, const RayFilter* filter, StageStats& stats,
                                             bool showProgress, GatheringErrorSummary& summary) {
  const BackgroundSettings& b = scene.background;
  const auto start = std::chrono::steady_clock::now();
  TransportMatrix matrix = buildGatheringTransport(scene, tracer, b.raysPerFacet, b.seed, stats, showProgress, filter);
  if (!b.errorControlledRays) return matrix;
  stats.method = fmt::format(
      "{} to {} cosine-weighted Fibonacci-lattice rays per facet, more where the estimated error exceeds {:.3g}",
      b.raysPerFacet, b.maxRaysPerFacet, scene.accuracy.componentShare());
  matrix = refineGathering(scene, tracer, std::move(matrix), E_dir, E_sky, filter, stats, summary);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();  // with the error estimates
  return matrix;
}

void summariseGatheringError(const Scene& scene, const TransportMatrix& matrix, const std::vector<double>& relative,
                             GatheringErrorSummary& summary) {
  summary.share = scene.accuracy.componentShare();
  double squares = 0, rays = 0;
  for (std::size_t t = 0; t < relative.size(); ++t) {
    if (!scene.facets.valid[t]) continue;
    ++summary.facets;
    squares += relative[t] * relative[t];
    rays += matrix.raysOfRow[t];
    summary.mostRays = std::max(summary.mostRays, matrix.raysOfRow[t]);
    summary.largest = std::max(summary.largest, relative[t]);
    if (relative[t] > summary.share) {
      ++summary.aboveTolerance;
      if (summary.shortFacets.size() < kListedFacets) summary.shortFacets.push_back(static_cast<std::uint32_t>(t));
    }
  }
  if (summary.facets == 0) return;
  summary.rms = std::sqrt(squares / summary.facets);
  summary.meanRays = rays / summary.facets;
}

}  // namespace plenoscene
