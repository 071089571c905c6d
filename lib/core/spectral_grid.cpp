#include "core/spectral_grid.h"

#include "core/error.h"

#include <fmt/format.h>

#include <cmath>

namespace plenoscene {

SpectralGrid::SpectralGrid(std::vector<SpectralChannel> channels) : channels_(std::move(channels)) {
  if (channels_.empty()) throw InputError("the wavelength list is empty");
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const SpectralChannel& c = channels_[i];
    if (!std::isfinite(c.centre_nm) || c.centre_nm <= 0) {
      throw InputError(fmt::format("wavelength {} is {} nm: expected a positive number", i, c.centre_nm));
    }
    if (!std::isfinite(c.fwhm_nm) || c.fwhm_nm < 0) {
      throw InputError(fmt::format("band {} has FWHM {} nm: expected a non-negative number", i, c.fwhm_nm));
    }
    if (i > 0 && c.centre_nm <= channels_[i - 1].centre_nm) {
      throw InputError(
          fmt::format("wavelengths must increase: {} nm follows {} nm", c.centre_nm, channels_[i - 1].centre_nm));
    }
  }
}

SpectralGrid SpectralGrid::fromList(const std::vector<double>& wavelengths_nm) {
  std::vector<SpectralChannel> channels;
  for (double w : wavelengths_nm) channels.push_back({w, 0, {}});
  return SpectralGrid(std::move(channels));
}

SpectralGrid SpectralGrid::fromRange(double start_nm, double stop_nm, double step_nm) {
  if (!(step_nm > 0) || !(stop_nm >= start_nm)) {
    throw InputError(fmt::format("wavelength range {}..{} nm step {} nm: expected start <= stop and step > 0", start_nm,
                                 stop_nm, step_nm));
  }
  const auto count = static_cast<long>(std::floor((stop_nm - start_nm) / step_nm + 1e-9)) + 1;
  std::vector<double> wavelengths;
  for (long i = 0; i < count; ++i) wavelengths.push_back(start_nm + static_cast<double>(i) * step_nm);
  return fromList(wavelengths);
}

std::string SpectralGrid::label(std::size_t i) const {
  if (!channels_[i].name.empty()) return channels_[i].name;
  const double c = channels_[i].centre_nm;
  if (std::abs(c - std::round(c)) < 1e-9) return fmt::format("{}nm", static_cast<long>(std::round(c)));
  return fmt::format("{}nm", c);  // shortest exact form: close wavelengths keep distinct labels
}

std::optional<std::size_t> SpectralGrid::find(double wavelength_nm) const {
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (std::abs(channels_[c].centre_nm - wavelength_nm) <= 1e-6) return c;
  }
  return std::nullopt;
}

}  // namespace plenoscene
