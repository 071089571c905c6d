// A scene taken through the stages that formula (13) needs — irradiance with the sky
// visibility kept, background, and the outgoing radiance — for the radiance and store
// tests. Not a test file itself (the glob picks up *_test.cpp only).
#pragma once

#include "irradiance/background_irradiance.h"
#include "radiance/outgoing_radiance.h"
#include "scene_fixtures.h"

#include <memory>

namespace plenoscene::test {

struct Simulated {
  Scene scene;
  std::unique_ptr<RayTracer> tracer;
  SkyQuadrature quadrature;
  SkyVisibility visibility;
  SpectralField E_dir, E_sky;
  BackgroundResult background;
  std::unique_ptr<OutgoingRadiance> radiance;  // refers to the members above
};

inline std::unique_ptr<Simulated> simulate(const json& document) {
  auto s = std::make_unique<Simulated>();
  s->scene = makeScene(document);
  s->tracer = std::make_unique<RayTracer>(s->scene.mesh, s->scene.facets);
  s->quadrature = SkyQuadrature::make(s->scene.sky);
  StageStats ignored;
  s->E_dir = computeDirectIrradiance(s->scene, *s->tracer, ignored);
  s->E_sky = computeSkyIrradiance(s->scene, *s->tracer, s->quadrature, ignored, false, &s->visibility);
  s->background = computeBackgroundIrradiance(s->scene, *s->tracer, s->E_dir, s->E_sky, false);
  s->radiance =
      std::make_unique<OutgoingRadiance>(s->scene, s->quadrature, s->visibility, s->E_dir, s->E_sky, s->background);
  return s;
}

}  // namespace plenoscene::test
