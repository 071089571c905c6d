// Direct-sun irradiance, formula (2) (irradiance/direct_irradiance.h):
// E_dir = F · τd(θs) · E0 · cos θs', on open facets and in the shadow of the paper's
// sphere-over-ground scene (METHOD.md §4).
#include "core/units.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

const double kWavelengths[2] = {450, 650};

// τd · E0 at the fixture's wavelengths (linear tables, scene_fixtures.h).
double beam(std::size_t channel) {
  const double w = kWavelengths[channel];
  return linear(kAtmosphere.E0_400, kAtmosphere.E0_700, w) * linear(kAtmosphere.tau_400, kAtmosphere.tau_700, w);
}

}  // namespace

TEST_CASE("Direct: an open facet gets tau_d E0 cos(theta_s')", "[direct_irradiance]") {
  // Reference: formula (2) with F = 1; cos θs' = n · s with n the rotated facet normal
  // and s the sun direction (zenith 40°, azimuth 30° from East toward North).
  json document = baseScene();
  document["sun"] = {{"zenith_deg", 40}, {"azimuth_deg", 30}};
  // Squares far apart (no mutual shadowing): flat, tilted about x and about y, facing down.
  document["geometry"] =
      json::array({rectangle(1, 1, 2, {0, 0, 0}), rectangle(1, 1, 2, {10, 0, 0}, {35, 0, 0}),
                   rectangle(1, 1, 2, {20, 0, 0}, {0, -50, 0}), rectangle(1, 1, 2, {30, 0, 0}, {180, 0, 0})});
  const Scene scene = makeScene(document);
  const Irradiance r = computeIrradiance(scene, false);
  const Vec3d s = directionFromAngles(radiansFromDegrees(40), radiansFromDegrees(30));
  // Expected normals from the rotations, whichever sense rotate_deg turns: about x by 35°
  // the normal is (0, ±sin 35°, cos 35°), about y by −50° it is (±sin 50°, 0, cos 50°).
  const Vec3f& nx = scene.facets.normal[2];
  const Vec3f& ny = scene.facets.normal[4];
  CHECK(std::abs(nx.y) == Approx(std::sin(radiansFromDegrees(35))).epsilon(1e-6));
  CHECK(std::abs(ny.x) == Approx(std::sin(radiansFromDegrees(50))).epsilon(1e-6));
  for (std::size_t f = 0; f < 8; ++f) {
    const Vec3f& n = scene.facets.normal[f];
    const double cosTheta = std::max(0.0, n.x * s.x + n.y * s.y + n.z * s.z);
    for (std::size_t c = 0; c < 2; ++c) {
      CAPTURE(f, c);
      CHECK(r.E_dir.at(f, c) == Approx(beam(c) * cosTheta).epsilon(1e-6).margin(1e-7));
    }
  }
  CHECK(r.E_dir.at(0, 0) == Approx(beam(0) * std::cos(radiansFromDegrees(40))).epsilon(1e-6));
  CHECK(r.E_dir.at(6, 0) == 0);    // facing down
  CHECK(r.directStats.rays == 6);  // one shadow ray per facet facing the sun
}

TEST_CASE("Direct: tau_d tabulated by sun zenith is interpolated linearly; no beam below the horizon",
          "[direct_irradiance]") {
  // Reference: linear interpolation between the rows at 0° and 60°: at 45°, τd = ¼ τ(0) + ¾ τ(60).
  json document = baseScene();
  document["geometry"] = json::array({rectangle(1, 1, 2)});
  document["atmosphere"]["tau_d"] = {{"sun_zenith_deg", {0, 60}}, {"values", {{0.6, 0.9}, {0.2, 0.5}}}};
  document["sun"] = {{"zenith_deg", 45}, {"azimuth_deg", 0}};
  const Irradiance r = computeIrradiance(makeScene(document), false);
  const double tau450 = 0.25 * linear(0.6, 0.9, 450) + 0.75 * linear(0.2, 0.5, 450);
  const double E0_450 = linear(kAtmosphere.E0_400, kAtmosphere.E0_700, 450);
  CHECK(r.E_dir.at(0, 0) == Approx(E0_450 * tau450 * std::cos(kPi / 4)).epsilon(1e-6));

  document["sun"] = {{"zenith_deg", 95}, {"azimuth_deg", 0}};
  document["atmosphere"]["tau_d"] = {0.5, 0.8};
  document["geometry"] = json::array({rectangle(1, 1, 2, {0, 0, 0}, {90, 0, 0})});  // vertical
  const Irradiance below = computeIrradiance(makeScene(document), false);
  CHECK(below.E_dir.at(0, 0) == 0);
  CHECK(below.E_dir.at(1, 1) == 0);
  CHECK(below.directStats.rays == 0);
}

TEST_CASE("Direct: the sphere's shadow on the ground is the disk below it", "[direct_irradiance]") {
  // Scene of METHOD.md §4: ground 10 × 10 m in 20000 triangles at z = 0, sphere of radius
  // R = 2 m in 2400 triangles centred at (0, 0, 12), sun at the zenith.
  const double R = 2, s = 0.1;  // s: ground cell size, 10 m / 100 cells
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 20000), sphere(R, 2400, {0, 0, 12})});
  const Scene scene = makeScene(document);
  const Irradiance r = computeIrradiance(scene, false);
  const std::size_t groundFacets = 20000;

  SECTION("shadow area and centre") {
    // Reference: a vertical sun projects the sphere onto the disk of radius R, area πR².
    // Tolerance: (1) the polygonal silhouette. The UV sphere's outline seen from above is a
    // regular polygon of its segment count N inscribed in its widest vertex ring; for the
    // 2400-triangle sphere N >= 48 and that ring lies within half a latitude step
    // (<= 3.75°) of the equator, so the outline covers at least
    // sin(2π/N)/(2π/N) · cos²(3.75°) = 0.9929 of πR², and never more than πR².
    // (2) The facet rows. Each triangle counts whole by the ray from its centroid, so the
    // area is (triangle area) × (number of centroids inside the outline): a lattice-point
    // count in a disk, whose error the Gauss circle problem bounds by O(r^{2/3}) lattice
    // cells for radius r in cell units (Sierpiński). Here r = R/s = 20, so allow
    // r^{2/3} s² = 0.074 m² (0.6 % of πR²) either side.
    double shadowArea = 0, cx = 0, cy = 0;
    for (std::size_t f = 0; f < groundFacets; ++f) {
      REQUIRE(scene.facets.normal[f].z == Approx(1));
      if (r.E_dir.at(f, 0) == 0 && r.E_dir.at(f, 1) == 0) {
        shadowArea += scene.facets.area_m2[f];
        cx += scene.facets.area_m2[f] * scene.facets.centroid_m[f].x;
        cy += scene.facets.area_m2[f] * scene.facets.centroid_m[f].y;
      } else {
        // Lit ground faces the sun squarely: cos θs' = 1.
        REQUIRE(r.E_dir.at(f, 0) == Approx(beam(0)).epsilon(1e-6));
        REQUIRE(r.E_dir.at(f, 1) == Approx(beam(1)).epsilon(1e-6));
      }
    }
    const double disk = kPi * R * R;
    const double rows = std::pow(R / s, 2.0 / 3.0) * s * s;
    const double N = 48;
    const double outline = std::sin(2 * kPi / N) / (2 * kPi / N) * std::pow(std::cos(radiansFromDegrees(3.75)), 2);
    CAPTURE(shadowArea, disk, outline * disk, rows);
    CHECK(shadowArea >= outline * disk - rows);
    CHECK(shadowArea <= disk + rows);
    // Reference: symmetry — the shadow lies straight below the sphere; its area-weighted
    // centre is within a small fraction of a cell of the axis.
    CHECK(std::abs(cx / shadowArea) < s / 10);
    CHECK(std::abs(cy / shadowArea) < s / 10);
  }

  SECTION("sphere: tau_d E0 cos on the upper half, nothing on the lower half") {
    // Reference: formula (2); the sphere is convex, so nothing shades its upper half from a
    // zenith sun (cos θs' = n_z), and its lower half faces away from the sun.
    std::size_t top = groundFacets;
    for (std::size_t f = groundFacets; f < scene.facets.size(); ++f) {
      if (scene.facets.centroid_m[f].z > scene.facets.centroid_m[top].z) top = f;
      const double nz = scene.facets.normal[f].z;
      for (std::size_t c = 0; c < 2; ++c) {
        CAPTURE(f, c, nz);
        if (scene.facets.centroid_m[f].z < 12) {
          REQUIRE(r.E_dir.at(f, c) == 0);
        } else {
          REQUIRE(r.E_dir.at(f, c) == Approx(beam(c) * nz).epsilon(1e-6));
        }
      }
    }
    CHECK(scene.facets.normal[top].z > 0.99);
    CHECK(r.E_dir.at(top, 0) == Approx(beam(0) * scene.facets.normal[top].z).epsilon(1e-6));
    CHECK(r.E_dir.at(top, 1) == Approx(beam(1) * scene.facets.normal[top].z).epsilon(1e-6));
  }
}
