// A spectral quantity tabulated at increasing wavelengths, linear between them,
// sampled onto a SpectralGrid: at the centre of a monochromatic channel, or averaged
// through the Gaussian response of a band.
#pragma once

#include "core/spectral_grid.h"

#include <string>
#include <vector>

namespace plenoscene {

class TabulatedSpectrum {
 public:
  // `name` identifies the table in error messages (e.g. "/atmosphere/E0 in scene.json").
  TabulatedSpectrum(std::string name, std::vector<double> wavelengths_nm, std::vector<double> values);

  static TabulatedSpectrum constant(std::string name, double value);

  double at(double wavelength_nm) const;  // throws InputError outside the table

  // Band channels average over ±3σ of the Gaussian response, which must lie in the table
  // (a constant spectrum covers every wavelength).
  std::vector<double> sampledOn(const SpectralGrid& grid) const;

 private:
  double bandAverage(double centre_nm, double fwhm_nm) const;
  void requireCovered(double from_nm, double to_nm, const std::string& what) const;

  std::string name_;
  std::vector<double> wavelengths_nm_;
  std::vector<double> values_;
};

}  // namespace plenoscene
