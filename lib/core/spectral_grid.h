// The wavelengths a simulation shades: monochromatic channels or Gaussian bands.
// Rays never depend on wavelength: visibility is traced once and every channel shaded.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace plenoscene {

struct SpectralChannel {
  double centre_nm = 0;
  double fwhm_nm = 0;  // 0: monochromatic; otherwise a Gaussian response of this FWHM
  std::string name{};  // a sensor band's name (scene/sensor_bands.h), its label; empty: labelled by the centre
};

class SpectralGrid {
 public:
  SpectralGrid() = default;
  explicit SpectralGrid(std::vector<SpectralChannel> channels);  // throws InputError if invalid

  static SpectralGrid fromList(const std::vector<double>& wavelengths_nm);
  static SpectralGrid fromRange(double start_nm, double stop_nm, double step_nm);

  std::size_t size() const { return channels_.size(); }
  const SpectralChannel& operator[](std::size_t i) const { return channels_[i]; }
  const std::vector<SpectralChannel>& channels() const { return channels_; }

  // A label for outputs: the channel's name, else "550nm", or "550.5nm" when the centre is
  // not whole.
  std::string label(std::size_t i) const;

  // The channel centred at `wavelength_nm` (within 1e-6 nm), if there is one.
  std::optional<std::size_t> find(double wavelength_nm) const;

 private:
  std::vector<SpectralChannel> channels_;
};

}  // namespace plenoscene
