// The Ross-Thick / Li-Sparse-Reciprocal model (reflectance/ross_li.h): kernels by hand,
// reciprocity, libRadtran's DISORT 3 Ross-Li, and the MODIS albedo polynomials.
#include "core/quadrature.h"
#include "core/units.h"
#include "libradtran_sample.h"
#include "reflectance/ross_li.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace plenoscene;

namespace {


RossLi kernelsOnly(bool hotSpot) {
  RossLiShape shape;
  shape.hotSpot = hotSpot;
  return RossLi({{0.3, 0.1, 0.03}}, shape);
}

BrfGeometry at(double zi, double zo, double phi) { return brfGeometryFromAngles(radiansFromDegrees(zi), radiansFromDegrees(zo), radiansFromDegrees(phi)); }

// Black-sky albedo of one kernel: (1/π)∫K cos θ dω, Gauss–Legendre 64 (μ) × 180 (φ).
template <class Kernel>
double kernelAlbedo(double zenithIn, Kernel kernel) {
  const Quadrature1D mu = makeQuadrature(QuadratureRule::GaussLegendre, 64, 0, 1);
  const Quadrature1D phi = makePeriodicQuadrature(180, 0, 2 * kPi);
  double sum = 0;
  for (std::size_t a = 0; a < mu.nodes.size(); ++a) {
    for (std::size_t b = 0; b < phi.nodes.size(); ++b) {
      sum += mu.weights[a] * phi.weights[b] * mu.nodes[a] *
             kernel(brfGeometryFromAngles(zenithIn, std::acos(mu.nodes[a]), phi.nodes[b]));
    }
  }
  return sum / kPi;
}

}  // namespace

TEST_CASE("Ross-Li kernels match values computed by hand from the published formulas", "[ross_li]") {
  const RossLi m = kernelsOnly(false);
  // θi 30°, θo 0°: ξ = 30°, K_vol = [(π/2 − π/6)·0.866025 + 0.5]/1.866025 − π/4 = −0.031443.
  //   Li: D² = tan²30° = 1/3, cos t = 2·0.577350/(1.154701 + 1) = 0.535898, t = 1.005225,
  //   O = (t − sin t cos t)(2.154701)/π = 0.379128, K_geo = O − 2.154701 + ½(1.866025)(1.154701)
  //   = −0.698222.
  CHECK(m.volumetricKernel(at(30, 0, 0)) == Approx(-0.031443).margin(2e-6));
  CHECK(m.geometricKernel(at(30, 0, 0)) == Approx(-0.698222).margin(2e-6));
  // Hot spot 30°/30°/0°: ξ = 0, K_vol = (π/2)/(2 cos 30°) − π/4 = 0.121502; D = 0, t = π/2,
  //   O = sec 30°·... = 1.154701, K_geo = 1.154701 − 2.309401 + sec²30° = 0.178633.
  CHECK(m.volumetricKernel(at(30, 30, 0)) == Approx(0.121502).margin(2e-6));
  CHECK(m.geometricKernel(at(30, 30, 0)) == Approx(0.178633).margin(2e-6));
  // 45°/60°/180°: ξ = 105°, K_vol = 0.070934; cos t = 1.600398 > 1 → t = 0, O = 0,
  //   K_geo = −(1.414214 + 2) + ½(1 − 0.258819)(2.828427) = −2.366025.
  CHECK(m.volumetricKernel(at(45, 60, 180)) == Approx(0.070934).margin(2e-6));
  CHECK(m.geometricKernel(at(45, 60, 180)) == Approx(-2.366025).margin(2e-6));
  // 60°/40°/90°: ξ = 67.478988°, K_vol = 0.063144; cos t = 1.459252 → t = 0, K_geo = −1.5.
  CHECK(m.volumetricKernel(at(60, 40, 90)) == Approx(0.063144).margin(2e-6));
  CHECK(m.geometricKernel(at(60, 40, 90)) == Approx(-1.5).margin(2e-6));
  // Maignan hot-spot factor C = 1 + 1/(1 + ξ/1.5°): 2 at the hot spot (K_vol = π/(2·0.866025)·2/2... =
  //   0.906900·2 − π/4 = 1.028401), 1 + 1/21 at ξ = 30° (K_vol = 0.753958·1.047619 − π/4 = 0.004460).
  const RossLi hot = kernelsOnly(true);
  CHECK(hot.volumetricKernel(at(30, 30, 0)) == Approx(1.028401).margin(2e-6));
  CHECK(hot.volumetricKernel(at(30, 0, 0)) == Approx(0.004460).margin(2e-6));
  // Model = f_iso + f_vol K_vol + f_geo K_geo.
  CHECK(m.brf(at(30, 0, 0), 0) == Approx(0.3 + 0.1 * -0.031443 + 0.03 * -0.698222).margin(1e-6));
}

TEST_CASE("Ross-Li is reciprocal: rho(i, o) = rho(o, i)", "[ross_li]") {
  // Reference: both kernels are symmetric in i ↔ o (Lucht et al. 2000, the "reciprocal" Li kernel).
  const RossLi m = kernelsOnly(true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 200; ++n) {
    const Vec3d a = directionFromAngles(std::acos(u(rng)), 2 * kPi * u(rng));
    const Vec3d b = directionFromAngles(std::acos(u(rng)), 2 * kPi * u(rng));
    CHECK(m.brf(a, b, 0) == Approx(m.brf(b, a, 0)).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("Ross-Li reproduces libRadtran's DISORT 3 Ross-Li over an empty atmosphere", "[ross_li]") {
  // Reference: libRadtran 2.0.2 examples/UVSPEC_BRDF_ROSSLI.OUT (DISORT 3 test 14d: iso 0.091,
  // vol 0.02, geo 0.0086, hot spot on; sza 30°): uu = ρ cos θs/π, with libRadtran's
  // weights f_iso = π k_iso, f_vol = 4 k_vol/3, f_geo = π k_geo (Lin et al. 2015), and our
  // φ = 180° − libRadtran's phi.
  const test::UvspecBlock block = test::readUvspecBlock(PLENOSCENE_ASSETS "/data/samples/libradtran_UVSPEC_BRDF_ROSSLI.out");
  REQUIRE(block.umu.size() == 4);
  RossLiShape shape;
  shape.hotSpot = true;
  const RossLi m({{kPi * 0.091, 4 * 0.02 / 3, kPi * 0.0086}}, shape);
  const double mu0 = std::cos(radiansFromDegrees(30));
  for (std::size_t i = 0; i < block.umu.size(); ++i) {
    for (std::size_t j = 0; j < block.phi_deg.size(); ++j) {
      INFO("umu " << block.umu[i] << " phi " << block.phi_deg[j]);
      const double rho = m.brf(at(30, degreesFromRadians(std::acos(block.umu[i])), 180 - block.phi_deg[j]), 0);
      CHECK(rho == Approx(block.uu[i][j] * kPi / mu0).epsilon(2e-5));
    }
  }
}

TEST_CASE("Ross-Li kernel albedos match the MODIS black-sky and white-sky polynomials", "[ross_li]") {
  // Reference: Lucht, Schaaf & Strahler 2000 (IEEE TGRS 38:977) / MOD43 ATBD p. 16, as quoted
  // in public MCD43 albedo code: black-sky albedo = f_iso + f_vol(−0.007574 − 0.070987 θ² +
  // 0.307588 θ³) + f_geo(−1.284909 − 0.166314 θ² + 0.041840 θ³), white-sky = f_iso +
  // 0.189184 f_vol − 1.377622 f_geo. The polynomials are fits: K_geo's within 7e-3 at
  // θ ≤ 60°, K_vol's only within 0.02 (an independent 300 × 180 midpoint integration gives
  // −0.0211, 0.0012, 0.0809, 0.2705 at 0/20/40/60° against the fit's −0.0076, −0.0031,
  // 0.0625, 0.2678); the white-sky constants, integrals of the same, agree within 2e-3.
  const RossLi m = kernelsOnly(false);
  const auto vol = [&](const BrfGeometry& g) { return m.volumetricKernel(g); };
  const auto geo = [&](const BrfGeometry& g) { return m.geometricKernel(g); };
  for (double zenith : {0.0, 20.0, 40.0, 60.0}) {
    const double t = radiansFromDegrees(zenith);
    INFO("solar zenith " << zenith);
    CHECK(kernelAlbedo(t, vol) == Approx(-0.007574 - 0.070987 * t * t + 0.307588 * t * t * t).margin(2e-2));
    CHECK(kernelAlbedo(t, geo) == Approx(-1.284909 - 0.166314 * t * t + 0.041840 * t * t * t).margin(7e-3));
  }
  // White-sky: 2∫ A(θ) cos θ sin θ dθ = ∫₀¹ A(μ) 2μ dμ.
  const Quadrature1D mu = makeQuadrature(QuadratureRule::GaussLegendre, 24, 0, 1);
  double whiteVol = 0, whiteGeo = 0;
  for (std::size_t a = 0; a < mu.nodes.size(); ++a) {
    whiteVol += mu.weights[a] * 2 * mu.nodes[a] * kernelAlbedo(std::acos(mu.nodes[a]), vol);
    whiteGeo += mu.weights[a] * 2 * mu.nodes[a] * kernelAlbedo(std::acos(mu.nodes[a]), geo);
  }
  CHECK(whiteVol == Approx(0.189184).margin(2e-3));
  CHECK(whiteGeo == Approx(-1.377622).margin(4e-3));
  // The model's albedo for a physical weight set follows (BRF > 0 except within 1° of the horizon).
  for (double zenith : {0.0, 30.0, 60.0}) {
    const double t = radiansFromDegrees(zenith);
    const double polynomial = 0.3 + 0.1 * (-0.007574 - 0.070987 * t * t + 0.307588 * t * t * t) +
                              0.03 * (-1.284909 - 0.166314 * t * t + 0.041840 * t * t * t);
    CHECK(m.albedoByQuadrature(t, 0) == Approx(polynomial).margin(3e-3));  // 0.1 × the K_vol fit error
    CHECK(m.directionalAlbedo(directionFromAngles(t, 1.0), 0) == Approx(m.albedoByQuadrature(t, 0)).margin(2e-4));
  }
  // Energy: A < 1 up to 80° incidence. Beyond, Ross-Thick's 1/(μi + μo) makes the kernel
  // model exceed 1 (a known limit of the kernels at grazing incidence; see docs/reflectance.md).
  for (double zenith = 0; zenith <= 80; zenith += 10) CHECK(m.albedoByQuadrature(radiansFromDegrees(zenith), 0) < 1);
}

TEST_CASE("Ross-Li stays finite and continuous at the hot spot, the horizon and the azimuth wrap", "[ross_li]") {
  const RossLi m = kernelsOnly(true);
  const auto rho = [&](double zi, double zo, double phi) {
    const auto [in, out] = directionsFromAngles(radiansFromDegrees(zi), radiansFromDegrees(zo), radiansFromDegrees(phi));
    return m.brf(in, out, 0);
  };
  CHECK(std::isfinite(rho(30, 30, 0)));
  CHECK(rho(30, 30, 1e-4) == Approx(rho(30, 30, 0)).epsilon(1e-4));
  for (double z : {89.9, 90.0}) {
    CHECK(std::isfinite(rho(z, 20, 10)));
    CHECK(rho(z, 20, 10) >= 0);
  }
  CHECK(rho(89.9, 20, 10) == rho(90, 20, 10));
  CHECK(rho(40, 50, 359.999) == Approx(rho(40, 50, 0.001)).epsilon(1e-6));
}
