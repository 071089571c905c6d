// Small scenes for the tests, built as JSON documents the way a user writes them, and a
// helper that runs the direct and sky stages on one. Not a test file itself (the glob
// picks up *_test.cpp only).
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "irradiance/direct_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "irradiance/sky_quadrature.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace plenoscene::test {

using nlohmann::json;

// Table atmosphere tabulated at 400 and 700 nm, linear in between (so the values at the
// scene's wavelengths follow from linear interpolation, see linear() below).
struct AtmosphereValues {
  double E0_400 = 1.2, E0_700 = 1.8;    // W m-2 nm-1
  double tau_400 = 0.5, tau_700 = 0.8;  // direct transmittance
  double Ls_400 = 0.09, Ls_700 = 0.03;  // W m-2 sr-1 nm-1
};
inline const AtmosphereValues kAtmosphere{};  // what tableAtmosphere() writes by default

inline double linear(double at_400, double at_700, double wavelength_nm) {
  return at_400 + (at_700 - at_400) * (wavelength_nm - 400.0) / 300.0;
}

inline json tableAtmosphere(const AtmosphereValues& v = {}) {
  return json{{"model", "table"},
              {"source", "test values"},
              {"wavelengths_nm", {400, 700}},
              {"E0", {v.E0_400, v.E0_700}},
              {"tau_d", {v.tau_400, v.tau_700}},
              {"sky_radiance", {{"isotropic", {v.Ls_400, v.Ls_700}}}}};
}

// Wavelengths 450 and 650 nm, one grey material, sun at the zenith, Gauss 6 × 30 sky, no
// previews, no geometry yet.
inline json baseScene() {
  return json{{"name", "test"},
              {"wavelengths", {{"list_nm", {450, 650}}}},
              {"materials", {{"grey", {{"reflectance", 0.5}}}}},
              {"sun", {{"zenith_deg", 0}, {"azimuth_deg", 0}}},
              {"atmosphere", tableAtmosphere()},
              {"accuracy", {{"sky", {{"rule", "gauss"}, {"zenith_samples", 6}, {"azimuth_samples", 30}}}}},
              {"output", {{"previews", {{"enabled", false}}}}},
              {"geometry", json::array()}};
}

inline json rectangle(double size_x, double size_y, long facets, const json& centre = {0, 0, 0},
                      const json& rotate = {0, 0, 0}) {
  return json{{"type", "rectangle"}, {"material", "grey"}, {"size_m", {size_x, size_y}},
              {"facets", facets},    {"centre_m", centre}, {"rotate_deg", rotate}};
}

inline json sphere(double radius, long triangles, const json& centre) {
  return json{
      {"type", "sphere"}, {"material", "grey"}, {"radius_m", radius}, {"triangles", triangles}, {"centre_m", centre}};
}

inline json skySampling(const std::string& rule, int zenithSamples, int azimuthSamples) {
  return json{{"sky", {{"rule", rule}, {"zenith_samples", zenithSamples}, {"azimuth_samples", azimuthSamples}}}};
}

inline Scene makeScene(const json& document) { return sceneFromJson(document, "test.json", "."); }

struct Irradiance {
  SpectralField E_dir;
  SpectralField E_sky;
  StageStats directStats;
  StageStats skyStats;
};

inline Irradiance computeIrradiance(const Scene& scene, bool withSky = true) {
  RayTracer tracer(scene.mesh, scene.facets);
  Irradiance r;
  r.E_dir = computeDirectIrradiance(scene, tracer, r.directStats);
  if (withSky) r.E_sky = computeSkyIrradiance(scene, tracer, SkyQuadrature::make(scene.sky), r.skyStats, false);
  return r;
}

// A fresh directory under the system temp directory, removed with the object.
class TempDirectory {
 public:
  TempDirectory() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("plenoscene_test_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace plenoscene::test
