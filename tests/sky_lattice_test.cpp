// The Fibonacci sky rule (irradiance/sky_lattice.h) against closed forms of formula (5).
#include "core/error.h"
#include "core/units.h"
#include "irradiance/sky_lattice.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("Fibonacci sky rule: equal weights summing to pi over unit directions of the upper hemisphere",
          "[sky_lattice]") {
  // Reference: ∫ cos θ dω = π over the hemisphere; Malley's map sends the lattice's u1 to
  // sin²θ, so Σ w cos θ = (π/N) Σ √(1 − u1) → ∫₀¹ √(1 − u) du · π = 2π/3 (midpoint rule in
  // u1, error O(N^-1.5) at the endpoint singularity of the derivative).
  for (int N : {1, 24, 180, 1620}) {
    const SkyQuadrature q = makeFibonacciSkyQuadrature(N);
    REQUIRE(q.size() == std::size_t(N));
    double sum = 0, cosine = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      CHECK(q.localDirections[k].length() == Approx(1).epsilon(1e-14));
      CHECK(q.localDirections[k].z > 0);
      sum += q.weights[k];
      cosine += q.weights[k] * q.localDirections[k].z;
    }
    CAPTURE(N);
    CHECK(std::abs(sum - kPi) < 1e-12);
    if (N >= 180) CHECK(std::abs(cosine - 2 * kPi / 3) < 2 * kPi / std::pow(N, 1.5));
  }
  CHECK_THROWS_AS(makeFibonacciSkyQuadrature(0), InputError);
}

TEST_CASE("Fibonacci sky rule: below a sphere it converges to the view factor", "[sky_lattice]") {
  // Reference: π Ls (1 − F), F = (R/d)² cos α (Howell: element to a sphere above its plane),
  // as in sky_irradiance_test.cpp. Bound: each node carries π/N; the nodes misjudged are
  // those within a node spacing √(π/N) (in projected solid angle) of the silhouette, whose
  // projected length is 2π sin β (β = 9.6° its half-angle): an error of at most
  // 2π sin β √(N/π) · π/N, relative to π. Plus the tessellation (2.3e-4, adaptive test).
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 2 * 21 * 21), sphere(2, 2400, {0, 0, 12})});
  const Scene scene = makeScene(document);
  std::size_t facet = 0;
  for (std::size_t f = 0; f < 2 * 21 * 21; ++f) {
    const Vec3f& c = scene.facets.centroid_m[f];
    if (c.x * c.x + c.y * c.y < scene.facets.centroid_m[facet].x * scene.facets.centroid_m[facet].x +
                                    scene.facets.centroid_m[facet].y * scene.facets.centroid_m[facet].y) {
      facet = f;
    }
  }
  const Vec3f c = scene.facets.centroid_m[facet];
  const double R = 2, h = 12, d = std::sqrt(c.x * c.x + c.y * c.y + (h - c.z) * (h - c.z));
  const double Ls = linear(AtmosphereValues{}.Ls_400, AtmosphereValues{}.Ls_700, 450);
  const double expected = kPi * Ls * (1 - (R / d) * (R / d) * ((h - c.z) / d));
  const RayTracer tracer(scene.mesh, scene.facets);
  for (int N : {256, 1024, 4096}) {
    StageStats stats;
    const SpectralField E = computeSkyIrradiance(scene, tracer, makeFibonacciSkyQuadrature(N), stats, false);
    const double bound = 2 * kPi * (R / h) * std::sqrt(N / kPi) / N + 2.3e-4;
    CAPTURE(N, E.at(facet, 0), expected, bound);
    CHECK(std::abs(E.at(facet, 0) / expected - 1) < bound);
  }
}

TEST_CASE("Fibonacci sky rule: the nearest node by the inverse mapping is within a quarter spacing of the nearest",
          "[sky_lattice]") {
  // Reference: brute force over every node. The lookup table answers for the centre of a
  // cell of a grid four times finer than the node spacing √(π/N), so its node is at most
  // about a quarter spacing farther than the true nearest one.
  for (int N : {48, 180, 720}) {
    const SkyQuadrature q = makeFibonacciSkyQuadrature(N);
    const double spacing = std::sqrt(kPi / N);
    std::uint64_t state = 12345;
    for (int trial = 0; trial < 2000; ++trial) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double u1 = (state >> 11) * 0x1.0p-53;
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double u2 = (state >> 11) * 0x1.0p-53;
      const Vec3d d(std::sqrt(u1) * std::cos(2 * kPi * u2), std::sqrt(u1) * std::sin(2 * kPi * u2), std::sqrt(1 - u1));
      double best = -1;
      for (const Vec3d& node : q.localDirections) best = std::max(best, node ^ d);
      const double found = q.localDirections[q.nearestNode(d)] ^ d;
      CAPTURE(N, u1, u2);
      CHECK(std::acos(std::min(1.0, found)) <= std::acos(std::min(1.0, best)) + 0.3 * spacing);
    }
  }
}
