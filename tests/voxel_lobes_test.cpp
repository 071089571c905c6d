// Voxel aggregation (store/voxel_lobe_builder.h): buildVoxelLobes groups a voxel's facets by
// material and normal and evaluates each group once (OutgoingRadiance::towardSum), and fits
// all channels at once. Reference: sampleVoxel, the direct evaluation of formula (13) facet
// by facet (each facet's Lo weighted by its projected area), and towardSum against the sum
// of the facets' own toward().
#include "lightfield/healpix_basis.h"
#include "simulated_scene.h"
#include "store/voxel_lobe_builder.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// An RPV grass ground of 1 152 facets under a Lambertian sphere close above it, so that
// ground facets lose part of their sky and receive background light; the built-in clear sky
// with its CIE sky (anisotropic), sun at 35° from the south-east.
json groundUnderSphere() {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 35}, {"azimuth_deg", 300}};
  d["materials"] = {{"grass", {{"model", "rpv"}, {"rho0", 0.183}, {"k", 0.780}, {"theta", -0.1}}},
                    {"grey", {{"reflectance", 0.5}}}};
  d["atmosphere"] = {{"model", "clear_sky"},    {"profile", "mid_latitude_summer"},
                     {"day_of_year", 172},      {"latitude_deg", 45},
                     {"surface_altitude_m", 0}, {"aerosol", {{"type", "rural"}, {"tau500", 0.084}, {"alpha", 1.14}}},
                     {"ground_albedo", 0.2},    {"sky", {{"model", "cie"}, {"type", 12}}}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 64}, {"bounces", 2}};
  json ground = rectangle(3, 3, 1152);
  ground["material"] = "grass";
  d["geometry"] = {ground, sphere(0.6, 200, {0.2, -0.1, 1.0})};
  return d;
}

}  // namespace

TEST_CASE("voxel lobes: towardSum over facets of one normal equals the weighted sum of their own Lo", "[voxel_lobes]") {
  // Reference: toward() facet by facet, weighted and summed (formula 13 is linear in each
  // facet's incident light).
  const auto s = simulate(groundUnderSphere());
  const std::size_t C = s->scene.grid.size();
  const std::vector<Vec3d> views{directionFromAngles(0, 0), directionFromAngles(0.5, 1.0),
                                 directionFromAngles(1.2, 4.0),
                                 directionFromAngles(2.0, 2.0)};  // the last one below the ground's horizon
  const std::vector<std::uint32_t> group{0, 1, 2, 40, 41, 300, 301, 576, 577, 1000};  // ground facets
  const std::vector<float> weights{0.5f, 1.f, 2.f, 0.25f, 1.f, 3.f, 0.1f, 1.f, 0.7f, 1.5f};
  std::vector<float> sum(views.size() * C), one(views.size() * C);
  std::vector<double> expected(views.size() * C, 0.0);
  for (std::size_t i = 0; i < group.size(); ++i) {
    s->radiance->toward(group[i], views, one.data());
    for (std::size_t k = 0; k < one.size(); ++k) expected[k] += weights[i] * double(one[k]);
  }
  s->radiance->towardSum(group.data(), weights.data(), group.size(), views, sum.data());
  double largest = 0;
  for (double e : expected) largest = std::max(largest, e);
  REQUIRE(largest > 0);
  for (std::size_t k = 0; k < sum.size(); ++k) CHECK(sum[k] == Approx(expected[k]).margin(1e-6 * largest));
  for (std::size_t c = 0; c < C; ++c) CHECK(sum[3 * C + c] == 0.f);

  // Facets of different normals cannot share the BRF product.
  const std::vector<std::uint32_t> mixed{0, static_cast<std::uint32_t>(s->scene.facets.size() - 1)};
  CHECK_THROWS_AS(s->radiance->towardSum(mixed.data(), weights.data(), 2, views, sum.data()), std::invalid_argument);
}

TEST_CASE("voxel lobes: grouping facets by material and normal gives the lobes of the facet-by-facet evaluation",
          "[voxel_lobes]") {
  // Reference: sampleVoxel (formula 13 facet by facet) at the HEALPix nodes, which the
  // HEALPix basis stores as they are.
  const auto s = simulate(groundUnderSphere());
  const std::size_t C = s->scene.grid.size();
  const double voxelSize = 0.5;
  const HealpixBasis basis(4);
  const VoxelLobes lobes = buildVoxelLobes(s->scene, *s->radiance, basis, voxelSize);
  const VoxelMembers members = binFacets(s->scene, voxelSize);
  REQUIRE(lobes.voxels == members.voxels);

  // The scene must exercise the grouping: voxels holding several facets of one normal (the
  // ground), and voxels holding facets of several normals (the sphere).
  std::size_t grouped = 0, mixed = 0;
  for (std::size_t v = 0; v < members.voxels.size(); ++v) {
    std::map<std::array<float, 3>, int> normals;
    for (std::uint64_t e = members.start[v]; e < members.start[v + 1]; ++e) {
      const Vec3f n = s->scene.facets.normal[members.facet[e]];
      ++normals[{n.x, n.y, n.z}];
    }
    if (std::any_of(normals.begin(), normals.end(), [](const auto& x) { return x.second > 1; })) ++grouped;
    if (normals.size() > 1) ++mixed;
  }
  CHECK(grouped >= 30);
  CHECK(mixed >= 5);

  double worst = 0;
  std::size_t compared = 0;
  for (std::size_t v = 0; v < members.voxels.size(); ++v) {
    const VoxelSamples direct = sampleVoxel(s->scene, *s->radiance, members, v, basis.sampleDirections());
    for (std::size_t c = 0; c < C; ++c) {
      double scale = 0;
      for (std::size_t j = 0; j < basis.size(); ++j) scale = std::max(scale, double(direct.radiance[j * C + c]));
      if (scale <= 0) continue;
      for (std::size_t j = 0; j < basis.size(); ++j) {
        if (!(direct.area[j] > 0)) continue;
        worst = std::max(worst, std::abs(lobes.lobe(v, c)[j] - direct.radiance[j * C + c]) / scale);
        ++compared;
      }
    }
    for (std::size_t j = 0; j < basis.size(); ++j) {
      CHECK(lobes.areaLobe(v)[j] == Approx(direct.area[j]).epsilon(1e-5).margin(1e-9));
    }
  }
  CAPTURE(compared);
  CHECK(compared > 10000);
  CHECK(worst < 1e-5);  // float sums in another order
}
