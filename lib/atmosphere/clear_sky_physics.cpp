#include "atmosphere/clear_sky_physics.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace plenoscene::clearsky {

double rayleighOpticalDepth(double wavelength_nm, double pressure_hPa, double latitude_deg, double co2_ppm) {
  const double l = wavelength_nm * 1e-3;  // µm
  const double l2 = 1 / (l * l);          // µm⁻²
  // Refractive index of dry air at 300 ppm CO2, 288.15 K, 1013.25 hPa (Peck & Reeder 1973, eq. 18),
  // scaled to the CO2 content (eq. 19).
  const double n300 = 1 + 1e-8 * (8060.51 + 2480990 / (132.274 - l2) + 17455.7 / (39.32957 - l2));
  const double C = co2_ppm * 1e-6;
  const double n = 1 + (n300 - 1) * (1 + 0.54 * (C - 0.0003));
  // King factor of air (eqs. 22–23), CO2 in percent by volume.
  const double F_N2 = 1.034 + 3.17e-4 * l2;
  const double F_O2 = 1.096 + 1.385e-3 * l2 + 1.448e-4 * l2 * l2;
  const double Cpct = co2_ppm * 1e-4;
  const double F_air = (78.084 * F_N2 + 20.946 * F_O2 + 0.934 * 1.0 + Cpct * 1.15) / (78.084 + 20.946 + 0.934 + Cpct);
  // Cross-section per molecule (eq. 2), cm².
  const double Ns = 2.546899e19;  // molecules cm⁻³ at 288.15 K, 1013.25 hPa
  const double lambda_cm = l * 1e-4;
  const double n2 = n * n;
  const double sigma =
      24 * std::pow(kPi, 3) * std::pow(n2 - 1, 2) / (std::pow(lambda_cm, 4) * Ns * Ns * std::pow(n2 + 2, 2)) * F_air;
  // τR = σ P A / (m_a g) (eq. 30): P in dyn cm⁻², m_a in g mol⁻¹ (eq. 31), g in cm s⁻² (eq. 11 at sea level).
  const double A = 6.0221367e23;
  const double m_a = 15.0556 * C + 28.9595;
  const double c2 = std::cos(2 * radiansFromDegrees(latitude_deg));
  const double g = 980.6160 * (1 - 0.0026373 * c2 + 0.0000059 * c2 * c2);
  const double P = pressure_hPa * 1000.0;  // 1 hPa = 1000 dyn cm⁻²
  return sigma * P * A / (m_a * g);
}

double kastenYoungAirMass(double zenith_rad) {
  const double Z = std::min(degreesFromRadians(zenith_rad), 96.0);
  return 1 / (std::cos(radiansFromDegrees(Z)) + 0.50572 * std::pow(96.07995 - Z, -1.6364));
}

double ozoneAirMass(double zenith_rad) {
  const double c = std::cos(zenith_rad);
  return 1.003454 / std::sqrt(c * c + 0.006908);
}

double waterTransmittance(const SpectralCoefficients& k, const ColumnState& s, double waterColumns) {
  const double x = k.aw * s.water_cm * waterColumns;
  if (x == 0) return 1.0;  // outside the bands: exactly what the formula gives, without exp and pow
  return std::exp(-0.2385 * x / std::pow(1 + 20.07 * x, 0.45));  // (2-8)
}

double mixedGasTransmittance(const SpectralCoefficients& k, const ColumnState& s, double airColumns) {
  const double x = k.au * airColumns * s.pressureRatio;
  if (x == 0) return 1.0;
  return std::exp(-1.41 * x / std::pow(1 + 118.3 * x, 0.45));  // (2-11), NREL constant 118.3
}

double ozoneTransmittance(const SpectralCoefficients& k, const ColumnState& s, double ozoneColumns) {
  return std::exp(-k.k_ozone * s.ozone_atm_cm * ozoneColumns);  // (2-9)
}

double directTransmittance(const SpectralCoefficients& k, const ColumnState& s, double sunZenith_rad) {
  if (sunZenith_rad >= kPi / 2) return 0.0;
  const double M = kastenYoungAirMass(sunZenith_rad);
  const double Tr = std::exp(-k.tau_rayleigh * M);  // (2-4) with Bodhaine's τR at the surface pressure
  const double Ta = std::exp(-k.tau_aerosol * M);   // (2-6)
  return Tr * Ta * waterTransmittance(k, s, M) * ozoneTransmittance(k, s, ozoneAirMass(sunZenith_rad)) *
         mixedGasTransmittance(k, s, M);
}

double diffuseHorizontalPerE0(const SpectralCoefficients& k, const ColumnState& s, double sunZenith_rad) {
  if (sunZenith_rad >= kPi / 2) return 0.0;
  const double cosZ = std::cos(sunZenith_rad);
  const double M = kastenYoungAirMass(sunZenith_rad);
  const double l = k.wavelength_nm * 1e-3;
  const double Tr = std::exp(-k.tau_rayleigh * M);
  const double Ta = std::exp(-k.tau_aerosol * M);
  const double Tw = waterTransmittance(k, s, M);
  const double To = ozoneTransmittance(k, s, ozoneAirMass(sunZenith_rad));
  const double Tu = mixedGasTransmittance(k, s, M);
  const double Tas = std::exp(-k.ssa_aerosol * k.tau_aerosol * M);        // (3-9)
  const double Taa = std::exp(-(1 - k.ssa_aerosol) * k.tau_aerosol * M);  // (3-10)
  const double ALG = std::log(1 - s.asymmetry);                           // (3-14)
  const double AFS = ALG * (1.459 + ALG * (0.1595 + ALG * 0.4129));       // (3-12)
  const double BFS = ALG * (0.0783 + ALG * (-0.3824 - ALG * 0.5874));     // (3-13)
  const double Fs = 1 - 0.5 * std::exp((AFS + BFS * cosZ) * cosZ);        // (3-11)
  const double Fsp = 1 - 0.5 * std::exp((AFS + BFS / 1.8) / 1.8);         // (3-15)
  const double common = cosZ * To * Tu * Tw * Taa;
  const double Ir = common * (1 - std::pow(Tr, 0.95)) * 0.5;      // (3-5)
  const double Ia = common * std::pow(Tr, 1.5) * (1 - Tas) * Fs;  // (3-6)
  // Sky reflectivity (3-8), primes at M = 1.8; NREL code uses Tu' in place of To'.
  const double Trp = std::exp(-k.tau_rayleigh * 1.8);
  const double Tasp = std::exp(-k.ssa_aerosol * k.tau_aerosol * 1.8);
  const double Taap = std::exp(-(1 - k.ssa_aerosol) * k.tau_aerosol * 1.8);
  const double Twp = waterTransmittance(k, s, 1.8);
  const double Tup = mixedGasTransmittance(k, s, 1.8 / s.pressureRatio);
  const double rs = Tup * Twp * Taap * (0.5 * (1 - Trp) + (1 - Fsp) * Trp * (1 - Tasp));
  const double Id = Tr * Ta * Tw * To * Tu;  // direct normal per E0·D (2-1)
  const double rg = s.groundAlbedo;
  const double Ig = (Id * cosZ + Ir + Ia) * rs * rg / (1 - rs * rg);  // (3-7)
  const double Cs = l <= 0.45 ? std::pow(l + 0.55, 1.8) : 1.0;        // (3-17)
  return std::max(0.0, (Ir + Ia + Ig) * Cs);
}

double henyeyGreensteinPhase(double cosTheta, double g) {
  return (1 - g * g) / std::pow(1 + g * g - 2 * g * cosTheta, 1.5);
}

}  // namespace plenoscene::clearsky
