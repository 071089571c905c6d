// Gathering to the tolerance (irradiance/gathering_refinement.h) and the honesty of its
// estimate E_bkg_stderr. Reference: the exact pair sum of the same scene (every facing pair,
// form factors; its own error, about 0.1/ratio² = 1e-4 of each entry, is far below the
// gathering errors measured here), through the same single bounce.
#include "core/units.h"
#include "irradiance/gathering_refinement.h"
#include "scene_fixtures.h"
#include "simulate/simulation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// A sphere over a ground, sun 30° from the zenith, one bounce.
json sphereOverGround(const json& background) {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 60}};
  d["accuracy"]["background"] = background;
  d["geometry"] = {rectangle(6, 6, 1800), sphere(1, 400, {0, 0, 2.5})};
  return d;
}

IrradianceResult gatheredIrradiance(const Scene& scene) {
  const RayTracer tracer(scene.mesh, scene.facets);
  return computeIrradiance(scene, tracer, false);
}

struct Honesty {
  double honestShare = 0;  // facets whose true error is within 2 E_bkg_stderr
  double estimatedRms = 0, trueRms = 0;
  std::size_t facets = 0;
};

// Over the facets that receive a background, at every channel.
Honesty honestyOf(const IrradianceResult& gathered, const IrradianceResult& exact) {
  Honesty h;
  std::size_t honest = 0;
  double estimated = 0, truth = 0;
  const SpectralField& E = gathered.background.E_bkg;
  for (std::size_t i = 0; i < E.values.size(); ++i) {
    if (exact.background.E_bkg.values[i] <= 0) continue;
    const double error = std::abs(E.values[i] - exact.background.E_bkg.values[i]);
    const double estimate = AccuracySettings::kCoverage * gathered.background.E_bkg_stderr.values[i];
    ++h.facets;
    honest += error <= estimate;
    estimated += estimate * estimate;
    truth += error * error;
  }
  h.honestShare = double(honest) / h.facets;
  h.estimatedRms = std::sqrt(estimated / h.facets);
  h.trueRms = std::sqrt(truth / h.facets);
  return h;
}

}  // namespace

TEST_CASE("Gathering: 2 E_bkg_stderr, the rays taken as independent, is an upper estimate of the lattice's error",
          "[background]") {
  // Measured here: with 64 rays the true error is within the estimate on 86 % of the facets
  // (facets whose rays all miss a small source have an estimate of 0), with 256 on 96 %; the
  // estimate's RMS is 5.6 and 7.7 times the true RMS (the shifted lattice converges faster
  // than independent rays).
  const IrradianceResult exact =
      gatheredIrradiance(makeScene(sphereOverGround({{"estimator", "exact"}, {"bounces", 1}})));
  for (const auto& [K, honestAtLeast] : {std::pair{64, 0.8}, std::pair{256, 0.95}}) {
    const IrradianceResult gathered =
        gatheredIrradiance(makeScene(sphereOverGround({{"estimator", "gathering"}, {"rays", K}, {"bounces", 1}})));
    const Honesty h = honestyOf(gathered, exact);
    CAPTURE(K, h.facets, h.honestShare, h.estimatedRms, h.trueRms);
    CHECK(h.facets > 1000);
    CHECK(h.honestShare >= honestAtLeast);
    CHECK(h.estimatedRms >= h.trueRms);
    CHECK(h.estimatedRms <= 10 * h.trueRms);
  }
}

TEST_CASE("Gathering to the tolerance: rows above the share get more rays; the estimate falls within it",
          "[background]") {
  json doc = sphereOverGround({{"estimator", "gathering"}, {"bounces", 1}, {"max_rays", 4096}});
  doc["accuracy"]["tolerance"] = 0.01;
  const Scene scene = makeScene(doc);
  const IrradianceResult controlled = gatheredIrradiance(scene);
  const GatheringErrorSummary& e = controlled.background.gatheringError;
  CAPTURE(e.largest, e.rms, e.meanRays, e.mostRays, e.rounds, e.aboveTolerance);
  CHECK(e.share == Approx(0.01 / std::sqrt(3.0)));
  CHECK(e.rounds >= 1);
  CHECK(e.mostRays > 64);
  CHECK(e.meanRays < 4096);
  // Every facet within its share, unless it reached the limit.
  const std::vector<double> relative =
      relativeGatheringError(scene, controlled.background.E_bkg_stderr, controlled.E_dir, controlled.E_sky,
                             controlled.background.E_bkg);
  for (std::size_t t = 0; t < relative.size(); ++t) {
    if (controlled.background.transport.raysOfRow[t] < 4096) CHECK(relative[t] <= e.share);
  }
  // Against the exact pair sum: the true error, relative as the tolerance defines it, is
  // within the share on at least 90 % of the facets.
  const IrradianceResult exact =
      gatheredIrradiance(makeScene(sphereOverGround({{"estimator", "exact"}, {"bounces", 1}})));
  const SpectralField trueError = [&] {
    SpectralField d = controlled.background.E_bkg;
    for (std::size_t i = 0; i < d.values.size(); ++i) {
      d.values[i] =
          static_cast<float>(std::abs(d.values[i] - exact.background.E_bkg.values[i]) / AccuracySettings::kCoverage);
    }
    return d;
  }();
  const std::vector<double> trueRelative =
      relativeGatheringError(scene, trueError, controlled.E_dir, controlled.E_sky, exact.background.E_bkg);
  const auto within = std::count_if(trueRelative.begin(), trueRelative.end(), [&](double r) { return r <= e.share; });
  CHECK(double(within) / double(trueRelative.size()) >= 0.9);
}

TEST_CASE("Gathering: \"rays\" fixes K and excludes \"max_rays\"", "[background]") {
  const Scene fixed = makeScene(sphereOverGround({{"rays", 32}}));
  CHECK_FALSE(fixed.background.errorControlledRays);
  CHECK(fixed.background.raysPerFacet == 32);
  CHECK(makeScene(sphereOverGround(json::object())).background.errorControlledRays);
  CHECK_THROWS_WITH(makeScene(sphereOverGround({{"rays", 32}, {"max_rays", 64}})),
                    Catch::Contains("max_rays") && Catch::Contains("rays"));
  CHECK_THROWS_WITH(makeScene(sphereOverGround({{"max_rays", 8}})), Catch::Contains("max_rays"));
}
