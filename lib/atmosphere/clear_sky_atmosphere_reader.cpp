#include "atmosphere/clear_sky_atmosphere_reader.h"

#include "core/error.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace plenoscene {
namespace {

struct Profile {
  double water_cm, ozone_du;
};

// Columns of the AFGL model atmospheres (Anderson et al. 1986, AFGL-TR-86-0110), as listed
// with MODTRAN and libRadtran's afgl*.dat files (rounded; see docs/atmosphere.md).
const std::map<std::string, Profile>& profiles() {
  static const std::map<std::string, Profile> p{
      {"us_standard_1976", {1.42, 344}},    {"tropical", {4.12, 277}},         {"mid_latitude_summer", {2.93, 332}},
      {"mid_latitude_winter", {0.85, 377}}, {"subarctic_summer", {2.09, 345}}, {"subarctic_winter", {0.42, 377}}};
  return p;
}

}  // namespace

std::unique_ptr<ClearSkyAtmosphere> readClearSkyAtmosphere(const JsonReader& a, const SpectralGrid& grid,
                                                           const Sun& sun) {
  ClearSkyParameters p;
  a.string("model");
  p.solarSpectrum = a.string("solar_spectrum", "gueymard2004");
  if (p.solarSpectrum != "gueymard2004" && p.solarSpectrum != "astm_g173") {
    a.fail("solar_spectrum", "\"gueymard2004\" or \"astm_g173\"");
  }
  p.dayOfYear = static_cast<int>(a.integer("day_of_year", 0, 366, sun.dayOfYear));
  p.latitude_deg = a.numberInRange("latitude_deg", -90, 90, sun.hasLocation ? sun.latitude_deg : 45.0);
  p.co2_ppm = a.numberInRange("co2_ppm", 0, 1e5, 400);

  VerticalProfiles& v = p.profiles;
  v.surfaceAltitude_m = a.numberInRange("surface_altitude_m", -500, 9000, 0);
  v.airScaleHeight_m = a.numberInRange("air_scale_height_m", 1000, 20000, 8000);
  v.waterScaleHeight_m = a.numberInRange("water_vapour_scale_height_m", 100, 10000, 2000);
  v.ozonePeakAltitude_m = a.numberInRange("ozone_peak_altitude_m", 0, 60000, 22000);
  v.ozoneLayerWidth_m = a.numberInRange("ozone_layer_width_m", 500, 30000, 5000);
  p.surfacePressure_hPa =
      a.numberInRange("surface_pressure_hpa", 100, 1100, 1013.25 * std::exp(-v.surfaceAltitude_m / v.airScaleHeight_m));
  p.column.pressureRatio = p.surfacePressure_hPa / 1013.25;

  p.profile = a.string("profile", "us_standard_1976");
  const auto profile = profiles().find(p.profile);
  if (profile == profiles().end()) {
    std::string names;
    for (const auto& [name, values] : profiles()) names += (names.empty() ? "\"" : ", \"") + name + "\"";
    a.fail("profile", "one of " + names);
  }
  p.column.water_cm = a.numberInRange("water_vapour_cm", 0, 15, profile->second.water_cm);
  p.column.ozone_atm_cm = a.numberInRange("ozone_du", 0, 1000, profile->second.ozone_du) / 1000;
  p.column.groundAlbedo = a.numberInRange("ground_albedo", 0, 1, 0.2);

  if (a.has("aerosol")) {
    const JsonReader ae = a.object("aerosol");
    p.aerosolType = ae.string("type", "rural");
    if (p.aerosolType != "rural" && p.aerosolType != "none") ae.fail("type", "\"rural\" or \"none\"");
    p.alpha = ae.numberInRange("alpha", -1, 4, 1.14);
    p.ssa400 = ae.numberInRange("single_scattering_albedo_400nm", 0, 1, 0.945);
    p.column.asymmetry = ae.numberInRange("asymmetry", -0.95, 0.95, 0.65);
    v.aerosolScaleHeight_m = ae.numberInRange("scale_height_m", 100, 20000, 1500);
    const int given = int(ae.has("tau500")) + int(ae.has("beta")) + int(ae.has("visibility_km"));
    if (given > 1) ae.fail("tau500", "only one of tau500, beta, visibility_km");
    if (p.aerosolType == "none") {
      if (given > 0) ae.fail("type", "no tau500, beta or visibility_km with \"none\"");
      p.tau500 = 0;
      p.aerosolSource = "no aerosol";
    } else if (ae.has("tau500")) {
      p.tau500 = ae.numberInRange("tau500", 0, 10);
      p.aerosolSource = "tau500 given";
    } else if (ae.has("beta")) {
      // Ångström: τ(λ) = β λ^−α, λ in µm.
      p.tau500 = ae.numberInRange("beta", 0, 10) * std::pow(0.5, -p.alpha);
      p.aerosolSource = fmt::format("Angstrom beta = {:.4g}", ae.number("beta"));
    } else if (ae.has("visibility_km")) {
      // Koschmieder: extinction at 550 nm = 3.912 / V, less Rayleigh at the surface,
      // integrated over the aerosol's exponential profile.
      const double V = ae.numberInRange("visibility_km", 0.5, 1000);
      const double rayleigh_per_km =
          clearsky::rayleighOpticalDepth(550, p.surfacePressure_hPa, p.latitude_deg, p.co2_ppm) /
          (v.airScaleHeight_m * 1e-3);
      const double aerosol_per_km = 3.912 / V - rayleigh_per_km;
      if (aerosol_per_km <= 0) ae.fail("visibility_km", "a visibility below the Rayleigh limit (about 330 km)");
      p.tau500 = aerosol_per_km * v.aerosolScaleHeight_m * 1e-3 * std::pow(0.5 / 0.55, -p.alpha);
      p.aerosolSource = fmt::format("visibility {:.4g} km (Koschmieder)", V);
    }
    ae.finish();
  }

  if (a.has("sky")) {
    const JsonReader s = a.object("sky");
    const std::string model = s.string("model", "cie");
    if (model != "cie") s.fail("model", "\"cie\"");
    p.cieType = static_cast<int>(s.integer("type", 1, 15, 12));
    p.skyZenithStep_deg = s.numberInRange("zenith_step_deg", 0.1, 30, 2.5);
    p.skyAzimuthStep_deg = s.numberInRange("azimuth_step_deg", 0.1, 90, 5);
    s.finish();
  }
  a.finish();
  try {
    return std::make_unique<ClearSkyAtmosphere>(p, grid, sun);
  } catch (const InputError& e) {
    throw InputError(a.whereSelf() + ": " + e.what());
  }
}

std::shared_ptr<const Atmosphere> readClearSkyAtmosphereModel(const JsonReader& a, const SpectralGrid& grid,
                                                              const Sun& sun, const FileSource&) {
  return readClearSkyAtmosphere(a, grid, sun);
}

}  // namespace plenoscene
