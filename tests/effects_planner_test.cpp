// The effects planner (simulate/effects_planner.h): effects it skips are skipped where
// nothing can change (bit-identical to tracing them), turned on where geometry calls for
// them, and where it skips by a bound, forcing the effect on changes the results by less
// than the bound it reported.
#include "core/units.h"
#include "scene_fixtures.h"
#include "simulate/effects_planner.h"
#include "simulate/simulation.h"
#include "trace/occluder_bounds.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

struct Run {
  Scene scene;
  IrradianceResult result;

  const StageStats* stage(const std::string& prefix) const {
    for (const StageStats& s : result.stages) {
      if (s.name.rfind(prefix, 0) == 0) return &s;
    }
    return nullptr;
  }
  std::uint64_t rays(const std::string& prefix) const { return stage(prefix) ? stage(prefix)->rays : 0; }
  const json& effect(const std::string& name) const {
    for (const json& e : result.effects) {
      if (e["effect"] == name) return e;
    }
    FAIL("no effect " << name << " in the report");
    return result.effects;
  }
};

Run run(json document) {
  Run r;
  r.scene = makeScene(document);
  const RayTracer tracer(r.scene.mesh, r.scene.facets);
  r.result = plenoscene::computeIrradiance(r.scene, tracer, false);
  return r;
}

// Every effect in `mode`; further bounces too unless the scene fixes the bounce count.
json withEffects(json document, const std::string& mode) {
  for (const char* effect : {"shadows", "sky_view", "background", "sky_via_background"}) {
    document["effects"][effect] = mode;
  }
  if (!document["accuracy"]["background"].contains("bounces")) document["effects"]["further_bounces"] = mode;
  return document;
}

json gathering(json document, int rays) {
  document["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", rays}};
  return document;
}

// Largest |a − b| and largest |a − b| / b over facets and channels, less the float rounding
// of the sums that make E_in (two ulps of the larger value): what the computation changed.
std::pair<double, double> difference(const SpectralField& a, const SpectralField& b) {
  double absolute = 0, relative = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double rounding = 0x1p-22 * std::max(std::abs(a.values[i]), std::abs(b.values[i]));
    const double d = std::max(0.0, std::abs(double(a.values[i]) - b.values[i]) - rounding);
    absolute = std::max(absolute, d);
    if (b.values[i] > 0) relative = std::max(relative, d / b.values[i]);
  }
  return {absolute, relative};
}

// Runs `document` with `effect` forced on and checks that E_in moves, and by no more than the
// cost bound that `skipped` (the run of `document` that skipped the effect) reported.
void checkForcingOnStaysWithinBound(const json& document, const Run& skipped, const std::string& effect) {
  const json& e = skipped.effect(effect);
  json on = document;
  on["effects"][effect] = "on";
  const Run forced = run(on);
  const auto [absolute, relative] = difference(forced.result.E_in, skipped.result.E_in);
  CAPTURE(effect, e.dump(), absolute, relative);
  CHECK(absolute > 0);
  CHECK(absolute <= e["cost_bound"]["W_m-2_nm-1"].get<double>());
  CHECK(relative <= e["cost_bound"]["relative"].get<double>());
}

json occluderScene() {
  // Ground 10 × 10 m of 800 facets (0.5 m cells), a sphere of radius 1 m centred 5 m up;
  // three bounces, so that runs with different effects bounce alike. One shadow ray per
  // facet (the centroid's), which the ray counts below hold.
  json d = gathering(baseScene(), 64);
  d["accuracy"]["background"]["bounces"] = 3;
  d["accuracy"]["shadow_edges"] = "centroid";
  d["geometry"] = {rectangle(10, 10, 800), sphere(1, 200, {0, 0, 5})};
  return d;
}

}  // namespace

TEST_CASE("Planner: a flat open ground traces no ray and equals every effect forced on", "[effects_planner]") {
  json d = gathering(baseScene(), 64);
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 40}};
  d["geometry"] = json::array({rectangle(10, 10, 800)});
  d["accuracy"]["shadow_edges"] = "centroid";  // one shadow ray per facet, as counted below
  const Run automatic = run(d), forced = run(withEffects(d, "on"));
  // Reference for the rays: nothing lies above a plane's facets, so no ray can meet anything.
  CHECK(automatic.rays("direct") == 0);
  CHECK(automatic.rays("sky") == 0);
  CHECK(automatic.stage("background transport") == nullptr);
  CHECK(forced.rays("direct") == 800);
  CHECK(forced.rays("sky") == 800u * 180u);
  CHECK(forced.rays("background transport") == 800u * 64u);
  CHECK(automatic.effect("background")["decision"] == "skipped");
  // Reference for the values: tracing every ray (forced on) finds none occluded, so the
  // results are bit-identical; and both equal the closed form τd E0 cos θs + π Ls.
  CHECK(automatic.result.E_dir.values == forced.result.E_dir.values);
  CHECK(automatic.result.E_sky.values == forced.result.E_sky.values);
  CHECK(automatic.result.E_in.values == forced.result.E_in.values);
  CHECK(automatic.result.skyVisibility.bits == forced.result.skyVisibility.bits);
  for (std::size_t c = 0; c < 2; ++c) {
    const double wavelength = c == 0 ? 450 : 650;
    const double expected = linear(kAtmosphere.tau_400, kAtmosphere.tau_700, wavelength) *
                                linear(kAtmosphere.E0_400, kAtmosphere.E0_700, wavelength) * std::cos(kPi / 6) +
                            kPi * linear(kAtmosphere.Ls_400, kAtmosphere.Ls_700, wavelength);
    CHECK(automatic.result.E_in.at(0, c) == Approx(expected).epsilon(1e-6));
  }
}

TEST_CASE("Planner: the exact estimator on a flat ground is skipped and gives what tracing gives",
          "[effects_planner]") {
  json d = baseScene();
  d["accuracy"]["background"] = {{"estimator", "exact"}};
  d["geometry"] = json::array({rectangle(4, 4, 200)});
  const Run automatic = run(d), forced = run(withEffects(d, "on"));
  // Reference: coplanar facets exchange nothing (the pair sum culls every pair): E_bkg = 0.
  CHECK(automatic.stage("background transport") == nullptr);
  REQUIRE(forced.stage("background transport") != nullptr);
  CHECK(automatic.result.E_in.values == forced.result.E_in.values);
}

TEST_CASE("Planner: an occluder turns shadow, sky-view and gathering rays on only where needed", "[effects_planner]") {
  const json d = occluderScene();
  const Run automatic = run(d), forced = run(withEffects(d, "on"));
  // Shadow rays. Reference: with the sun at the zenith only ground facets whose centroid lies
  // under the sphere's bounding box, |x|, |y| <= 1 m (4 × 4 cells of two facets), can be
  // shadowed; sphere facets see only the ground above their planes, which no upward ray meets.
  // The planner tests the sun ray against the boxes of the sphere's facets, tighter than
  // the sphere's box: it traces at most those 32 rays and at least every shadowed facet's
  // (those tracing every ray finds in shadow).
  std::size_t shadowed = 0;
  for (std::size_t f = 0; f < 800; ++f) shadowed += forced.result.E_dir.at(f, 0) == 0;
  CHECK(shadowed > 0);  // the sphere's shadow: a disc of 1 m radius
  CHECK(automatic.rays("direct") >= shadowed);
  CHECK(automatic.rays("direct") <= 32);
  CHECK(automatic.effect("shadows")["facets_traced"] == automatic.rays("direct"));
  // The report's shadow counts in every mode. Reference: the facets facing the sun (the
  // zenith: normal z > 0), counted here; each traced facet is one ray.
  std::uint64_t facing = 0;
  for (std::size_t f = 0; f < forced.scene.facets.size(); ++f) {
    facing += forced.scene.facets.valid[f] && forced.scene.facets.normal[f].z > 0;
  }
  CHECK(automatic.effect("shadows")["facets_traced"].get<std::uint64_t>() +
            automatic.effect("shadows")["facets_skipped"].get<std::uint64_t>() ==
        facing);
  CHECK(forced.effect("shadows")["facets_traced"] == facing);
  CHECK(forced.effect("shadows")["facets_skipped"] == 0);
  CHECK(forced.rays("direct") == facing);
  json shadowsOff = d;
  shadowsOff["effects"]["shadows"] = "off";
  const Run off = run(shadowsOff);
  CHECK(off.effect("shadows")["facets_traced"] == 0);
  CHECK(off.effect("shadows")["rays_skipped"] == facing);
  CHECK(off.rays("direct") == 0);
  // Bit-identical to tracing every ray: the rays left out could not be blocked.
  CHECK(automatic.result.E_dir.values == forced.result.E_dir.values);
  CHECK(automatic.result.skyVisibility.bits == forced.result.skyVisibility.bits);
  CHECK(automatic.result.E_sky.values == forced.result.E_sky.values);
  // Sky-view rays: only those toward the sphere's box. Reference: the box [-1, 1]² × [4, 6]
  // subtends at most 2π(1 − cos 19.5°) = 0.36 sr from the ground (half-diagonal √3 at
  // distance ≥ 5 m through its centre), under 6 % of the hemisphere; Gauss nodes crowd
  // toward the zenith a little, so fewer than a quarter of the rays may be traced.
  CHECK(automatic.rays("sky") > 0);
  CHECK(automatic.rays("sky") < forced.rays("sky") / 4);
  CHECK(automatic.rays("background transport") < forced.rays("background transport") / 4);
  // The same transport (rays that miss every box reach no facet), hence the same E_bkg
  // up to the order of float sums over equal entries.
  const auto [absolute, relative] = difference(automatic.result.background.E_bkg, forced.result.background.E_bkg);
  CAPTURE(absolute, relative);
  CHECK(automatic.result.background.matrixEntries == forced.result.background.matrixEntries);
  CHECK(relative < 1e-6);
}

TEST_CASE("Planner: facets with nothing above their plane are found as a brute-force search finds them",
          "[effects_planner]") {
  // Reference: for each facet, every vertex of every other facet tested against its plane
  // (O(N²)); a facet is open when no vertex lies more than 1e-4 m above. The planner's own
  // margin (a quarter of the ray-origin offset, about 1e-6 m here) is smaller, and no vertex
  // of this scene lies between the two margins (the sphere is convex, the ground flat).
  const Scene s = makeScene(occluderScene());
  const OccluderBounds bounds(s.mesh, s.facets);
  std::size_t open = 0;
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    const Vec3f c = s.facets.centroid_m[f], n = s.facets.normal[f];
    bool above = false;
    for (const Vec3f& v : s.mesh.vertices_m) above = above || ((v - c) ^ n) > 1e-4;
    open += !above;
    CAPTURE(f);
    CHECK(bounds.above(f).empty() == !above);
  }
  CHECK(open > 0);
  CHECK(EffectsPlanner(s).openFacets() == open);
  // Those facets trace no sky-view ray: the sky stage skips at least them.
  const Run automatic = run(occluderScene());
  CHECK(automatic.effect("sky_view")["facets_skipped"].get<std::size_t>() >= open);
}

TEST_CASE("Planner: forcing shadows or sky view off costs less than the bound it reports", "[effects_planner]") {
  json d = occluderScene();
  const Run reference = run(withEffects(d, "on"));
  for (const char* effect : {"shadows", "sky_view"}) {
    json off = d;
    off["effects"][effect] = "off";
    const Run r = run(off);
    const json& bound = r.effect(effect)["cost_bound"];
    const auto [absolute, relative] = difference(r.result.E_in, reference.result.E_in);
    CAPTURE(effect, absolute, relative, bound.dump());
    CHECK(absolute > 0);  // the sphere does shadow the ground and hide some sky
    CHECK(absolute <= bound["W_m-2_nm-1"].get<double>() * (1 + 1e-6));
    // The bound's relative part is against the E_in of the run that skipped the effect.
    const auto [ignored, relativeToSkipped] = difference(reference.result.E_in, r.result.E_in);
    CHECK(relativeToSkipped <= bound["relative"].get<double>() * (1 + 1e-6));
    CHECK(r.rays(std::string(effect) == "shadows" ? "direct" : "sky") == 0);
  }
}

TEST_CASE("Planner: on the default scene, forcing each skipped effect on stays within the reported bound",
          "[effects_planner]") {
  // The default scene (assets/scenes/sphere-over-ground) at a tenth of its facets.
  json d = json::parse(std::ifstream(PLENOSCENE_ASSETS "/scenes/sphere-over-ground/scene.json"));
  d["geometry"][0]["facets"] = 2000;
  d["geometry"][1]["triangles"] = 600;
  d["accuracy"]["background"] = {{"rays", 64}};
  d["output"] = {{"previews", {{"enabled", false}}}};
  const Run automatic = run(d);
  int skipped = 0;
  for (const char* effect : {"shadows", "sky_view", "background", "sky_via_background", "further_bounces"}) {
    const json& e = automatic.effect(effect);
    if (e["decision"] == "computed") continue;
    ++skipped;
    json on = d;
    on["effects"][effect] = "on";
    const Run forced = run(on);
    const double bound = e["cost_bound"]["W_m-2_nm-1"].get<double>();
    const double relativeBound = e["cost_bound"]["relative"].get<double>();
    const auto [absolute, relative] = difference(forced.result.E_in, automatic.result.E_in);
    CAPTURE(effect, e.dump(), absolute, relative);
    if (bound == 0) {
      // Skipped only where the argument is exact: bit-identical, up to the order of float
      // sums in the bounces where the transport has the same entries.
      CHECK(relative <= (std::string(effect) == "background" ? 1e-6 : 0.0));
    } else {
      CHECK(absolute <= bound);
      CHECK(relative <= relativeBound);
    }
  }
  // Reference for what is skipped: shadows (the sun at the zenith: only ground under the
  // sphere's box), sky view (only rays toward the box) and gathering rays are skipped in
  // part, and the bounces after the last one done.
  CHECK(skipped == 4);
}

TEST_CASE("Planner: sky via background and the whole background are skipped by their bounds, which hold",
          "[effects_planner]") {
  // A dark ground (ρ = 0.01) and, 2 m above it, a small dark plate (ρ = 0.02) tilted 30°
  // toward the sun: what the background adds is small against each facet's own light.
  json d = gathering(baseScene(), 256);
  d["materials"] = {{"grey", {{"reflectance", 0.01}}}, {"plate", {{"reflectance", 0.02}}}};
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 90}};
  json plate = rectangle(1, 1, 8, {0, 0, 2}, {-30, 0, 0});
  plate["material"] = "plate";
  d["geometry"] = {rectangle(8, 8, 512), plate};
  SECTION("sky via background") {
    d["effects"]["tolerance"] = 1e-2;
    d["accuracy"]["background"]["bounces"] = 3;  // the same bounces in both runs
    d["effects"]["background"] = "on";
    const Run automatic = run(d);
    const json& e = automatic.effect("sky_via_background");
    REQUIRE(e["decision"] == "skipped");
    CHECK(e["cost_bound"]["relative"].get<double>() < 1e-2);
    // Reference: the same transport with the sky part propagated.
    checkForcingOnStaysWithinBound(d, automatic, "sky_via_background");
  }
  SECTION("the whole background") {
    d["effects"]["tolerance"] = 0.05;
    const Run automatic = run(d);
    const json& e = automatic.effect("background");
    CAPTURE(e.dump());
    REQUIRE(e["decision"] == "skipped");
    CHECK(e["cost_bound"]["rigorous"] == true);  // Lambertian materials only
    // Reference: gathering with 256 rays per facet; the bound is on the exact E_bkg, which
    // the estimate matches within a few standard errors (E_bkg_stderr), far below the bound.
    checkForcingOnStaysWithinBound(d, automatic, "background");
  }
}

TEST_CASE("Planner: with area-averaged shadow edges it proves whole facets lit, where the centroid's ray is not enough",
          "[effects_planner]") {
  // Coarse ground (1 m cells) below a sphere of radius 1 m, an oblique sun: the shadow's edge
  // crosses facets whose centroid ray misses the sphere's boxes. Reference: every facet facing
  // the sun averaged (shadows forced on). A facet the planner proves lit must come out the
  // same, and the centroid's test alone would have missed some facets the forced run finds cut.
  json d = baseScene();
  d["accuracy"]["background"] = {{"estimator", "none"}};
  d["sun"] = {{"zenith_deg", 35}, {"azimuth_deg", 60}};
  d["geometry"] = {rectangle(12, 12, 288), sphere(1, 200, {0, 0, 2.5})};
  json shadowsOn = d;
  shadowsOn["effects"]["shadows"] = "on";
  const Run automatic = run(d), forced = run(shadowsOn);
  json centroid = d;
  centroid["accuracy"]["shadow_edges"] = "centroid";
  const Run centroidRun = run(centroid);
  // Every ground facet is horizontal: a lit one gets the largest E_dir.
  float lit = 0;
  for (std::size_t f = 0; f < 288; ++f) lit = std::max(lit, forced.result.E_dir.at(f, 0));
  std::size_t cut = 0, missedByCentroid = 0;
  for (std::size_t f = 0; f < 288; ++f) {
    const float a = automatic.result.E_dir.at(f, 0), b = forced.result.E_dir.at(f, 0);
    CAPTURE(f);
    CHECK(a == Approx(b).epsilon(1e-6));
    const bool isCut = b > 0 && b < lit * (1 - 1e-6);
    cut += isCut;
    missedByCentroid += isCut && centroidRun.result.E_dir.at(f, 0) == lit;
  }
  CHECK(cut > 0);
  CHECK(missedByCentroid > 0);
  CHECK(automatic.effect("shadows")["facets_traced"].get<std::uint64_t>() < 288);
  // The report counts the lit fraction's rays, which are all the direct stage traces.
  CHECK(automatic.effect("shadows")["rays_traced"] == automatic.rays("direct"));
  CHECK(automatic.effect("shadows")["rays_traced"].get<std::uint64_t>() >=
        64 * automatic.effect("shadows")["facets_traced"].get<std::uint64_t>());
}
