// Adaptive refinement of the sky integral at visibility edges
// (irradiance/adaptive_sky_irradiance.h) against closed forms: π·Ls over an open facet,
// and the view factor of a sphere from a facet below it, where it must converge with
// order ≥ 1 in rays and beat the Gauss product rule at equal rays.
#include "core/units.h"
#include "irradiance/adaptive_sky_irradiance.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

double Ls450() { return linear(kAtmosphere.Ls_400, kAtmosphere.Ls_700, 450); }

struct Result {
  double E;
  std::uint64_t rays;
};

Result adaptive(const Scene& scene, const RayTracer& tracer, std::size_t facet, const AdaptiveSkySettings& s) {
  AdaptiveSkyIntegrator integrator(scene, tracer, s);
  std::vector<float> E(scene.grid.size());
  const std::uint64_t rays = integrator.integrate(facet, E.data());
  return {E[0], rays};
}

// The scene of METHOD.md §4 with a coarse ground (21 × 21 cells; the ground is coplanar
// with the facet and hides none of its sky) and the facet nearest the centre below the
// sphere, with its view factor F = (R/d)² cos α (Howell's catalogue: differential planar
// element to a sphere wholly above its plane).
struct BelowSphere {
  Scene scene;
  std::size_t facet = 0;
  double expected = 0;  // π Ls (1 − F) at 450 nm
};

BelowSphere belowSphere() {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 2 * 21 * 21), sphere(2, 2400, {0, 0, 12})});
  BelowSphere b{makeScene(document)};
  for (std::size_t f = 0; f < 2 * 21 * 21; ++f) {
    const Vec3f& c = b.scene.facets.centroid_m[f];
    const Vec3f& n = b.scene.facets.centroid_m[b.facet];
    if (c.x * c.x + c.y * c.y < n.x * n.x + n.y * n.y) b.facet = f;
  }
  const Vec3f c = b.scene.facets.centroid_m[b.facet];
  const double R = 2, h = 12, d = std::sqrt(c.x * c.x + c.y * c.y + (h - c.z) * (h - c.z));
  b.expected = kPi * Ls450() * (1 - (R / d) * (R / d) * ((h - c.z) / d));
  return b;
}

}  // namespace

TEST_CASE("Adaptive sky: an open facet gets pi Ls, with no ray finding geometry", "[adaptive_sky]") {
  // Reference: formula (5) with V = 1 and constant Ls: π Ls. The open sky is the Gauss
  // rule, exact here to rounding (sky_quadrature_test.cpp); nothing is hidden, so no cell
  // is refined and the rays are the (n_θ + 1) × n_φ corners less the n_φ − 1 copies of
  // the zenith, and the n_φ horizon corners 0.057° above the plane.
  json document = baseScene();
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  const Scene scene = makeScene(document);
  const RayTracer tracer(scene.mesh, scene.facets);
  for (int depth : {0, 4}) {
    const Result r = adaptive(scene, tracer, 0, {8, 24, depth});
    CAPTURE(depth, r.E);
    CHECK(std::abs(r.E - kPi * Ls450()) <= 2e-7 * kPi * Ls450());
    CHECK(r.rays == std::uint64_t(9 * 24 - 23));
  }
}

TEST_CASE("Adaptive sky: below a sphere, refinement converges to the view factor and beats the Gauss rule per ray",
          "[adaptive_sky]") {
  // Reference: π Ls (1 − F) as above. The polyhedral sphere is inscribed in the true one:
  // its silhouette seen from below is smaller by at most the chord sagitta of 48 segments
  // (1 − cos(π/48) = 0.21 % in radius) and of bands 6.9° apart (0.18 %), so F is smaller
  // by < 0.8 % and E larger by < 0.8 % · F/(1 − F) = 2.3e-4.
  const BelowSphere b = belowSphere();
  const RayTracer tracer(b.scene.mesh, b.scene.facets);
  const double tessellation = 2.3e-4;
  std::cout << "\nAdaptive sky below the sphere (reference pi Ls (1 - F) = " << b.expected << "):\n";
  std::vector<Result> byDepth;
  for (int depth = 0; depth <= 6; ++depth) {
    byDepth.push_back(adaptive(b.scene, tracer, b.facet, {6, 30, depth}));
    std::cout << "  cells 6 x 30, depth " << depth << ": rays " << byDepth.back().rays << ", relative error "
              << byDepth.back().E / b.expected - 1 << "\n";
  }
  const double converged = byDepth.back().E;
  CHECK(converged / b.expected - 1 > -1e-4);
  CHECK(converged / b.expected - 1 < tessellation + 1e-4);
  // Each level about doubles the rays; the distance to the converged value must at least
  // halve (order ≥ 1 in rays, where a product rule at an edge has 1/2).
  for (int depth = 0; depth < 5; ++depth) {
    CAPTURE(depth);
    CHECK(std::abs(byDepth[depth + 1].E - converged) < 0.5 * std::abs(byDepth[depth].E - converged));
    CHECK(byDepth[depth + 1].rays < 2.1 * byDepth[depth].rays);
  }
  // The Gauss product rule with as many rays as depth 3 traced (n_θ ≈ √(N/4), n_φ ≈ 4 n_θ),
  // both against the converged value (the polyhedral sphere's, free of the tessellation).
  const int zenith = int(std::lround(std::sqrt(byDepth[3].rays / 4.0))), azimuth = int(byDepth[3].rays) / zenith;
  json document = baseScene();
  document["accuracy"] = skySampling("gauss", zenith, azimuth);
  document["geometry"] = json::array({rectangle(10, 10, 2 * 21 * 21), sphere(2, 2400, {0, 0, 12})});
  const double gaussError = std::abs(computeIrradiance(makeScene(document)).E_sky.at(b.facet, 0) / converged - 1);
  const double errorAtDepth3 = std::abs(byDepth[3].E / converged - 1);
  std::cout << "  against the converged value: depth 3 " << errorAtDepth3 << ", gauss " << zenith << " x " << azimuth
            << " " << gaussError << "\n";
  CHECK(errorAtDepth3 < gaussError / 2);
}
