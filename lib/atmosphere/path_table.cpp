#include "atmosphere/path_table.h"

#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"
#include "io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace plenoscene {
namespace {

std::pair<std::size_t, double> bracket(const std::vector<double>& v, double x) {
  if (v.size() == 1) return {0, 0.0};
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()),
                            v.size() - 1);
  const std::size_t lo = i == 0 ? 0 : i - 1;
  return {lo, std::clamp((x - v[lo]) / (v[lo + 1] - v[lo]), 0.0, 1.0)};
}

}  // namespace

std::unique_ptr<PathTable> PathTable::fromCsv(const std::string& path, const SpectralGrid& grid) {
  return fromCsvTable(readCsvTable(path), grid);
}

std::unique_ptr<PathTable> PathTable::fromCsvTable(const CsvTable& t, const SpectralGrid& grid) {
  const std::string& path = t.file;
  t.requireHeader({"view_zenith_deg", "sensor_height_m", "wavelength_nm", "tau_u", "L_path_W_m2_sr_nm"});
  for (std::size_t r = 0; r < t.rows.size(); ++r) {  // (14): a transmittance and a radiance
    if (!(t.rows[r][3] >= 0 && t.rows[r][3] <= 1))
      throw InputError(fmt::format("{}: tau_u {} is outside [0, 1]", t.where(r), t.rows[r][3]));
    if (!(t.rows[r][4] >= 0))
      throw InputError(fmt::format("{}: L_path_W_m2_sr_nm {} is negative", t.where(r), t.rows[r][4]));
  }
  const auto groups = groupByKeys(t, 3, 2);
  std::set<double> zeniths, heights;
  for (const auto& [key, g] : groups) {
    zeniths.insert(key[0]);
    heights.insert(key[1]);
    if (key[0] < 0 || key[0] > 180)
      throw InputError(fmt::format("{}: view_zenith_deg {} is outside [0, 180]", path, key[0]));
    if (key[1] < 0) throw InputError(fmt::format("{}: sensor_height_m {} is negative", path, key[1]));
  }
  if (groups.size() != zeniths.size() * heights.size()) {
    throw InputError(fmt::format("{}: {} view zeniths × {} heights need {} spectra, the file has {}", path,
                                 zeniths.size(), heights.size(), zeniths.size() * heights.size(), groups.size()));
  }
  auto table = std::make_unique<PathTable>();
  table->source_ = path;
  const bool implicitGround = *heights.begin() > 0;
  for (double z : zeniths) table->zenith_rad_.push_back(radiansFromDegrees(z));
  if (implicitGround) table->height_m_.push_back(0);
  table->height_m_.insert(table->height_m_.end(), heights.begin(), heights.end());
  for (double z : zeniths) {
    if (implicitGround) {
      table->tau_.emplace_back(grid.size(), 1.0);
      table->L_.emplace_back(grid.size(), 0.0);
    }
    for (double h : heights) {
      const KeyedSpectra& g = groups.at({z, h});
      const std::string name = fmt::format("{} (view zenith {} deg, height {} m)", path, z, h);
      table->tau_.push_back(TabulatedSpectrum(name + " tau_u", g.wavelengths_nm, g.values[0]).sampledOn(grid));
      table->L_.push_back(TabulatedSpectrum(name + " L_path", g.wavelengths_nm, g.values[1]).sampledOn(grid));
    }
  }
  return table;
}

PathTerms PathTable::at(double viewZenith_rad, double height_m) const {
  const auto outside = [&](const char* what, double v, double lo, double hi) {
    throw InputError(
        fmt::format("{}: {} {:.6g} is outside the table's range {:.6g}..{:.6g}", source_, what, v, lo, hi));
  };
  const double zd = degreesFromRadians(viewZenith_rad);
  if (viewZenith_rad < zenith_rad_.front() - 1e-9 || viewZenith_rad > zenith_rad_.back() + 1e-9) {
    outside("view zenith (deg)", zd, degreesFromRadians(zenith_rad_.front()), degreesFromRadians(zenith_rad_.back()));
  }
  if (height_m < height_m_.front() - 1e-9 || height_m > height_m_.back() * (1 + 1e-12) + 1e-9) {
    outside("sensor height (m)", height_m, height_m_.front(), height_m_.back());
  }
  const auto [iz, tz] = bracket(zenith_rad_, viewZenith_rad);
  const auto [ih, th] = bracket(height_m_, height_m);
  const std::size_t nh = height_m_.size();
  const std::size_t iz1 = std::min(iz + 1, zenith_rad_.size() - 1), ih1 = std::min(ih + 1, nh - 1);
  const std::size_t n[4] = {iz * nh + ih, iz * nh + ih1, iz1 * nh + ih, iz1 * nh + ih1};
  const double w[4] = {(1 - tz) * (1 - th), (1 - tz) * th, tz * (1 - th), tz * th};
  PathTerms terms;
  terms.transmittance.assign(tau_.front().size(), 0.0);
  terms.radiance.assign(tau_.front().size(), 0.0);
  for (int k = 0; k < 4; ++k) {
    for (std::size_t c = 0; c < terms.transmittance.size(); ++c) {
      terms.transmittance[c] += w[k] * tau_[n[k]][c];
      terms.radiance[c] += w[k] * L_[n[k]][c];
    }
  }
  return terms;
}

}  // namespace plenoscene
