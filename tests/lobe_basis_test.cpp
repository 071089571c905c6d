// The lobe bases of the light-field store (lightfield/lobe_basis.h) against independent
// references: orthonormality of the real spherical harmonics by Gauss–Legendre × uniform
// quadrature and Sloan's closed forms; a voxel of one Lambertian facet sends ρ·E_in/π toward
// every direction it can be seen from, which every basis must reproduce to rounding; the
// HEALPix basis returns its node values; the SH error falls as the order rises for the
// RPV grass BRF (measured against direct evaluation of formula 13 by measureLobeError).
#include "core/units.h"
#include "lightfield/healpix_basis.h"
#include "lightfield/spherical_harmonics_basis.h"
#include "radiance/outgoing_radiance.h"
#include "simulated_scene.h"
#include "store/lobe_error.h"
#include "store/voxel_lobe_builder.h"

#include <catch2/catch.hpp>

#include <random>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// Gauss–Legendre nodes and weights on [−1, 1] by Newton's method on P_n (Numerical Recipes
// §4.6, gauleg): exact for polynomials of degree ≤ 2n − 1.
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0);
  w.assign(n, 0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2 * j - 1) * z * p1 - (j - 1) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1);
      const double step = p0 / dp;
      z -= step;
      if (std::abs(step) < 1e-15) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
  }
}

// A 1 m² horizontal rectangle (two coplanar facets), optionally tilted, alone under the
// sun at 30° and an isotropic sky: both facets receive the same E_in.
json openPlate(const json& rotate_deg, const json& material) {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 40}};
  d["materials"] = {{"grey", material}};
  d["geometry"] = json::array({rectangle(1, 1, 2, {0, 0, 0}, rotate_deg)});
  d["accuracy"]["background"] = {{"estimator", "none"}};
  return d;
}

const json kGrass = {{"model", "rpv"}, {"rho0", 0.183}, {"k", 0.780}, {"theta", -0.1}};

}  // namespace

TEST_CASE("lobe basis: real spherical harmonics are orthonormal on the sphere and match Sloan's closed forms",
          "[lobe]") {
  // Reference: ∫ Y_i Y_j dω = δ_ij, by a product rule exact for the degree-2ℓ_max integrand:
  // Gauss–Legendre in cos θ (24 nodes, exact to degree 47) × 48 uniform azimuths (exact for
  // cos/sin up to order 47).
  const int L = 8;
  const SphericalHarmonicsBasis basis(L);
  const std::size_t n = basis.size();
  REQUIRE(n == 81);
  std::vector<double> mu, weight;
  gaussLegendre(24, mu, weight);
  const int azimuths = 48;
  std::vector<double> gram(n * n, 0.0), y(n);
  for (std::size_t i = 0; i < mu.size(); ++i) {
    const double s = std::sqrt(1 - mu[i] * mu[i]);
    for (int a = 0; a < azimuths; ++a) {
      const double phi = 2 * kPi * (a + 0.5) / azimuths;
      basis.evaluateBasis(Vec3d(s * std::cos(phi), s * std::sin(phi), mu[i]), y.data());
      const double dw = weight[i] * 2 * kPi / azimuths;
      for (std::size_t r = 0; r < n; ++r) {
        for (std::size_t c = 0; c < n; ++c) gram[r * n + c] += y[r] * y[c] * dw;
      }
    }
  }
  double worst = 0;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) worst = std::max(worst, std::abs(gram[r * n + c] - (r == c ? 1.0 : 0.0)));
  }
  CAPTURE(worst);
  CHECK(worst < 1e-12);

  // Reference: Sloan (2008), appendix A2 — Y00 = 1/(2√π), Y1,−1 = −√(3/4π)·y,
  // Y10 = √(3/4π)·z, Y11 = −√(3/4π)·x, Y2,−2 = √(15/4π)·xy, Y20 = √(5/16π)·(3z² − 1),
  // Y22 = √(15/16π)·(x² − y²).
  const Vec3d d = Vec3d(0.3, -0.5, 0.7).normalized();
  basis.evaluateBasis(d, y.data());
  CHECK(y[0] == Approx(0.5 / std::sqrt(kPi)).epsilon(1e-12));
  CHECK(y[1] == Approx(-std::sqrt(3 / (4 * kPi)) * d.y).epsilon(1e-12));
  CHECK(y[2] == Approx(std::sqrt(3 / (4 * kPi)) * d.z).epsilon(1e-12));
  CHECK(y[3] == Approx(-std::sqrt(3 / (4 * kPi)) * d.x).epsilon(1e-12));
  CHECK(y[4] == Approx(std::sqrt(15 / (4 * kPi)) * d.x * d.y).epsilon(1e-12));
  CHECK(y[6] == Approx(std::sqrt(5 / (16 * kPi)) * (3 * d.z * d.z - 1)).epsilon(1e-12));
  CHECK(y[8] == Approx(std::sqrt(15 / (16 * kPi)) * (d.x * d.x - d.y * d.y)).epsilon(1e-12));
}

TEST_CASE("lobe basis: a voxel of one Lambertian facet is constant where it can be seen, and every basis reproduces it",
          "[lobe]") {
  // Reference: formula (13) for a Lambertian facet, ρ·E_in/π toward every direction above
  // its plane (ρ = 0.5, E_in = E_dir + E_sky; nothing else in the scene, so no background).
  const auto [tilt, label] = GENERATE(table<double, const char*>({{0.0, "horizontal"}, {35.0, "tilted 35 deg"}}));
  CAPTURE(label);
  const auto s = simulate(openPlate({tilt, 0, 20}, {{"reflectance", 0.5}}));
  REQUIRE(s->scene.facets.size() == 2);
  const std::size_t C = s->scene.grid.size();
  const Vec3f nf = s->scene.facets.normal[0];
  const Vec3d n(nf.x, nf.y, nf.z);
  const std::vector<Vec3d> checks = goldenSpiralDirections(4000);
  for (const auto& [name, order] :
       std::vector<std::pair<std::string, int>>{{"sh", 0}, {"sh", 4}, {"sh", 8}, {"healpix", 2}, {"healpix", 8}}) {
    CAPTURE(name, order);
    const auto basis = makeLobeBasis(name, order);
    const VoxelLobes lobes = buildVoxelLobes(s->scene, *s->radiance, *basis, 4.0);  // one voxel holds the plate
    REQUIRE(lobes.voxels.size() == 1);
    CHECK(lobes.surfaceArea[0] == Approx(1.0).epsilon(1e-6));
    std::size_t seen = 0, declaredUnseen = 0;
    double worst = 0;
    for (std::size_t c = 0; c < C; ++c) {
      const double E_in = s->E_dir.at(0, c) + s->E_sky.at(0, c);
      REQUIRE(s->E_dir.at(1, c) + s->E_sky.at(1, c) == Approx(E_in).epsilon(1e-6));
      const double expected = 0.5 * E_in / kPi;
      for (const Vec3d& w : checks) {
        if ((n ^ w) <= 1e-3) continue;  // below or grazing the plate's horizon: outside the fit
        if (c == 0) ++seen;
        // A basis that interpolates the projected area may call a direction just above the
        // horizon unseen (all its nodes below); that is the store's answer there too.
        if (basis->evaluate(lobes.areaLobe(0), nullptr, w) <= 0) {
          if (c == 0) ++declaredUnseen;
          continue;
        }
        const double L = basis->evaluate(lobes.lobe(0, c), lobes.areaLobe(0), w);
        worst = std::max(worst, std::abs(L - expected) / expected);
      }
    }
    CAPTURE(worst, seen, declaredUnseen);
    CHECK(worst < 1e-5);  // float coefficients: rounding of a sum of up to 81 terms
    CHECK(declaredUnseen <= seen / 50);
  }
}

TEST_CASE("lobe basis: the HEALPix basis reproduces its nodes exactly", "[lobe]") {
  // Reference: the fitted samples themselves — direct evaluation of formula (13) at the
  // pixel centres (sampleVoxel), here for the directional RPV grass BRF so that the nodes differ.
  const auto s = simulate(openPlate({20, 0, 0}, kGrass));
  const std::size_t C = s->scene.grid.size();
  for (int nside : {1, 4, 16}) {
    CAPTURE(nside);
    const HealpixBasis basis(nside);
    const VoxelLobes lobes = buildVoxelLobes(s->scene, *s->radiance, basis, 4.0);
    REQUIRE(lobes.voxels.size() == 1);
    const VoxelMembers members = binFacets(s->scene, 4.0);
    const VoxelSamples direct = sampleVoxel(s->scene, *s->radiance, members, 0, basis.sampleDirections());
    std::size_t nodes = 0;
    for (std::size_t j = 0; j < basis.size(); ++j) {
      if (!(direct.area[j] > 0)) continue;
      ++nodes;
      for (std::size_t c = 0; c < C; ++c) {
        CHECK(basis.evaluate(lobes.lobe(0, c), lobes.areaLobe(0), basis.sampleDirections()[j]) ==
              Approx(direct.radiance[j * C + c]).epsilon(1e-6));
      }
      CHECK(basis.evaluate(lobes.areaLobe(0), nullptr, basis.sampleDirections()[j]) ==
            Approx(direct.area[j]).epsilon(1e-6));
    }
    CHECK(nodes >= basis.size() / 3);
  }
}

TEST_CASE("lobe basis: the SH reconstruction error falls as the order rises for the RPV grass BRF", "[lobe]") {
  // Reference: direct evaluation of formula (13) at 1000 golden-spiral directions
  // (measureLobeError), for RPV grass (ρ0 = 0.183, k = 0.780, Θ = −0.1; Rahman et al. 1993)
  // under the sun at 30°: a smooth lobe with a hot spot, so the SH series converges.
  const auto s = simulate(openPlate({0, 0, 0}, kGrass));
  std::vector<double> rms;
  for (int order : {2, 4, 6, 8}) {
    const auto basis = makeLobeBasis("sh", order);
    const VoxelLobes lobes = buildVoxelLobes(s->scene, *s->radiance, *basis, 4.0);
    const LobeError e = measureLobeError(s->scene, *s->radiance, *basis, lobes, 1, 1000);
    UNSCOPED_INFO("sh " << order << ": rms " << e.rms << ", largest " << e.largest << ", samples " << e.samples);
    REQUIRE(e.samples > 400);
    rms.push_back(e.rms);
  }
  for (std::size_t i = 1; i < rms.size(); ++i) CHECK(rms[i] < rms[i - 1]);
  // RPV with k < 1 grows toward grazing view ([μ_i μ_o (μ_i + μ_o)]^(k−1)), so the series
  // converges slowly near the horizon: measured 6.4 % (ℓ 2) → 3.7 % (ℓ 8) of the lobe's peak.
  CHECK(rms.back() < 0.65 * rms.front());
  CHECK(rms.back() < 0.045);
}

TEST_CASE("lobe bases: the lobe form toward a direction evaluates every lobe as evaluate() does", "[lobe]") {
  // Reference: LobeBasis::evaluate, the direct evaluation (SH: the harmonics by
  // evaluateBasis; HEALPix: get_interpol weights, area-weighted for radiance lobes).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (const auto& [name, order] :
       std::vector<std::pair<std::string, int>>{{"sh", 0}, {"sh", 4}, {"sh", 11}, {"healpix", 2}, {"healpix", 8}}) {
    CAPTURE(name, order);
    const auto basis = makeLobeBasis(name, order);
    std::vector<float> lobe(basis->size()), area(basis->size());
    for (std::size_t k = 0; k < basis->size(); ++k) {
      lobe[k] = static_cast<float>(uniform(random));
      area[k] = static_cast<float>(1 + uniform(random));  // positive: every node seen
    }
    LobeForm form;
    double worst = 0;
    for (int i = 0; i < 200; ++i) {
      const Vec3d d =
          i == 0 ? Vec3d(0, 0, 1)
                 : (i == 1 ? Vec3d(0, 0, -1) : Vec3d(uniform(random), uniform(random), uniform(random)).normalized());
      basis->formToward(d, form);
      double A = 0;
      for (std::size_t j = 0; j < form.index.size(); ++j) A += form.weight[j] * area[form.index[j]];
      double L = 0;
      for (std::size_t j = 0; j < form.index.size(); ++j) {
        L += form.weight[j] * (basis->weightsByArea() ? area[form.index[j]] / A : 1.0) * lobe[form.index[j]];
      }
      worst = std::max(worst, std::abs(A - basis->evaluate(area.data(), nullptr, d)));
      worst = std::max(worst, std::abs(L - basis->evaluate(lobe.data(), area.data(), d)));
    }
    CHECK(worst <= 1e-12 * std::max<std::size_t>(1, basis->size()));
  }
}

TEST_CASE("lobe basis: the SH form toward a direction holds the real harmonics, as evaluateBasis gives them",
          "[lobe]") {
  // Reference: Sloan (2008), appendix A2 (Condon–Shortley phase), the closed forms of every
  // real harmonic of degree ℓ ≤ 2 — Y00 = 1/(2√π); Y1,−1 = −√(3/4π)·y, Y10 = √(3/4π)·z,
  // Y11 = −√(3/4π)·x; Y2,−2 = √(15/4π)·xy, Y2,−1 = −√(15/4π)·yz, Y20 = √(5/16π)·(3z² − 1),
  // Y21 = −√(15/4π)·xz, Y22 = √(15/16π)·(x² − y²) — at the poles (where the azimuth
  // recurrence starts from φ = 0), the equator and random directions; and the harmonics of
  // every degree to ℓ = 11 as evaluateBasis writes them.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Vec3d> directions{{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, Vec3d(-1, 1, 0).normalized()};
  for (int i = 0; i < 20; ++i) {
    directions.push_back(Vec3d(uniform(random), uniform(random), uniform(random)).normalized());
  }
  const SphericalHarmonicsBasis low(2), high(11);
  LobeForm form;
  std::vector<double> y(high.size());
  for (const Vec3d& d : directions) {
    CAPTURE(d.x, d.y, d.z);
    low.formToward(d, form);
    REQUIRE(form.weight.size() == 9);
    for (std::size_t k = 0; k < form.index.size(); ++k) CHECK(form.index[k] == k);
    const double c1 = std::sqrt(3 / (4 * kPi)), c2 = std::sqrt(15 / (4 * kPi));
    const double closed[9] = {0.5 / std::sqrt(kPi),
                              -c1 * d.y,
                              c1 * d.z,
                              -c1 * d.x,
                              c2 * d.x * d.y,
                              -c2 * d.y * d.z,
                              std::sqrt(5 / (16 * kPi)) * (3 * d.z * d.z - 1),
                              -c2 * d.x * d.z,
                              std::sqrt(15 / (16 * kPi)) * (d.x * d.x - d.y * d.y)};
    for (std::size_t k = 0; k < 9; ++k) {
      CAPTURE(k);
      CHECK(form.weight[k] == Approx(closed[k]).margin(1e-13));
    }
    high.formToward(d, form);
    high.evaluateBasis(d, y.data());
    CHECK(form.weight == y);
  }
}

TEST_CASE("lobe basis: fitting several channels at once gives each channel's least-squares fit", "[lobe]") {
  // Reference: the documented SH fit solved here independently — the normal equations
  // (Yᵀ Y + ridge) x = Yᵀ v over the samples of positive weight, ridge 1e-3 of the mean
  // diagonal on every ℓ ≥ 1 coefficient, by Gauss–Jordan elimination with partial pivoting —
  // for three channels of pseudo-random values and two alternating sets of visible samples
  // (so that a basis keeping factorisations per set must not mix them up). HEALPix: the node
  // values themselves. Evaluating all channels at once must give each channel's own lobe.
  const SphericalHarmonicsBasis sh(3);
  const std::size_t n = sh.size(), S = sh.sampleDirections().size(), C = 3;
  std::vector<float> values(S * C);
  for (std::size_t j = 0; j < values.size(); ++j)
    values[j] = static_cast<float>(std::sin(1.7 * j) + 0.3 * std::cos(0.31 * j * j));
  std::vector<std::vector<float>> weightSets(2, std::vector<float>(S, 0.f));
  for (std::size_t j = 0; j < S; ++j) {
    weightSets[0][j] = sh.sampleDirections()[j].z > -0.2 ? 1.f : 0.f;
    weightSets[1][j] = sh.sampleDirections()[j].x > 0.1 ? 0.5f : 0.f;
  }
  for (int pass = 0; pass < 4; ++pass) {
    const std::vector<float>& w = weightSets[pass % 2];
    std::vector<float> coefficients(C * n);
    sh.fit(values.data(), C, w.data(), coefficients.data());
    std::vector<double> A(n * n, 0.0), y(n);
    std::vector<std::vector<double>> b(C, std::vector<double>(n, 0.0));
    for (std::size_t j = 0; j < S; ++j) {
      if (!(w[j] > 0)) continue;
      sh.evaluateBasis(sh.sampleDirections()[j], y.data());
      for (std::size_t r = 0; r < n; ++r) {
        for (std::size_t q = 0; q < n; ++q) A[r * n + q] += y[r] * y[q];
        for (std::size_t c = 0; c < C; ++c) b[c][r] += y[r] * values[j * C + c];
      }
    }
    double trace = 0;
    for (std::size_t r = 0; r < n; ++r) trace += A[r * n + r];
    for (std::size_t r = 1; r < n; ++r) A[r * n + r] += 1e-3 * trace / n;
    for (std::size_t c = 0; c < C; ++c) {
      std::vector<double> M = A, x = b[c];
      for (std::size_t col = 0; col < n; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < n; ++r) {
          if (std::abs(M[r * n + col]) > std::abs(M[pivot * n + col])) pivot = r;
        }
        for (std::size_t q = 0; q < n; ++q) std::swap(M[col * n + q], M[pivot * n + q]);
        std::swap(x[col], x[pivot]);
        for (std::size_t r = 0; r < n; ++r) {
          if (r == col) continue;
          const double factor = M[r * n + col] / M[col * n + col];
          for (std::size_t q = 0; q < n; ++q) M[r * n + q] -= factor * M[col * n + q];
          x[r] -= factor * x[col];
        }
      }
      for (std::size_t r = 0; r < n; ++r) {
        CAPTURE(pass, c, r);
        CHECK(coefficients[c * n + r] == Approx(x[r] / M[r * n + r]).epsilon(1e-5).margin(1e-6));
      }
    }
    // Evaluated all at once, each channel's lobe is its own: Σ_k x_k Y_k(ω).
    const Vec3d toward = Vec3d(0.3, -0.5, 0.8).normalized();
    std::vector<double> atOnce(C), basisThere(n);
    sh.evaluate(coefficients.data(), C, nullptr, toward, atOnce.data());
    sh.evaluateBasis(toward, basisThere.data());
    for (std::size_t c = 0; c < C; ++c) {
      double expected = 0;
      for (std::size_t r = 0; r < n; ++r) expected += coefficients[c * n + r] * basisThere[r];
      CHECK(atOnce[c] == Approx(expected).epsilon(1e-12));
    }
  }
  const HealpixBasis healpix(2);
  std::vector<float> nodes(healpix.size() * C), weights(healpix.size()), coefficients(C * healpix.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) nodes[j] = static_cast<float>(j) + 0.5f;
  for (std::size_t j = 0; j < weights.size(); ++j) weights[j] = j % 3 ? 1.f : 0.f;
  healpix.fit(nodes.data(), C, weights.data(), coefficients.data());
  for (std::size_t c = 0; c < C; ++c) {
    for (std::size_t j = 0; j < healpix.size(); ++j) {
      CHECK(coefficients[c * healpix.size() + j] == (weights[j] > 0 ? nodes[j * C + c] : 0.f));
    }
  }
  std::vector<double> atOnce(C);
  healpix.evaluate(coefficients.data(), C, nullptr, healpix.sampleDirections()[4], atOnce.data());
  for (std::size_t c = 0; c < C; ++c) CHECK(atOnce[c] == Approx(nodes[4 * C + c]).epsilon(1e-6));  // node 4 is kept
}
