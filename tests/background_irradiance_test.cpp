// Background irradiance, formulas (6)–(12): both estimators against configuration
// factors from Howell's catalogue, reciprocity, each other, and a white furnace.
#include "irradiance/background_irradiance.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_transport.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

json withMaterials(json scene) {
  scene["materials"] = {{"grey", {{"reflectance", 0.5}}}, {"white", {{"reflectance", 1.0}}}};
  return scene;
}

json item(json geometry, const std::string& material) {
  geometry["material"] = material;
  return geometry;
}

// Irradiance π on every facet of `material`, 0 elsewhere: with ρ = 1 those facets send
// L = ρE/π = 1 W m-2 sr-1 nm-1 in every direction, so E_t/π is the configuration factor.
SpectralField unitRadianceSources(const Scene& scene, const std::string& material) {
  SpectralField E("E", "W m-2 nm-1", scene.grid, scene.facets.size());
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    if (scene.materials[scene.facets.material[f]].name != material) continue;
    for (std::size_t c = 0; c < scene.grid.size(); ++c) E.row(f)[c] = static_cast<float>(M_PI);
  }
  return E;
}

struct Gathered {
  SpectralField E, stderr_;
};

Gathered gatherUnitRadiance(const Scene& scene, const TransportMatrix& matrix, const std::string& sourceMaterial) {
  const SpectralField source = unitRadianceSources(scene, sourceMaterial);
  Gathered g{SpectralField("E", "", scene.grid, scene.facets.size()),
             SpectralField("se", "", scene.grid, scene.facets.size())};
  gatherBounce(scene, matrix, {{&source, false, &g.E}}, &g.stderr_);
  return g;
}

// Configuration factor from the facets of `targetMaterial` (area-weighted) to the sources,
// with its standard error from the per-facet errors (independent rows).
std::pair<double, double> areaFactor(const Scene& scene, const Gathered& g, const std::string& targetMaterial) {
  double area = 0, factor = 0, variance = 0;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    if (scene.materials[scene.facets.material[f]].name != targetMaterial) continue;
    const double s = scene.facets.area_m2[f];
    area += s;
    factor += s * g.E.at(f, 0) / M_PI;
    variance += std::pow(s * g.stderr_.at(f, 0) / M_PI, 2);
  }
  return {factor / area, std::sqrt(variance) / area};
}

StageStats ignored;

// Two unit squares sharing the edge along the x axis: "floor" in z = 0 (normal +z) and
// "wall" in y = 0 (normal +y), each of 2·m² triangles.
Scene perpendicularSquares(int m) {
  json s = withMaterials(baseScene());
  s["geometry"] = {item(rectangle(1, 1, 2L * m * m, {0.5, 0.5, 0}), "grey"),
                   item(rectangle(1, 1, 2L * m * m, {0.5, 0, 0.5}, {-90, 0, 0}), "white")};
  return makeScene(s);
}

}  // namespace

TEST_CASE("exact and gathered factors of a sphere seen from below converge to (R/h)^2", "[background]") {
  // Howell B-21 (element below a sphere, normal toward its centre): F = (R/h)², R = 2, h = 12.
  const double reference = std::pow(2.0 / 12.0, 2);
  json s = withMaterials(baseScene());
  s["geometry"] = {item(rectangle(0.02, 0.02, 2), "grey"), item(sphere(2, 2400, {0, 0, 12}), "white")};
  const Scene scene = makeScene(s);
  const RayTracer tracer(scene.mesh, scene.facets);

  const Gathered exact = gatherUnitRadiance(scene, buildExactTransport(scene, tracer, 10, ignored, false), "white");
  // The tessellated sphere is inscribed in the true one: 2 400 triangles lose about 0.5 % of its
  // apparent size, so the factor is slightly low.
  const double F_exact = exact.E.at(0, 0) / M_PI;
  CHECK(F_exact == Approx(reference).epsilon(0.01));
  CHECK(F_exact < reference);

  const Gathered gathered =
      gatherUnitRadiance(scene, buildGatheringTransport(scene, tracer, 2048, 7, ignored, false), "white");
  const double F_gathered = gathered.E.at(0, 0) / M_PI, se = gathered.stderr_.at(0, 0) / M_PI;
  INFO("exact " << F_exact << ", gathered " << F_gathered << " ± " << se << ", Howell " << reference);
  CHECK(se > 0);
  CHECK(std::abs(F_gathered - F_exact) < 4 * se);
}

TEST_CASE("both estimators converge to Howell's factor for an element below a rectangle's corner", "[background]") {
  // Howell B-3 with a = 2, b = 1, c = 1: a tiny target facet at the origin, facing up, below the
  // corner of a 2 m × 1 m white rectangle at 1 m facing down.
  const double A = 2.0, B = 1.0;
  const double reference = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                            B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                           (2 * M_PI);
  // Near-field ratio 0: the point form everywhere, which converges as the cells shrink (h²);
  // 10 (the default): the contour form near, the point form far; 1e6: the contour form
  // everywhere, exact at any mesh size (up to the element's 1 mm offset from the corner).
  double previousPointError = INFINITY;
  for (long cells : {8L, 32L, 128L, 512L}) {
    json s = withMaterials(baseScene());
    s["geometry"] = {item(rectangle(0.002, 0.002, 2), "grey"),
                     item(rectangle(2, 1, 2 * cells, {1, 0.5, 1}, {180, 0, 0}), "white")};
    const Scene scene = makeScene(s);
    const RayTracer tracer(scene.mesh, scene.facets);
    const auto factor = [&](double ratio) {
      return gatherUnitRadiance(scene, buildExactTransport(scene, tracer, ratio, ignored, false), "white").E.at(0, 0) /
             M_PI;
    };
    const double pointError = std::abs(factor(0) - reference) / reference;
    const double defaultError = std::abs(factor(10) - reference) / reference;
    const double contourError = std::abs(factor(1e6) - reference) / reference;
    INFO(cells << " cells: relative errors point " << pointError << ", default " << defaultError << ", contour "
               << contourError);
    CHECK(pointError < previousPointError / 3);
    previousPointError = pointError;
    CHECK(defaultError < 2e-3);  // ratio 10: the point form from r = 10·√s on costs ~1e-3
    CHECK(contourError < 2e-4);
    if (cells == 512) {
      const Gathered g =
          gatherUnitRadiance(scene, buildGatheringTransport(scene, tracer, 8192, 5, ignored, false), "white");
      INFO("gathered F = " << g.E.at(0, 0) / M_PI << " ± " << g.stderr_.at(0, 0) / M_PI);
      CHECK(std::abs(g.E.at(0, 0) / M_PI - reference) < 4 * g.stderr_.at(0, 0) / M_PI);
    }
  }
}

TEST_CASE("perpendicular unit squares sharing an edge: F = 0.200044, finite at every mesh size", "[background]") {
  // Howell C-14 with H = W = 1 (two perpendicular plates sharing an edge): F = 0.200044.
  const double reference = 0.200044;
  double previousError = INFINITY;
  for (int m : {1, 2, 4, 8, 16}) {
    const Scene scene = perpendicularSquares(m);
    const RayTracer tracer(scene.mesh, scene.facets);
    const TransportMatrix matrix = buildExactTransport(scene, tracer, 10, ignored, false);
    const Gathered exact = gatherUnitRadiance(scene, matrix, "white");
    for (float v : exact.E.values) REQUIRE(std::isfinite(v));
    const double F = areaFactor(scene, exact, "grey").first;
    const double error = std::abs(F - reference);
    INFO("m = " << m << ": F = " << F << ", error " << error);
    CHECK(F > 0);
    CHECK(F < 0.5);
    if (m >= 4) CHECK(error < previousError);
    previousError = error;
  }
  CHECK(previousError < 0.01 * reference);

  // Gathering on the 8 × 8 mesh, within four standard errors of the reference.
  const Scene scene = perpendicularSquares(8);
  const RayTracer tracer(scene.mesh, scene.facets);
  const Gathered gathered =
      gatherUnitRadiance(scene, buildGatheringTransport(scene, tracer, 4096, 3, ignored, false), "white");
  const auto [F, se] = areaFactor(scene, gathered, "grey");
  INFO("gathered F = " << F << " ± " << se);
  CHECK(std::abs(F - reference) < 4 * se + 0.002);  // + the centroid-sampling error of the 8 × 8 mesh
}

TEST_CASE("the exact pair sum is reciprocal: s_i F_ij = s_j F_ji", "[background]") {
  const Scene scene = perpendicularSquares(8);
  const RayTracer tracer(scene.mesh, scene.facets);
  const TransportMatrix matrix = buildExactTransport(scene, tracer, 3, ignored, false);
  std::map<std::pair<std::uint32_t, std::uint32_t>, float> weight;
  for (std::size_t t = 0; t < matrix.rows(); ++t) {
    for (auto e = matrix.rowStart[t]; e < matrix.rowStart[t + 1]; ++e)
      weight[{std::uint32_t(t), matrix.source[e]}] = matrix.weightOf(t, e);
  }
  std::size_t far = 0;
  double near_ts = 0, near_st = 0;
  for (const auto& [pair, w] : weight) {
    const auto [t, s] = pair;
    const auto reverse = weight.find({s, t});
    REQUIRE(reverse != weight.end());
    const double lhs = scene.facets.area_m2[t] * w, rhs = scene.facets.area_m2[s] * reverse->second;
    const Vec3f d = scene.facets.centroid_m[s] - scene.facets.centroid_m[t];
    if (d.length2() > 9 * scene.facets.area_m2[s] && d.length2() > 9 * scene.facets.area_m2[t]) {
      CHECK(lhs == Approx(rhs).epsilon(1e-5));  // point form: symmetric by construction
      ++far;
    } else {
      near_ts += lhs, near_st += rhs;  // contour form at one end: reciprocal in the sum
    }
  }
  CHECK(far > 1000);
  CHECK(near_ts == Approx(near_st).epsilon(0.02));
}

TEST_CASE("an open flat ground receives no background at all", "[background]") {
  json s = baseScene();
  s["geometry"] = json::array({rectangle(10, 10, 800)});
  const Scene scene = makeScene(s);
  const RayTracer tracer(scene.mesh, scene.facets);
  CHECK(buildExactTransport(scene, tracer, 10, ignored, false).entries() == 0);
  CHECK(buildGatheringTransport(scene, tracer, 64, 1, ignored, false).entries() == 0);
  const Irradiance light = computeIrradiance(scene);
  const BackgroundResult bkg = computeBackgroundIrradiance(scene, tracer, light.E_dir, light.E_sky, false);
  for (float v : bkg.E_bkg.values) CHECK(v == 0.f);
}

TEST_CASE("sphere over ground: no background on the top, growing toward the bottom; estimators agree", "[background]") {
  json s = baseScene();
  s["geometry"] = {rectangle(10, 10, 2000), sphere(2, 600, {0, 0, 12})};
  s["accuracy"]["background"] = {{"estimator", "exact"}, {"bounces", 1}};
  const Scene exactScene = makeScene(s);
  s["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 1024}, {"bounces", 1}};
  const Scene gatherScene = makeScene(s);
  const RayTracer tracer(exactScene.mesh, exactScene.facets);
  const Irradiance light = computeIrradiance(exactScene);
  const BackgroundResult exact = computeBackgroundIrradiance(exactScene, tracer, light.E_dir, light.E_sky, false);
  const BackgroundResult gathered = computeBackgroundIrradiance(gatherScene, tracer, light.E_dir, light.E_sky, false);

  // A facet whose K rays all miss a small, grazing part of the ground reports a standard error
  // of 0: the estimator's resolution is one hit, π/K times the brightest source radiance.
  double brightest = 0;
  for (std::size_t f = 0; f < exactScene.facets.size(); ++f) {
    brightest = std::max(brightest, 0.5 * (light.E_dir.at(f, 0) + light.E_sky.at(f, 0)) / M_PI);
  }
  const double oneHit = M_PI / 1024 * brightest;
  std::map<int, std::pair<double, int>> byLatitude;  // sphere facets by normal z, in steps of 0.1
  std::size_t compared = 0, within = 0;
  for (std::size_t f = 2000; f < exactScene.facets.size(); ++f) {
    const Vec3f p = exactScene.facets.centroid_m[f], n = exactScene.facets.normal[f];
    // Geometry: a facet whose tangent plane has all four ground corners behind it sees no ground.
    bool seesGround = false;
    for (float x : {-5.f, 5.f}) {
      for (float y : {-5.f, 5.f}) seesGround |= ((Vec3f(x, y, 0) - p) ^ n) > 0;
    }
    if (!seesGround) CHECK(exact.E_bkg.at(f, 0) == 0.f);
    if (!seesGround) CHECK(gathered.E_bkg.at(f, 0) == 0.f);
    auto& band = byLatitude[static_cast<int>(std::floor(n.z * 10))];
    band.first += exact.E_bkg.at(f, 0), band.second += 1;
    const double se = gathered.E_bkg_stderr.at(f, 0);
    if (exact.E_bkg.at(f, 0) > 0) {
      ++compared;
      within += std::abs(gathered.E_bkg.at(f, 0) - exact.E_bkg.at(f, 0)) <= 4 * se + 3 * oneHit;
    }
  }
  // Mean E_bkg per band of latitude rises from the equator to the bottom (the paper's Fig. 6).
  double previous = 0;
  for (int band = -1; band >= -10; --band) {
    if (byLatitude[band].second == 0) continue;  // no facet normal in this band on a coarse sphere
    const double mean = byLatitude[band].first / byLatitude[band].second;
    INFO("band " << band << ": " << mean);
    CHECK(mean > previous);
    previous = mean;
  }
  CHECK(compared > 200);
  CHECK(within >= 0.99 * compared);
}

TEST_CASE("white furnace: Lo tends to L as bounces increase, within the reported bound", "[background]") {
  // Every surface ρ = 1 and the same radiance L = 1 from every direction of the full sphere:
  // in equilibrium every facet reflects Lo = ρ·E_in/π = L.
  json s = baseScene();
  s["materials"] = {{"grey", {{"reflectance", 1.0}}}};
  s["atmosphere"]["E0"] = {0, 0};
  s["atmosphere"]["sky_radiance"] = {{"isotropic", {1, 1}}, {"below_horizon", true}};
  s["accuracy"]["sky"] = {{"rule", "gauss"}, {"zenith_samples", 24}, {"azimuth_samples", 96}};
  s["geometry"] = {rectangle(10, 10, 200), sphere(2, 200, {0, 0, 3})};
  const auto run = [&](int bounces) {
    s["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 1024}, {"bounces", bounces}};
    const Scene scene = makeScene(s);
    const RayTracer tracer(scene.mesh, scene.facets);
    const Irradiance light = computeIrradiance(scene);
    BackgroundResult r = computeBackgroundIrradiance(scene, tracer, light.E_dir, light.E_sky, false);
    std::vector<double> E_in(scene.facets.size());
    for (std::size_t f = 0; f < E_in.size(); ++f) E_in[f] = light.E_sky.at(f, 0) + r.E_bkg.at(f, 0);
    return std::pair{E_in, r.residualBound};
  };
  const auto [converged, unusedBound] = run(40);
  for (double E : converged) CHECK(E / M_PI == Approx(1.0).epsilon(0.03));  // Lo = E_in/π → L
  double previousResidual = INFINITY;
  for (int n = 1; n <= 4; ++n) {
    const auto [E, bound] = run(n);
    double residual = 0;
    for (std::size_t f = 0; f < E.size(); ++f) residual = std::max(residual, converged[f] - E[f]);
    INFO(n << " bounces: residual " << residual << ", reported bound " << bound);
    CHECK(residual <= bound * 1.05 + 1e-4);
    CHECK(residual < previousResidual);
    previousResidual = residual;
  }
}
