// What sky accuracy costs in time (the paper's Table 1): E_sky by the rectangle, trapezoid
// and Gauss–Legendre zenith rules at the paper's sample counts, at two probe facets of the
// default scene — the sphere's top facet (nothing above it) and the ground facet below the
// sphere's centre (partly blocked) — against references from Gauss 400 × 1600 in the same
// run, with the stage's wall time for all facets. Prints a markdown table.
#include "core/units.h"
#include "irradiance/sky_irradiance.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <fmt/format.h>

#include <cmath>

using namespace plenoscene;

namespace {

std::size_t nearestFacet(const Scene& scene, const Vec3f& p, std::size_t from, std::size_t to) {
  std::size_t best = from;
  for (std::size_t f = from; f < to; ++f) {
    if ((scene.facets.centroid_m[f] - p).length2() < (scene.facets.centroid_m[best] - p).length2()) best = f;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  Scene scene = loadScene(argc > 1 ? argv[1] : "assets/scenes/sphere-over-ground/scene.json");
  const RayTracer tracer(scene.mesh, scene.facets);
  const std::size_t groundCount = 20000;  // the default scene lists the ground first
  const std::size_t top = nearestFacet(scene, Vec3f(0, 0, 14), groundCount, scene.facets.size());
  const std::size_t centre = nearestFacet(scene, Vec3f(0, 0, 0), 0, groundCount);
  const std::size_t c = scene.grid.size() / 2;
  const auto run = [&](const SkySampling& sampling, StageStats& stats) {
    scene.sky = sampling;
    return computeSkyIrradiance(scene, tracer, SkyQuadrature::make(sampling), stats, false);
  };
  StageStats referenceStats;
  const SpectralField reference = run({QuadratureRule::GaussLegendre, 400, 1600}, referenceStats);
  const double topReference = reference.at(top, c), centreReference = reference.at(centre, c);
  fmt::print("E_sky at {} ({}). Probes: sphere top facet {} (tilt {:.2f} deg; reference {:.6g}) and ground facet {} "
             "below the centre (reference {:.6g}); references from Gauss 400 x 1600, W m-2 nm-1.\n\n",
             scene.grid.label(c), scene.atmosphere->description(), top,
             degreesFromRadians(std::acos(scene.facets.normal[top].z)), topReference, centre, centreReference);
  fmt::print("| rule | samples | zenith x azimuth | E_sky top | error top | E_sky ground centre | error ground centre | "
             "stage time, all {} facets (s) |\n|---|---|---|---|---|---|---|---|\n",
             scene.facets.size());
  for (QuadratureRule rule : {QuadratureRule::Rectangle, QuadratureRule::Trapezoid, QuadratureRule::GaussLegendre}) {
    for (int samples : {24, 48, 180, 720, 1620, 6480}) {
      const SkySampling sampling = SkySampling::fromTotal(rule, samples);
      StageStats stats;
      const SpectralField E = run(sampling, stats);
      fmt::print("| {} | {} | {} x {} | {:.6f} | {:+.2e} | {:.6f} | {:+.2e} | {:.3f} |\n", nameOf(rule), samples,
                 sampling.zenithSamples, sampling.azimuthSamples, E.at(top, c), E.at(top, c) / topReference - 1,
                 E.at(centre, c), E.at(centre, c) / centreReference - 1, stats.seconds);
    }
  }
  return 0;
}
