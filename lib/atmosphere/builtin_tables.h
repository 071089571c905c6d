// Reference tables compiled into the library, so that the built-in atmosphere needs no
// files at run time. Generated from assets/data/*.csv (sources and licences in
// assets/data/README.md) by assets/data/make_builtin_tables.py.
#pragma once

#include <vector>

namespace plenoscene::builtin {

// Gueymard (2004) extraterrestrial spectrum at 1 AU, 0.5 nm – 1 mm, W m⁻² nm⁻¹.
extern const std::vector<double> kGueymard2004_wavelength_nm, kGueymard2004_E0;
// ASTM G173-03 extraterrestrial (Etr) column at 1 AU, 280–4000 nm, W m⁻² nm⁻¹.
extern const std::vector<double> kAstmG173_wavelength_nm, kAstmG173_E0;
// SPCTRAL2 (Bird & Riordan 1986) absorption coefficients at 122 wavelengths, 300–4000 nm:
// water vapour aw (per cm of precipitable water), ozone ao (per atm-cm), mixed gases au.
extern const std::vector<double> kSpctral2_wavelength_nm, kSpctral2_aw, kSpctral2_ao, kSpctral2_au;
// Ozone absorption at 293 K, Bogumil et al. (2003), 1-nm bins 231–1065 nm: optical depth
// per atm-cm of ozone column.
extern const std::vector<double> kBogumilO3_wavelength_nm, kBogumilO3_k_per_atm_cm;

// CIE standard general sky (ISO 15469:2004 / CIE S 011/E:2003), types 1–15.
struct CieSkyParameters {
  int type;
  double a, b, c, d, e;
  const char* description;
};
extern const std::vector<CieSkyParameters> kCieStandardSkies;

}  // namespace plenoscene::builtin
