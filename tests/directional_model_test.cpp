// The hemispherical tables of the directional models (reflectance/directional_model.h): built
// from shared components (RPV: M·F and M·F/(1 + G) per k and Θ), they must equal the direct
// quadrature of the clipped ρ of each channel (hemisphericalIntegral, the second estimator,
// which does not use the components), and channels with equal parameters equal tables.
#include "core/units.h"
#include "reflectance/ross_li.h"
#include "reflectance/rpv.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace plenoscene;

namespace {

constexpr double kNodeStep_rad = 0.5 * kPi / DirectionalModel::kTableIntervals;

// D(θ)/π from the table: radianceFromDiffuse with E = 1 in every channel.
std::vector<float> diffuseOverPiFromTable(const DirectionalModel& m, double zenith) {
  const std::vector<float> E(m.channels(), 1.0f);
  std::vector<float> L(m.channels());
  m.radianceFromDiffuse(E.data(), directionFromAngles(zenith, 0.3), L.data());
  return L;
}

// Largest |table − quadrature| relative to the quadrature over the table nodes (every 5th node
// and the last three, which hold the grazing floor), for both tables of channel c.
double largestRelativeDifference(const DirectionalModel& m, std::size_t c) {
  double worst = 0;
  for (int node = 0; node <= DirectionalModel::kTableIntervals; ++node) {
    if (node % 5 != 0 && node < DirectionalModel::kTableIntervals - 2) continue;
    const double zenith = node * kNodeStep_rad;
    const double albedo = m.albedoByQuadrature(zenith, c);
    const double diffuseOverPi = m.diffuseFactorByQuadrature(zenith, c) / kPi;
    const double albedoTable = m.directionalAlbedo(directionFromAngles(zenith, 1.1), c);
    const double diffuseTable = diffuseOverPiFromTable(m, zenith)[c];
    worst = std::max(
        {worst, std::abs(albedoTable - albedo) / albedo, std::abs(diffuseTable - diffuseOverPi) / diffuseOverPi});
  }
  return worst;
}

}  // namespace

TEST_CASE("RPV tables from shared components equal the direct quadrature of every channel", "[rpv][tables]") {
  // Channels 0–2: the grass k and Θ with three ρ0 and ρ_c = ρ0 (the 3-parameter RPV of the
  // default scene: one group); 3: the 4-parameter form; 4: the plowed field (another group);
  // 5: ρ_c = 2.5, outside the reader's range, where ρ goes negative and the clip acts (a
  // group of its own, tabulated from the clipped ρ).
  const Rpv m({{0.05, 0.780, -0.1, 0.05},
               {0.183, 0.780, -0.1, 0.183},
               {0.35, 0.780, -0.1, 0.35},
               {0.183, 0.780, -0.1, 0.6},
               {0.076, 0.648, -0.290, 0.076},
               {0.183, 0.780, -0.1, 2.5}});
  // Reference: the same Gauss–Legendre × periodic quadrature of ρ itself per channel; the
  // tables hold floats (relative rounding 6e-8) and the components are summed in another
  // order, so allow 1e-6 (measured at most 5.5e-8).
  for (std::size_t c = 0; c < m.channels(); ++c) {
    INFO("channel " << c);
    CHECK(largestRelativeDifference(m, c) < 1e-6);
  }
}

TEST_CASE("Ross-Li tables equal the direct quadrature of every channel", "[ross_li][tables]") {
  // Reference: hemisphericalIntegral of the clipped ρ; the default grouping (one component, ρ)
  // sums the same terms in the same order, so only the float rounding of the table remains.
  const RossLi m({{0.3, 0.1, 0.03}, {0.05, 0.02, 0.2}, {0.3, 0.1, 0.03}}, RossLiShape{});
  for (std::size_t c = 0; c < m.channels(); ++c) {
    INFO("channel " << c);
    CHECK(largestRelativeDifference(m, c) < 1e-6);
  }
}

TEST_CASE("Channels with equal parameters get equal tables, and RPV tables scale with rho0", "[rpv][ross_li][tables]") {
  // Reference: a table is a function of the channel's parameters alone, so equal parameters
  // give bit-equal tables; and for a fixed ρ_c, ρ is ρ0 times a function of the geometry
  // (Rahman et al. 1993, eq. 4), so doubling ρ0 doubles both tables (to float rounding).
  const Rpv rpv(
      {{0.1, 0.780, -0.1, 0.3}, {0.076, 0.648, -0.290, 0.076}, {0.1, 0.780, -0.1, 0.3}, {0.2, 0.780, -0.1, 0.3}});
  const RossLi rossLi({{0.3, 0.1, 0.03}, {0.05, 0.02, 0.2}, {0.3, 0.1, 0.03}}, RossLiShape{});
  for (int node = 0; node <= DirectionalModel::kTableIntervals; node += 3) {
    const double zenith = node * kNodeStep_rad + 0.2 * kNodeStep_rad;  // between nodes: interpolated
    const Vec3d in = directionFromAngles(zenith, 2.0);
    CHECK(rpv.directionalAlbedo(in, 0) == rpv.directionalAlbedo(in, 2));
    CHECK(rossLi.directionalAlbedo(in, 0) == rossLi.directionalAlbedo(in, 2));
    const std::vector<float> dRpv = diffuseOverPiFromTable(rpv, zenith),
                             dRossLi = diffuseOverPiFromTable(rossLi, zenith);
    CHECK(dRpv[0] == dRpv[2]);
    CHECK(dRossLi[0] == dRossLi[2]);
    CHECK(rpv.directionalAlbedo(in, 3) == Approx(2 * rpv.directionalAlbedo(in, 0)).epsilon(1e-6));
    CHECK(dRpv[3] == Approx(2 * dRpv[0]).epsilon(1e-6));
  }
  CHECK(rpv.largestAlbedo(0) == rpv.largestAlbedo(2));
  CHECK(rpv.largestAlbedo(3) == Approx(2 * rpv.largestAlbedo(0)).epsilon(1e-6));
}
