// An atmosphere typed or imported by the user as tables (e.g. from MODTRAN or
// libRadtran runs): E0(λ), τd(λ) or τd(θs, λ), a sky radiance model (isotropic_sky.h,
// gridded_sky.h) and optionally τu, L_path (path_table.h), all sampled onto the scene's
// spectral grid when the scene is read. Without a path table, τu = 1 and L_path = 0.
//
// The sky above a sensor (sky_share.h) takes a uniform source function along the ray:
// T_below is the table's τu at the sensor's height for the ray's zenith, T_total the
// table's τd at the sun's zenith, both scaled to the ray's zenith by Kasten & Young's
// (1989) air mass (τu from the nearest tabulated zenith when the ray's lies outside the
// table). Without a path table the sensor sees the ground's sky, as surfaces are seen
// with τu = 1.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/path_table.h"

namespace plenoscene {

// τd per channel at tabulated sun zenith angles, linear in between.
struct DirectTransmittanceTable {
  std::vector<double> sunZenith_rad;            // increasing; one entry: no zenith dependence
  std::vector<std::vector<double>> perChannel;  // [zenith][channel]
};

class TableAtmosphere final : public Atmosphere {
 public:
  // `sunZenith_rad`: the scene's sun, for the sky above a sensor.
  TableAtmosphere(std::string source, std::vector<double> E0, DirectTransmittanceTable tau_d,
                  std::unique_ptr<SkyRadiance> sky, std::unique_ptr<PathTable> path, double sunZenith_rad);

  const std::vector<double>& extraterrestrialIrradiance() const override { return E0_; }
  std::vector<double> directTransmittance(double sunZenith_rad) const override;
  const SkyRadiance& sky() const override { return *sky_; }
  PathTerms path(const Vec3d& surface_world_m, const Vec3d& sensor_world_m) const override;
  // Throws InputError when the path table does not reach the sensor's height.
  std::vector<double> skyShareAbove(const Vec3d& sensor_world_m, const Vec3d& towardSky_world) const override;
  std::string description() const override;

 private:
  std::string source_;
  std::vector<double> E0_;
  DirectTransmittanceTable tau_d_;
  std::unique_ptr<SkyRadiance> sky_;
  std::unique_ptr<PathTable> path_;
  double sunZenith_rad_;
};

}  // namespace plenoscene
