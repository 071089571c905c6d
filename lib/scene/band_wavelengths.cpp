#include "scene/band_wavelengths.h"

#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace plenoscene {
namespace {

// The band's rows inside its support and every whole nanometre there.
std::set<double> referenceWavelengths(const SensorBand& band) {
  const double lo = band.lowest_nm(), hi = band.highest_nm();
  std::set<double> w;
  for (double x : band.wavelength_nm) {
    if (x >= lo && x <= hi) w.insert(x);
  }
  for (double x = std::ceil(lo); x <= hi; x += 1) w.insert(x);
  return w;
}

SpectralGrid gridOf(const std::set<double>& wavelengths) {
  return SpectralGrid::fromList(std::vector<double>(wavelengths.begin(), wavelengths.end()));
}

// Σ_c weights[c] · spectrum[c] for every spectrum.
std::vector<double> integrals(const std::vector<double>& weights, const std::vector<std::vector<double>>& spectra) {
  std::vector<double> out;
  for (const std::vector<double>& s : spectra) out.push_back(std::inner_product(weights.begin(), weights.end(), s.begin(), 0.0));
  return out;
}

double largestRelativeDifference(const std::vector<double>& a, const std::vector<double>& reference) {
  double largest = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double scale = std::abs(reference[k]);
    largest = std::max(largest, scale > 0 ? std::abs(a[k] - reference[k]) / scale : std::abs(a[k]));
  }
  return largest;
}

// The reference integrals: [band][spectrum], and where they were taken.
struct ReferenceIntegrals {
  SpectralGrid grid;
  std::vector<std::vector<double>> perBand;
};

ReferenceIntegrals referenceIntegrals(const SensorBands& bands, const ReferenceSpectra& spectra) {
  std::set<double> all;
  for (const SensorBand& band : bands.bands) {
    const std::set<double> w = referenceWavelengths(band);
    all.insert(w.begin(), w.end());
  }
  ReferenceIntegrals reference{gridOf(all), {}};
  const std::vector<std::vector<double>> onReference = spectra(reference.grid);
  for (const std::vector<double>& weights : bandWeights(bands, reference.grid))
    reference.perBand.push_back(integrals(weights, onReference));
  return reference;
}

std::vector<double> errorsOn(const SensorBands& bands, const SpectralGrid& grid, const ReferenceSpectra& spectra,
                             const ReferenceIntegrals& reference) {
  const std::vector<std::vector<double>> weights = bandWeights(bands, grid);
  const std::vector<std::vector<double>> onGrid = spectra(grid);
  std::vector<double> errors;
  for (std::size_t b = 0; b < bands.bands.size(); ++b)
    errors.push_back(largestRelativeDifference(integrals(weights[b], onGrid), reference.perBand[b]));
  return errors;
}

}  // namespace

BandIntegrationError bandIntegrationError(const SensorBands& bands, const SpectralGrid& grid,
                                          const ReferenceSpectra& spectra) {
  const ReferenceIntegrals reference = referenceIntegrals(bands, spectra);
  return {errorsOn(bands, grid, spectra, reference), reference.grid};
}

ChosenWavelengths wavelengthsForBands(const SensorBands& bands, const ReferenceSpectra& spectra, double tolerance) {
  // Per band: `counts[b]` of its reference wavelengths (its rows and whole nanometres, which
  // include both ends of its response) evenly spread by index; the grid is their union,
  // checked per band, since another band's wavelengths inside a response change its
  // interpolant. A band at every reference wavelength is complete.
  const std::size_t B = bands.bands.size();
  std::vector<std::vector<double>> references;
  for (const SensorBand& band : bands.bands) {
    const std::set<double> w = referenceWavelengths(band);
    references.emplace_back(w.begin(), w.end());
  }
  std::vector<std::size_t> counts(B, 3);
  const ReferenceIntegrals reference = referenceIntegrals(bands, spectra);
  for (;;) {
    std::set<double> chosen;
    for (std::size_t b = 0; b < B; ++b) {
      const std::vector<double>& r = references[b];
      counts[b] = std::min(counts[b], r.size());
      for (std::size_t k = 0; k < counts[b]; ++k) {
        chosen.insert(r[counts[b] == 1 ? 0 : (k * (r.size() - 1) + (counts[b] - 1) / 2) / (counts[b] - 1)]);
      }
    }
    const SpectralGrid grid = gridOf(chosen);
    const std::vector<double> errors = errorsOn(bands, grid, spectra, reference);
    bool refined = false;
    for (std::size_t b = 0; b < B; ++b) {
      if (errors[b] > tolerance && counts[b] < references[b].size()) counts[b] = 2 * counts[b] - 1, refined = true;
    }
    if (!refined) return {grid, {errors, reference.grid}};
  }
}

SpectralGrid bandChannels(const SensorBands& bands) {
  std::vector<SpectralChannel> channels;
  for (const SensorBand& band : bands.bands) channels.push_back({band.centroid_nm(), 0, band.name});
  for (std::size_t i = 1; i < channels.size(); ++i) {
    if (channels[i].centre_nm == channels[i - 1].centre_nm) {
      throw InputError(fmt::format("{}: bands \"{}\" and \"{}\" have the same centroid, {} nm", bands.file,
                                   channels[i - 1].name, channels[i].name, channels[i].centre_nm));
    }
  }
  return SpectralGrid(std::move(channels));
}

}  // namespace plenoscene
