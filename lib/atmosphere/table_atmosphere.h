// An atmosphere typed or imported by the user as tables (e.g. from MODTRAN or
// libRadtran runs): E0(λ), τd(λ) or τd(θs, λ), and a sky radiance model (isotropic_sky.h,
// gridded_sky.h), all sampled onto the scene's spectral grid when the scene is read.
#pragma once

#include "atmosphere/atmosphere.h"

namespace plenoscene {

// τd per channel at tabulated sun zenith angles, linear in between.
struct DirectTransmittanceTable {
  std::vector<double> sunZenith_rad;               // increasing; one entry: no zenith dependence
  std::vector<std::vector<double>> perChannel;     // [zenith][channel]
};

class TableAtmosphere final : public Atmosphere {
 public:
  TableAtmosphere(std::string source, std::vector<double> E0, DirectTransmittanceTable tau_d,
                  std::unique_ptr<SkyRadiance> sky);

  const std::vector<double>& extraterrestrialIrradiance() const override { return E0_; }
  std::vector<double> directTransmittance(double sunZenith_rad) const override;
  const SkyRadiance& sky() const override { return *sky_; }
  std::string description() const override { return "table: " + source_; }

 private:
  std::string source_;
  std::vector<double> E0_;
  DirectTransmittanceTable tau_d_;
  std::unique_ptr<SkyRadiance> sky_;
};

}  // namespace plenoscene
