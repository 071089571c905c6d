// Spectral clear-sky physics of the built-in atmosphere, one wavelength at a time (λ in nm
// at the interface, µm inside the formulas as in the sources):
//   - Rayleigh optical depth, Bodhaine et al. (1999), J. Atmos. Oceanic Technol. 16:1854,
//     full method (refractive index of Peck & Reeder 1973, King factors of Bates 1984);
//   - direct-beam transmittance and diffuse horizontal irradiance of SPCTRAL2, Bird &
//     Riordan (1986), J. Clim. Appl. Meteorol. 25:87 (NREL spectrl2_2.c variant; equation
//     numbers of SERI/TR-215-2436), with Bodhaine's Rayleigh depth in place of eq. 2-4 and
//     the Bogumil et al. (2003) ozone cross-section in place of SPCTRAL2's coarse ao;
//   - relative air mass of Kasten & Young (1989), Appl. Opt. 28:4735, finite at 90°;
//   - Rayleigh and Henyey–Greenstein phase functions.
#pragma once

namespace plenoscene::clearsky {

// Bodhaine et al. (1999) eqs. 4–30: τR for the column above a surface at pressure p.
double rayleighOpticalDepth(double wavelength_nm, double pressure_hPa, double latitude_deg, double co2_ppm);

// Kasten & Young (1989): M = 1/[cos Z + 0.50572 (96.07995° − Z)^−1.6364]; 38.1 at Z = 90°.
// Zenith angles past 96° are clamped to 96°.
double kastenYoungAirMass(double zenith_rad);
// SPCTRAL2 eq. 2-10 (ozone layer at 22 km), NREL form: 1.003454/√(cos²Z + 0.006908).
double ozoneAirMass(double zenith_rad);

// Absorber and aerosol state of one wavelength.
struct SpectralCoefficients {
  double wavelength_nm = 0;
  double tau_rayleigh = 0;  // column above the surface
  double tau_aerosol = 0;   // column above the surface, Ångström law
  double ssa_aerosol = 0;   // single-scattering albedo ω(λ), eq. 3-16
  double k_ozone = 0;       // optical depth per atm-cm of ozone
  double aw = 0, au = 0;    // SPCTRAL2 water-vapour and mixed-gas coefficients
};

struct ColumnState {
  double water_cm = 1.42;      // precipitable water W
  double ozone_atm_cm = 0.34;  // ozone column (1 atm-cm = 1000 DU)
  double pressureRatio = 1;    // p / 1013.25 hPa at the surface
  double asymmetry = 0.65;     // aerosol g, for Fs (eqs. 3-11 to 3-15) and Henyey–Greenstein
  double groundAlbedo = 0.2;   // rg of eq. 3-7
};

// Transmittances of the gases along a path holding `airColumns` vertical columns of air
// (Rayleigh and mixed gases), `waterColumns` of water vapour and `ozoneColumns` of ozone.
// SPCTRAL2's band forms for water (2-8) and mixed gases (2-11), Beer for ozone (2-9).
double waterTransmittance(const SpectralCoefficients& k, const ColumnState& s, double waterColumns);
double mixedGasTransmittance(const SpectralCoefficients& k, const ColumnState& s, double airColumns);
double ozoneTransmittance(const SpectralCoefficients& k, const ColumnState& s, double ozoneColumns);

// τd = Tr·Ta·Tw·To·Tu (SPCTRAL2 eq. 2-1 without E0·D) for a sun at this zenith; 0 from 90° on.
double directTransmittance(const SpectralCoefficients& k, const ColumnState& s, double sunZenith_rad);
// Diffuse horizontal irradiance Is (eqs. 3-1 to 3-17) per unit E0·D; 0 from 90° on.
double diffuseHorizontalPerE0(const SpectralCoefficients& k, const ColumnState& s, double sunZenith_rad);

// Phase functions normalised to (1/4π)∫P dΩ = 1; cosTheta = cosine of the scattering angle.
inline double rayleighPhase(double cosTheta) { return 0.75 * (1 + cosTheta * cosTheta); }
double henyeyGreensteinPhase(double cosTheta, double g);

}  // namespace plenoscene::clearsky
