// The built-in clear-sky atmosphere ("model": "clear_sky"; docs/atmosphere.md):
//   E0: Gueymard (2004) or ASTM G173 extraterrestrial spectrum × Spencer's (1971) Earth–Sun
//       factor for the date;
//   τd: SPCTRAL2 (Bird & Riordan 1986) Tr·Ta·Tw·To·Tu with Bodhaine et al. (1999) Rayleigh,
//       Ångström aerosol, Kasten & Young (1989) air mass;
//   Ls: SPCTRAL2's diffuse horizontal irradiance spread over the sky by a CIE standard
//       general sky (gridded, exactly normalised);
//   τu, L_path (14): Beer–Lambert and single scattering (Rayleigh + Henyey–Greenstein) along
//       the straight path through exponential profiles (slant_path.h), the sun attenuated
//       to each scattering point. Multiple scattering is not included in L_path.
//       path() reads the sun-ward attenuation from a table by altitude (sunward_columns.h,
//       built at the first call), on the coarse path rule when every channel's absorption is
//       Beer's law (no water or mixed-gas band), else on the fine one: the band forms
//       T(x) ∝ exp(−c x/(1 + b x)^0.45) are singular at x = −1/b, just beyond the sensor's end
//       of the path, where the graded rule is needed. pathByNestedIntegrals() integrates toward
//       the sun from every node of the fine rule (the reference, and the low-sun case).
//   Ls above a sensor (sky_share.h): Ls at the ground times the share of the single
//       scattering into the ray that comes from above the sensor, S(sensor)/S(ground), each S
//       the path radiance of the ray from the top of the atmosphere down to that point, with
//       the sun's attenuation to each scattering point taken at the point's altitude above
//       the world origin (a ray near the horizon runs hundreds of kilometres, the sun's
//       zenith angle changes by 0.9° per 100 km of it, and the two S share the error). The
//       multiply scattered part of the sky is taken to come from the same altitudes.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/clear_sky_physics.h"
#include "atmosphere/gridded_sky.h"
#include "atmosphere/slant_path.h"
#include "atmosphere/sun.h"
#include "atmosphere/sunward_columns.h"
#include "core/spectral_grid.h"

#include <memory>
#include <mutex>
#include <string>

namespace plenoscene {

struct ClearSkyParameters {
  std::string solarSpectrum = "gueymard2004";  // or "astm_g173"
  int dayOfYear = 0;                           // 0: mean Earth–Sun distance (factor 1)
  double latitude_deg = 45;                    // gravity in Bodhaine's τR
  double co2_ppm = 400;
  double surfacePressure_hPa = 1013.25;
  std::string profile = "us_standard_1976";
  clearsky::ColumnState column;  // water, ozone, pressure ratio, g, ground albedo
  std::string aerosolType = "rural";
  double tau500 = 0.084;  // aerosol optical depth at 500 nm
  double alpha = 1.14;    // Ångström exponent
  double ssa400 = 0.945;  // ω at 400 nm, eq. 3-16 shape
  VerticalProfiles profiles;
  int cieType = 12;
  double skyZenithStep_deg = 2.5, skyAzimuthStep_deg = 5;
  std::string aerosolSource = "tau500 default";  // how τ500 was set, for description()
};

class ClearSkyAtmosphere final : public Atmosphere {
 public:
  // Throws InputError when a channel lies outside 300–4000 nm (SPCTRAL2's tables).
  ClearSkyAtmosphere(const ClearSkyParameters& parameters, const SpectralGrid& grid, const Sun& sun);

  const std::vector<double>& extraterrestrialIrradiance() const override { return E0_; }
  std::vector<double> directTransmittance(double sunZenith_rad) const override;
  const SkyRadiance& sky() const override { return *sky_; }
  PathTerms path(const Vec3d& surface_world_m, const Vec3d& sensor_world_m) const override;
  // The same integrals with a sun-ward column integral at every node of the path's
  // 5 m-graded rule (SlantPath kFineSpacing): path() when the sun is lower than
  // SunwardColumns::kLowestSunZenith_rad, and the reference path() is tested against.
  PathTerms pathByNestedIntegrals(const Vec3d& surface_world_m, const Vec3d& sensor_world_m) const;
  // Whether path() takes the coarse rule (every channel's absorption is Beer's law) rather
  // than the 5 m-graded one of band absorption: the cost of a call, and which rule a test covers.
  bool usesCoarsePathRule() const { return !bandForms_; }
  std::vector<double> skyShareAbove(const Vec3d& sensor_world_m, const Vec3d& towardSky_world) const override;
  std::string description() const override;

  // Diffuse horizontal irradiance for the scene's sun, W m⁻² nm⁻¹ per channel.
  const std::vector<double>& diffuseHorizontal() const { return Ed_; }
  const ClearSkyParameters& parameters() const { return p_; }
  // The state of one wavelength (for tests and reports).
  clearsky::SpectralCoefficients coefficientsAt(double wavelength_nm) const;
  static constexpr double kMinWavelength_nm = 300, kMaxWavelength_nm = 4000;

 private:
  struct SpectralNode {
    double weight;  // of the channel's response, Σ = 1 per channel
    double E0;      // at the date, W m⁻² nm⁻¹
    clearsky::SpectralCoefficients k;
  };
  double gasTransmittance(const clearsky::SpectralCoefficients& k, const Columns& c) const;
  // Where the sun-ward columns of a scattering node are taken: at the node, or at its
  // altitude above the world origin (the sun's zenith angle there, not the node's).
  enum class SunwardAt { Node, NodeAltitude };
  // (14) on the path rule `spacing`; the sun-ward columns from `sunward` where it covers the
  // node (nullptr: everywhere by SlantPath::columns).
  PathTerms integratePath(const Vec3d& surface, const Vec3d& sensor, const PathSpacing& spacing,
                          const SunwardColumns* sunward, SunwardAt sunwardAt = SunwardAt::Node) const;
  const SunwardColumns& sunward() const;
  // The single scattering into the ray from `point` toward `towardSky` that reaches `point`
  // from above it, per channel (0 for a point above the atmosphere).
  std::vector<double> scatteredFromAbove(const Vec3d& point_world_m, const Vec3d& towardSky_world) const;

  ClearSkyParameters p_;
  Sun sun_;
  SlantPath slant_;
  double distanceFactor_;
  std::vector<std::vector<SpectralNode>> nodes_;  // per channel
  std::vector<double> E0_, Ed_;
  bool bandForms_ = false;  // some channel's node sees water or mixed-gas band absorption
  std::unique_ptr<GriddedSky> sky_;
  mutable std::once_flag sunwardBuilt_;
  mutable std::unique_ptr<SunwardColumns> sunward_;
};

}  // namespace plenoscene
