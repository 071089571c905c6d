// The outgoing radiance of formula (13) against analytic references: a Lambertian facet
// sends ρ·E_in/π in every direction; a facet with the reciprocal BRF ρ = a + b·μi·μo under
// an isotropic sky sends L·(a + 2b·μo/3) and, from the sun, (a + b·μs·μo)·E_dir/π.
#include "radiance/outgoing_radiance.h"
#include "simulated_scene.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// ρ(i, o) = a + b·cos θi·cos θo: reciprocal, and its hemispherical integrals are polynomials.
class LinearCosineBrf final : public ReflectanceModel {
 public:
  LinearCosineBrf(double a, double b, std::size_t channels) : a_(a), b_(b), channels_(channels) {}
  std::string name() const override { return "test: a + b mu_i mu_o"; }
  std::size_t channels() const override { return channels_; }
  double brf(const Vec3d& i, const Vec3d& o, std::size_t) const override {
    return i.z > 0 && o.z > 0 ? a_ + b_ * i.z * o.z : 0.0;
  }
  double largestAlbedo(std::size_t) const override { return a_ + b_ * 2.0 / 3.0; }  // at normal incidence
  void radianceFromDirectional(const float* E, const Vec3d& i, const Vec3d& o, float* L) const override {
    for (std::size_t c = 0; c < channels_; ++c) L[c] = static_cast<float>(brf(i, o, c) * E[c] / M_PI);
  }
  void radianceFromDiffuse(const float* E, const Vec3d& o, float* L) const override {
    // (1/π)·∫(a + b μ μo) μ dω/π · E = (a + 2b·μo/3)·E/π
    for (std::size_t c = 0; c < channels_; ++c) L[c] = static_cast<float>((a_ + 2 * b_ * o.z / 3) * E[c] / M_PI);
  }

 private:
  double a_, b_;
  std::size_t channels_;
};

const std::vector<Vec3d> kViews{directionFromAngles(0, 0), directionFromAngles(M_PI / 6, 2 * M_PI / 3),
                                directionFromAngles(M_PI / 3, 4 * M_PI / 3)};

}  // namespace

TEST_CASE("Lambertian facets send rho E_in / pi toward every direction, by the shortcut and term by term",
          "[radiance]") {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 45}};
  d["geometry"] = {rectangle(10, 10, 200), sphere(2, 200, {0, 0, 4})};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 256}, {"bounces", 3}};
  const auto s = simulate(d);
  const OutgoingRadiance radiance(s->scene, s->quadrature, s->visibility, s->E_dir, s->E_sky, s->background);
  const std::size_t channels = s->scene.grid.size();
  std::vector<float> shortcut(kViews.size() * channels), termByTerm(kViews.size() * channels);
  const double rho = 0.5;
  for (std::size_t f = 0; f < s->scene.facets.size(); ++f) {
    radiance.toward(f, kViews, shortcut.data(), true);
    radiance.toward(f, kViews, termByTerm.data(), false);
    const Vec3f n = s->scene.facets.normal[f];
    for (std::size_t v = 0; v < kViews.size(); ++v) {
      const bool seen = (Vec3d(n.x, n.y, n.z) ^ kViews[v]) > 0;
      for (std::size_t c = 0; c < channels; ++c) {
        const double E_in = s->E_dir.at(f, c) + s->E_sky.at(f, c) + s->background.E_bkg.at(f, c);
        const double expected = seen ? rho * E_in / M_PI : 0.0;
        CHECK(shortcut[v * channels + c] == Approx(expected).epsilon(1e-6).margin(1e-9));
        // Term by term, the background term takes the sources' converged radiance, which holds
        // one bounce more than E_bkg: the difference is below the reported residual bound.
        CHECK(std::abs(termByTerm[v * channels + c] - expected) <=
              1e-5 * expected + rho / M_PI * s->background.residualBound + 1e-9);
      }
    }
  }
}

TEST_CASE("a directional BRF under an isotropic sky and the sun follows the analytic integrals", "[radiance]") {
  // One open horizontal facet: no background, full sky. Sky: Lo = Ls·(a + 2b·μo/3);
  // sun: (a + b·μs·μo)·E_dir/π, μs = cos 30°.
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 0}};
  d["geometry"] = json::array({rectangle(1, 1, 2)});
  d["accuracy"]["sky"] = {{"rule", "gauss"}, {"zenith_samples", 16}, {"azimuth_samples", 8}};
  auto s = simulate(d);
  const double a = 0.2, b = 0.3;
  s->scene.materials[0].reflectance = std::make_shared<LinearCosineBrf>(a, b, s->scene.grid.size());
  const OutgoingRadiance radiance(s->scene, s->quadrature, s->visibility, s->E_dir, s->E_sky, s->background);
  std::vector<float> L(kViews.size() * s->scene.grid.size());
  radiance.toward(0, kViews, L.data());
  const double mu_s = std::cos(M_PI / 6);
  for (std::size_t v = 0; v < kViews.size(); ++v) {
    const double mu_o = kViews[v].z;
    for (std::size_t c = 0; c < s->scene.grid.size(); ++c) {
      const double Ls = s->E_sky.at(0, c) / M_PI;  // an open facet under an isotropic sky: E_sky = π·Ls
      const double expected = Ls * (a + 2 * b * mu_o / 3) + (a + b * mu_s * mu_o) * s->E_dir.at(0, c) / M_PI;
      CHECK(L[v * s->scene.grid.size() + c] == Approx(expected).epsilon(1e-5));
    }
  }
  // The three directions of the paper differ for this BRF, as they must not for a Lambertian one.
  CHECK(L[0] != Approx(L[s->scene.grid.size()]).epsilon(1e-3));
}

TEST_CASE("the paper's three view directions differ over a grass ground and not over a Lambertian one", "[radiance]") {
  // Sphere over ground, coarse. With the RPV grass set (Rahman et al. 1993, k < 1, backward
  // scattering) the ground's Lo toward (0°, 0°), (30°, 120°), (60°, 240°) must differ by more
  // than rounding; with a Lambertian ground (ρ·E_in/π, direction-free) it must not.
  for (const bool grass : {true, false}) {
    json d = baseScene();
    d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 0}};
    d["materials"]["grass"] =
        grass ? json{{"model", "rpv"}, {"rho0", 0.183}, {"k", 0.780}, {"theta", -0.1}} : json{{"reflectance", 0.3}};
    json ground = rectangle(10, 10, 200);
    ground["material"] = "grass";
    d["geometry"] = {ground, sphere(2, 200, {0, 0, 4})};
    d["accuracy"]["background"] = {{"rays", 64}, {"bounces", 1}};
    const auto s = simulate(d);
    const OutgoingRadiance radiance(s->scene, s->quadrature, s->visibility, s->E_dir, s->E_sky, s->background);
    const std::size_t channels = s->scene.grid.size();
    std::vector<float> L(kViews.size() * channels);
    double largestSpread = 0;
    for (std::size_t f = 0; f < 200; ++f) {  // the ground facets
      radiance.toward(f, kViews, L.data());
      for (std::size_t c = 0; c < channels; ++c) {
        const double lo = std::min({L[c], L[channels + c], L[2 * channels + c]});
        const double hi = std::max({L[c], L[channels + c], L[2 * channels + c]});
        if (hi > 0) largestSpread = std::max(largestSpread, (hi - lo) / hi);
      }
    }
    INFO((grass ? "grass" : "Lambertian") << ": largest relative spread over the three directions " << largestSpread);
    if (grass) CHECK(largestSpread > 0.05);
    if (!grass) CHECK(largestSpread < 1e-6);
  }
}

TEST_CASE("Lo of a directional BRF equals formula (13) summed node by node under an anisotropic, partly hidden sky",
          "[radiance]") {
  // Reference: the first two terms of (13) written out — ρ(ω_s, ω_o)/π·E_dir plus
  // Σ_k V_k w_k Ls(ω_k) ρ(ω_k, ω_o)/π over the sky quadrature — for RPV grass facets partly
  // under a sphere (V_k = 0 for some nodes), the built-in clear sky with its CIE sky, and no
  // background. toward() takes the frame's open-sky term less the nodes a facet does not see.
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 35}, {"azimuth_deg", 300}};
  d["materials"] = {{"grass", {{"model", "rpv"}, {"rho0", 0.183}, {"k", 0.780}, {"theta", -0.1}}},
                    {"grey", {{"reflectance", 0.5}}}};
  d["atmosphere"] = {{"model", "clear_sky"},    {"profile", "mid_latitude_summer"},
                     {"day_of_year", 172},      {"latitude_deg", 45},
                     {"surface_altitude_m", 0}, {"aerosol", {{"type", "rural"}, {"tau500", 0.084}, {"alpha", 1.14}}},
                     {"ground_albedo", 0.2},    {"sky", {{"model", "cie"}, {"type", 12}}}};
  d["accuracy"]["background"] = {{"estimator", "none"}};
  json ground = rectangle(3, 3, 72);
  ground["material"] = "grass";
  d["geometry"] = {ground, sphere(0.6, 200, {0.2, -0.1, 1.0})};
  const auto s = simulate(d);
  const std::size_t C = s->scene.grid.size(), K = s->quadrature.size();
  const std::vector<Vec3d> views{directionFromAngles(0, 0), directionFromAngles(0.4, 2.0),
                                 directionFromAngles(1.1, 5.0)};
  const ReflectanceModel& grass = *s->scene.materials[s->scene.facets.material[0]].reflectance;
  std::vector<float> L(views.size() * C);
  std::size_t partlyHidden = 0;
  for (std::size_t f = 0; f < 72; ++f) {
    const Vec3f nf = s->scene.facets.normal[f];
    const LocalFrame frame = LocalFrame::fromNormal(Vec3d(nf.x, nf.y, nf.z));
    std::size_t seen = 0;
    for (std::size_t k = 0; k < K; ++k) seen += s->visibility.visible(f, k);
    if (seen < K) ++partlyHidden;
    s->radiance->toward(f, views, L.data());
    for (std::size_t v = 0; v < views.size(); ++v) {
      const Vec3d out = frame.localFromWorld(views[v]);
      for (std::size_t c = 0; c < C; ++c) {
        double expected = grass.brf(frame.localFromWorld(s->scene.sun.towardSun()), out, c) / M_PI * s->E_dir.at(f, c);
        for (std::size_t k = 0; k < K; ++k) {
          if (!s->visibility.visible(f, k)) continue;
          const Vec3d in = s->quadrature.localDirections[k];
          expected += s->quadrature.weights[k] * s->scene.atmosphere->sky().radiance(frame.worldFromLocal(in))[c] *
                      grass.brf(in, out, c) / M_PI;
        }
        CHECK(L[v * C + c] == Approx(expected).epsilon(1e-5));
      }
    }
  }
  CHECK(partlyHidden >= 5);
}
