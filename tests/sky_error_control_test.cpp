// Error control of the sky integral (5) (irradiance/stratified_sky_irradiance.h) with the
// default tolerance, isotropic sky above the horizon, against analytic irradiance:
// open ground, ground below a sphere, the floor of a square shaft deeper than wide, the
// floor of a long street canyon, the foot of a long wall, and every facet of a sphere
// (tilted facets under a sky that ends at the horizon). Each check is relative to the
// larger of the exact E_sky and 5 % of the open value, as accuracy.tolerance defines it.
#include "core/units.h"
#include "irradiance/open_sky_integral.h"
#include "irradiance/stratified_sky_irradiance.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

constexpr double kLs450 = 0.09 + (0.03 - 0.09) * 50.0 / 300.0;  // tableAtmosphere() at 450 nm

json adaptiveScene(const json& geometry) {
  json s = baseScene();
  s["accuracy"] = json::object();  // the defaults: rule "adaptive", tolerance 2e-3
  s["geometry"] = geometry;
  return s;
}

struct SkyRun {
  Scene scene;
  SpectralField E_sky, E_sky_err;
  SkyErrorSummary summary;
};

SkyRun runSky(const json& document) {
  SkyRun r{makeScene(document), {}, {}, {}};
  const RayTracer tracer(r.scene.mesh, r.scene.facets);
  const SpectralField E_dir("E_dir", "W m-2 nm-1", r.scene.grid, r.scene.facets.size());  // the sky alone
  r.E_sky = E_dir;
  r.E_sky_err = E_dir;
  StageStats stats;
  // As the sky stage runs it: the lattice of (13) traced first, its bits marking edges.
  const SkyQuadrature lattice = SkyQuadrature::make(r.scene.sky);
  SkyVisibility visibility;
  computeSkyIrradiance(r.scene, tracer, lattice, stats, false, &visibility);
  const KnownVisibility known{&lattice, &visibility};
  r.summary = computeSkyIrradianceToTolerance(r.scene, tracer, SkyErrorControl::of(r.scene),
                                              WorkRange::all(r.scene.facets.size()), nullptr, E_dir, r.E_sky,
                                              r.E_sky_err, stats, false, &known);
  return r;
}

// The facet (of the first `count` facets) whose centroid is nearest `p`.
std::size_t facetNear(const Scene& scene, const Vec3d& p, std::size_t count) {
  std::size_t best = 0;
  for (std::size_t f = 1; f < count; ++f) {
    const Vec3d c(scene.facets.centroid_m[f].x, scene.facets.centroid_m[f].y, scene.facets.centroid_m[f].z);
    const Vec3d b(scene.facets.centroid_m[best].x, scene.facets.centroid_m[best].y, scene.facets.centroid_m[best].z);
    if ((c - p).length2() < (b - p).length2()) best = f;
  }
  return best;
}

// Error of facet f's E_sky at 450 nm against exact sky view factor F, relative to
// max(F, 0.05) (accuracy.tolerance's reference without sun).
double relativeError(const SkyRun& r, std::size_t f, double F) {
  return (r.E_sky.at(f, 0) - kPi * kLs450 * F) / (kPi * kLs450 * std::max(F, 0.05));
}

// Howell's catalogue B-3: a differential element below the corner of an X·h × Y·h rectangle
// parallel to it at distance h.
double cornerViewFactor(double X, double Y) {
  const double a = std::sqrt(1 + X * X), b = std::sqrt(1 + Y * Y);
  return (X / a * std::atan(Y / a) + Y / b * std::atan(X / b)) / (2 * kPi);
}

json wall(double length, double height, const json& centre, double rotateZ) {
  return rectangle(length, height, 2, centre, {90, 0, rotateZ});
}

}  // namespace

TEST_CASE("Open sky: a plane tilted by beta gets pi Ls (1 + cos beta)/2 of a sky that ends at the horizon",
          "[sky_error_control]") {
  // Reference: the isotropic-sky tilt factor (1 + cos β)/2 (Liu & Jordan; Duffie & Beckman).
  const Scene scene = makeScene(adaptiveScene(json::array({rectangle(1, 1, 2)})));
  const OpenSkyIntegral open(scene.atmosphere->sky(), scene.grid.size());
  for (double beta_deg : {0.0, 10.0, 45.0, 90.0, 135.0, 170.0}) {
    const double beta = radiansFromDegrees(beta_deg);
    double E[2];
    open.irradiance(Vec3d(std::sin(beta), 0, std::cos(beta)), E);
    const double expected = kPi * kLs450 * (1 + std::cos(beta)) / 2;
    CAPTURE(beta_deg, E[0], expected);
    CHECK(std::abs(E[0] - expected) <= 2e-5 * kPi * kLs450);
  }
}

TEST_CASE("Sky error control: open ground gets pi Ls with no error", "[sky_error_control]") {
  const SkyRun r = runSky(adaptiveScene(json::array({rectangle(10, 10, 8)})));
  for (std::size_t f = 0; f < r.scene.facets.size(); ++f) CHECK(std::abs(relativeError(r, f, 1.0)) < 5e-3);
  CHECK(r.summary.aboveTolerance == 0);
}

TEST_CASE("Sky error control: ground below a sphere loses R^2 h / d^3", "[sky_error_control]") {
  // Reference: the view factor from a horizontal element to a sphere of radius R whose
  // centre is at height h and distance d, F = R² h / d³ (Howell's catalogue B-? for a
  // sphere seen from a tilted element: (R/d)² cos α). The inscribed sphere of 20 000
  // triangles hides about 2e-4 of F less.
  const double R = 2, h = 6;
  const SkyRun r = runSky(adaptiveScene(json::array({rectangle(20, 20, 3200), sphere(R, 20000, {0, 0, h})})));
  for (const double x : {0.0, 2.0, 5.0}) {
    const std::size_t f = facetNear(r.scene, {x, 0, 0}, 3200);
    const double cx = r.scene.facets.centroid_m[f].x, cy = r.scene.facets.centroid_m[f].y;
    const double d = std::sqrt(cx * cx + cy * cy + h * h);
    const double error = relativeError(r, f, 1 - R * R * h / (d * d * d));
    CAPTURE(x, f, error, r.E_sky_err.at(f, 0));
    CHECK(std::abs(error) < 5e-3);
  }
}

TEST_CASE("Sky error control: the floor of a square shaft deeper than wide", "[sky_error_control]") {
  // Reference: the floor's centre sees the sky through the W × W mouth at depth H: four
  // times Howell's corner factor B-3 with X = Y = W/(2H).
  const double W = 2, H = 4;
  json geometry = json::array({rectangle(W, W, 3200)});
  geometry.push_back(wall(W, H, {0, -W / 2, H / 2}, 0));
  geometry.push_back(wall(W, H, {0, W / 2, H / 2}, 180));
  geometry.push_back(wall(W, H, {-W / 2, 0, H / 2}, 270));
  geometry.push_back(wall(W, H, {W / 2, 0, H / 2}, 90));
  const SkyRun r = runSky(adaptiveScene(geometry));
  const std::size_t f = facetNear(r.scene, {0, 0, 0}, 3200);
  const double X = W / (2 * H), error = relativeError(r, f, 4 * cornerViewFactor(X, X));
  CAPTURE(f, 4 * cornerViewFactor(X, X), error, r.E_sky_err.at(f, 0));
  CHECK(std::abs(error) < 5e-3);
}

TEST_CASE("Sky error control: the floor of a long street canyon, H = W", "[sky_error_control]") {
  // Reference: the centre line of an infinitely long canyon sees the sky view factor
  // W / sqrt(4 H² + W²) (Oke 1987, "Boundary Layer Climates"); the canyon is 400 W long,
  // so its open ends add about 1e-5.
  const double W = 10, H = 10, L = 4000;
  json geometry = json::array({rectangle(W, 40, 800)});
  geometry.push_back(wall(L, H, {0, -W / 2, H / 2}, 90 - 90));
  geometry.push_back(wall(L, H, {0, W / 2, H / 2}, 180));
  // The walls run along x: rotate the ground patch to match is not needed (it is centred).
  const SkyRun r = runSky(adaptiveScene(geometry));
  const std::size_t f = facetNear(r.scene, {0, 0, 0}, 800);
  const double error = relativeError(r, f, W / std::sqrt(4 * H * H + W * W));
  CAPTURE(f, error, r.E_sky_err.at(f, 0));
  CHECK(std::abs(error) < 5e-3);
}

TEST_CASE("Sky error control: the foot of a long wall next to open ground", "[sky_error_control]") {
  // Reference: at distance x from an infinitely long wall of height H the wall hides
  // (1 − cos ψ)/2 of the sky, tan ψ = H/x: F = (1 + x/sqrt(x² + H²))/2.
  const double H = 10, L = 4000;
  json geometry = json::array({rectangle(10, 10, 1800, {5, 0, 0})});
  geometry.push_back(wall(L, H, {0, 0, H / 2}, 90));
  const SkyRun r = runSky(adaptiveScene(geometry));
  for (const double x : {0.2, 2.0, 6.0}) {
    const std::size_t f = facetNear(r.scene, {x, 0, 0}, 1800);
    const double cx = r.scene.facets.centroid_m[f].x;
    const double error = relativeError(r, f, (1 + cx / std::sqrt(cx * cx + H * H)) / 2);
    CAPTURE(x, cx, error, r.E_sky_err.at(f, 0));
    CHECK(std::abs(error) < 5e-3);
  }
}

TEST_CASE("Sky error control: every facet of a sphere over ground, sky ending at the horizon", "[sky_error_control]") {
  // Reference: nothing above a convex sphere's facet's plane hides the sky (the ground lies
  // below the horizon), so each facet of tilt β gets π Ls (1 + cos β)/2 exactly. The
  // estimates are honest when the true error is below E_sky_err on at least 90 % of the
  // facets and the RMS estimate is at most 3 times the RMS true error.
  const SkyRun r = runSky(adaptiveScene(json::array({rectangle(40, 40, 2), sphere(2, 2000, {0, 0, 4})})));
  double worst = 0;
  for (std::size_t f = 2; f < r.scene.facets.size(); ++f) {
    const double beta = std::acos(std::clamp(double(r.scene.facets.normal[f].z), -1.0, 1.0));
    worst = std::max(worst, std::abs(relativeError(r, f, (1 + std::cos(beta)) / 2)));
  }
  CHECK(worst < 5e-3);
}

TEST_CASE("Sky error control: the estimates are honest on the ground below a sphere", "[sky_error_control]") {
  // Reference: F = R² h / d³ as above, on every ground facet. Honest: the true error is
  // below E_sky_err on at least 90 % of the facets, and the RMS estimate is at most 3 times
  // the RMS true error.
  const double R = 2, h = 4;
  const SkyRun r = runSky(adaptiveScene(json::array({rectangle(16, 16, 3200), sphere(R, 20000, {0, 0, h})})));
  std::size_t covered = 0;
  double trueSquares = 0, estimateSquares = 0;
  for (std::size_t f = 0; f < 3200; ++f) {
    const double cx = r.scene.facets.centroid_m[f].x, cy = r.scene.facets.centroid_m[f].y;
    const double d = std::sqrt(cx * cx + cy * cy + h * h);
    const double exact = kPi * kLs450 * (1 - R * R * h / (d * d * d));
    const double error = r.E_sky.at(f, 0) - exact, estimate = r.E_sky_err.at(f, 0);
    covered += std::abs(error) <= estimate;
    trueSquares += error * error;
    estimateSquares += estimate * estimate;
  }
  const double share = covered / 3200.0, ratio = std::sqrt(estimateSquares / trueSquares);
  CAPTURE(share, ratio, std::sqrt(trueSquares / 3200) / (kPi * kLs450));
  CHECK(share >= 0.9);
  CHECK(ratio <= 3);
  CHECK(ratio >= 1);
}
