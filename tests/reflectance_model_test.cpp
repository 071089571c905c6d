// The ReflectanceModel interface (reflectance/reflectance_model.h) for every model:
// Lambertian radiance, the diffuse term against a direct fine quadrature, the albedo.
#include "core/units.h"
#include "reflectance/lambertian.h"
#include "reflectance/ross_li.h"
#include "reflectance/rpv.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

using namespace plenoscene;

TEST_CASE("Lambertian: Lo = rho E / pi toward every direction", "[reflectance]") {
  // Reference: definition of a Lambertian reflector (BRF = ρ, formula 7).
  const Lambertian m({0.2, 0.7});
  const float E[2] = {3.0f, 5.0f};
  for (double zo = 0; zo < 90; zo += 15) {
    for (double az = 0; az < 360; az += 40) {
      const Vec3d out = directionFromAngles(radiansFromDegrees(zo), radiansFromDegrees(az));
      float L[2];
      m.radianceFromDirectional(E, directionFromAngles(0.7, 2.0), out, L);
      CHECK(L[0] == Approx(0.2 * 3 / kPi).epsilon(1e-6));
      CHECK(L[1] == Approx(0.7 * 5 / kPi).epsilon(1e-6));
      m.radianceFromDiffuse(E, out, L);
      CHECK(L[0] == Approx(0.2 * 3 / kPi).epsilon(1e-6));
      CHECK(L[1] == Approx(0.7 * 5 / kPi).epsilon(1e-6));
    }
  }
  CHECK(m.directionalAlbedo({0, 0, 1}, 1) == 0.7);
  CHECK(m.isotropic());
}

TEST_CASE("Directional models: diffuse radiance and albedo against a direct fine quadrature", "[reflectance]") {
  // Reference: L = (1/π)·[∫ρ(ω, ω_o) cos θ dω/π]·E evaluated here by the midpoint rule on
  // 600 (θ) × 720 (φ) cells of the hemisphere, independently of the models' tables.
  RossLiShape hot;
  hot.hotSpot = true;
  const std::vector<std::shared_ptr<DirectionalModel>> models{
      std::make_shared<Rpv>(std::vector<RpvParameters>{{0.183, 0.780, -0.1, 0.183}, {0.076, 0.648, -0.29, 0.076}}),
      std::make_shared<RossLi>(std::vector<RossLiParameters>{{0.3, 0.1, 0.03}, {0.05, 0.02, 0.01}}, hot)};
  const int nTheta = 600, nPhi = 720;
  for (const auto& m : models) {
    for (double zo : {0.0, 33.3, 61.7, 80.0}) {
      const Vec3d out = directionFromAngles(radiansFromDegrees(zo), 0.4);
      double integral[2] = {0, 0};
      for (int a = 0; a < nTheta; ++a) {
        const double theta = (a + 0.5) * 0.5 * kPi / nTheta;
        const double w = std::cos(theta) * std::sin(theta) * (0.5 * kPi / nTheta) * (2 * kPi / nPhi);
        for (int b = 0; b < nPhi; ++b) {
          const Vec3d in = directionFromAngles(theta, (b + 0.5) * 2 * kPi / nPhi);
          for (std::size_t c = 0; c < 2; ++c) integral[c] += w * m->brf(in, out, c);
        }
      }
      const float E[2] = {2.0f, 4.0f};
      float L[2];
      m->radianceFromDiffuse(E, out, L);
      for (std::size_t c = 0; c < 2; ++c) {
        INFO(m->name() << " view zenith " << zo << " channel " << c);
        CHECK(L[c] == Approx(integral[c] / kPi / kPi * E[c]).epsilon(2e-3));
        // Reciprocal models: the diffuse factor D(θ) equals the albedo A(θ).
        CHECK(m->directionalAlbedo(out, c) == Approx(integral[c] / kPi).epsilon(2e-3));
      }
      float Ld[2];
      m->radianceFromDirectional(E, directionFromAngles(0.5, 1.0), out, Ld);
      CHECK(Ld[0] == Approx(m->brf(directionFromAngles(0.5, 1.0), out, 0) / kPi * 2).epsilon(1e-6));
    }
    float L[2];
    const float E[2] = {1.0f, 1.0f};
    m->radianceFromDiffuse(E, {0.6, 0, -0.8}, L);  // below the horizon
    CHECK(L[0] == 0);
    CHECK(!m->isotropic());
  }
}
