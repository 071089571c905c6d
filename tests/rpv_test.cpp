// The RPV model (reflectance/rpv.h): values by hand from Rahman et al. 1993, reciprocity,
// libRadtran's DISORT RPV over an empty atmosphere, albedo ≤ 1, and the hard angles.
#include "core/units.h"
#include "libradtran_sample.h"
#include "reflectance/rpv.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace plenoscene;

namespace {


// Grassland, visible: Rahman et al. 1993 Table 1 (as the default of Eradiate's RPVSurface).
Rpv grass() { return Rpv({{0.183, 0.780, -0.1, 0.183}}); }

double brfAt(const DirectionalModel& m, double zi, double zo, double phi, std::size_t c = 0) {
  const auto [in, out] = directionsFromAngles(radiansFromDegrees(zi), radiansFromDegrees(zo), radiansFromDegrees(phi));
  return m.brf(in, out, c);
}

}  // namespace

TEST_CASE("RPV matches values computed by hand from the published formula", "[rpv]") {
  const Rpv m = grass();
  // ρ = ρ0·M·F·H, M = [μi μo (μi+μo)]^(k−1), F = (1−Θ²)/(1+2Θ cos g+Θ²)^1.5, H = 1+(1−ρc)/(1+G).
  // θi 30°, θo 0°: M = (0.866025·1·1.866025)^−0.22 = 0.899790; cos g = 0.866025,
  //   F = 0.99/(1 − 0.173205 + 0.01)^1.5 = 1.293322; G = tan 30° = 0.577350, H = 1 + 0.817/1.577350
  //   = 1.517957; ρ = 0.183·0.899790·1.293322·1.517957 = 0.323265.
  CHECK(brfAt(m, 30, 0, 0) == Approx(0.323265).epsilon(2e-6));
  // Hot spot θi = θo = 30°, φ = 0: M = (0.75·1.732051)^−0.22 = 0.944068; g = 0, F = 0.99/0.9^3 =
  //   1.358025; G = 0, H = 2 − ρc = 1.817; ρ = 0.183·0.944068·1.358025·1.817 = 0.426302.
  CHECK(brfAt(m, 30, 30, 0) == Approx(0.426302).epsilon(2e-6));
  // θi 45°, θo 60°, φ = 180° (forward): M = (0.707107·0.5·1.207107)^−0.22 = 1.206024;
  //   cos g = 0.353553 − 0.612372 = −0.258819, F = 0.99/(1.051764+0.01)^1.5 = 0.904885;
  //   G = 1 + 1.732051 = 2.732051, H = 1 + 0.817/3.732051 = 1.218914; ρ = 0.243430.
  CHECK(brfAt(m, 45, 60, 180) == Approx(0.243430).epsilon(2e-6));
  // θi 60°, θo 40°, φ = 90°: M = 1.172606, cos g = 0.383022, F = 1.097834,
  //   G = √(3 + 0.704088) = 1.924601, H = 1.279354; ρ = 0.301391.
  CHECK(brfAt(m, 60, 40, 90) == Approx(0.301391).epsilon(2e-6));
  // The 4-parameter form, ρc = 0.3 at the hot spot: H = 1.7, ρ = 0.183·0.944068·1.358025·1.7 = 0.398851.
  const Rpv four({{0.183, 0.780, -0.1, 0.3}});
  CHECK(brfAt(four, 30, 30, 0) == Approx(0.398851).epsilon(2e-6));
}

TEST_CASE("RPV is reciprocal: rho(i, o) = rho(o, i)", "[rpv]") {
  // Reference: the formula is symmetric in i ↔ o (μi μo (μi+μo), cos g and G are).
  const Rpv m({{0.076, 0.648, -0.290, 0.076}});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 200; ++n) {
    const Vec3d a = directionFromAngles(std::acos(u(rng)), 2 * kPi * u(rng));
    const Vec3d b = directionFromAngles(std::acos(u(rng)), 2 * kPi * u(rng));
    CHECK(m.brf(a, b, 0) == Approx(m.brf(b, a, 0)).epsilon(1e-12));
  }
}

TEST_CASE("RPV reproduces libRadtran's DISORT RPV over an empty atmosphere", "[rpv]") {
  // Reference: libRadtran 2.0.2 examples/UVSPEC_BRDF.OUT (plowed field ρ0 0.076, k 0.648,
  // Θ −0.290; sza 30°; output_quantity transmittance): uu = ρ·cos θs/π. libRadtran's
  // phi − phi0 = 0 is the forward direction, so our φ = 180° − phi.
  const test::UvspecBlock block = test::readUvspecBlock(PLENOSCENE_ASSETS "/data/samples/libradtran_UVSPEC_BRDF.out");
  REQUIRE(block.umu.size() == 34);
  const Rpv m({{0.076, 0.648, -0.290, 0.076}});
  const double mu0 = std::cos(radiansFromDegrees(30));
  int compared = 0;
  for (std::size_t i = 0; i < block.umu.size(); ++i) {
    if (block.umu[i] < kGrazingCosine) continue;  // umu 0.001 lies below our grazing floor (0.01)
    for (std::size_t j = 0; j < block.phi_deg.size(); ++j) {
      const double expected = block.uu[i][j] * kPi / mu0;
      const double rho = brfAt(m, 30, degreesFromRadians(std::acos(block.umu[i])), 180 - block.phi_deg[j]);
      // DISORT's 16-stream Fourier sum smooths the hot spot: for view zeniths within 8° of
      // the sun's (umu 0.79–0.93, all azimuths; 0.77 % at worst) allow 1 %, elsewhere 5e-4.
      const bool nearHotSpot = block.umu[i] > 0.79 && block.umu[i] < 0.93;
      INFO("umu " << block.umu[i] << " phi " << block.phi_deg[j]);
      CHECK(rho == Approx(expected).epsilon(nearHotSpot ? 1e-2 : 5e-4));
      ++compared;
    }
  }
  CHECK(compared == 99);
}

TEST_CASE("RPV albedo stays below 1 for the published parameter sets", "[rpv]") {
  // Reference: energy conservation, A(θi) = ∫ρ cos θ dω/π ≤ 1 (fine quadrature, 48 × 96).
  const Rpv m({{0.183, 0.780, -0.1, 0.183}, {0.076, 0.648, -0.290, 0.076}});
  for (std::size_t c = 0; c < 2; ++c) {
    for (double zenith = 0; zenith <= 90; zenith += 5) {
      const double a = m.albedoByQuadrature(radiansFromDegrees(zenith), c);
      CHECK(a > 0);
      CHECK(a < 1);
    }
    CHECK(m.largestAlbedo(c) < 1);
  }
  // Table against the direct quadrature at an off-node incidence (interpolation error).
  CHECK(m.directionalAlbedo(directionFromAngles(radiansFromDegrees(37.3), 0), 0) ==
        Approx(m.albedoByQuadrature(radiansFromDegrees(37.3), 0)).epsilon(1e-4));
}

TEST_CASE("RPV stays finite and continuous at the hot spot, the horizon and the azimuth wrap", "[rpv]") {
  const Rpv m = grass();
  // Exact backscatter equals the limit approached from nearby view zeniths (G → 0, g → 0).
  const double hot = brfAt(m, 30, 30, 0);
  CHECK(std::isfinite(hot));
  CHECK(brfAt(m, 30, 30.001, 0) == Approx(hot).epsilon(1e-4));
  CHECK(brfAt(m, 30, 30, 0.001) == Approx(hot).epsilon(1e-5));  // G ≈ 1e-5: a cone, not a jump
  // 89.9° and 90° both lie beyond the grazing floor (cos θ = 0.01, θ = 89.427°): equal, finite.
  for (double z : {89.0, 89.9, 90.0}) {
    CHECK(std::isfinite(brfAt(m, z, 30, 45)));
    CHECK(std::isfinite(brfAt(m, 30, z, 45)));
  }
  CHECK(brfAt(m, 89.9, 30, 45) == brfAt(m, 90, 30, 45));
  CHECK(brfAt(m, 89.4, 30, 45) == Approx(brfAt(m, 90, 30, 45)).epsilon(2e-2));  // no jump at the floor
  // Below the horizon nothing is reflected.
  CHECK(m.brf({0, 0, 1}, {1, 0, 0}, 0) == 0);
  CHECK(m.brf({0, 0, 1}, {0.6, 0, -0.8}, 0) == 0);
  // Azimuth wraps: φ = 359.999° next to 0.001°, and −30° is 330°.
  CHECK(brfAt(m, 40, 50, 359.999) == Approx(brfAt(m, 40, 50, 0.001)).epsilon(1e-9));
  CHECK(brfAt(m, 40, 50, -30) == Approx(brfAt(m, 40, 50, 330)).epsilon(1e-12));
}
