#include "scene/sensor_bands.h"

#include "core/error.h"
#include "io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace plenoscene {
namespace {

double numberAt(const CsvText& t, std::size_t row, std::size_t column) {
  return parseCsvNumber(t.rows[row][column],
                        fmt::format("{}:{}: column {} ({})", t.file, t.lineOfRow[row], column + 1, t.header[column]));
}

bool validBandName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  // Not "<number>nm", which a wavelength's label has.
  const std::size_t digits = name.find_first_not_of("0123456789");
  return !(digits > 0 && digits != std::string::npos && name.substr(digits) == "nm");
}

// The indices of the first and last rows whose segment touches a non-zero response.
std::pair<std::size_t, std::size_t> support(const SensorBand& b) {
  std::size_t first = 0, last = b.response.size() - 1;
  while (first + 1 < b.response.size() && b.response[first + 1] == 0 && b.response[first] == 0) ++first;
  while (last > 0 && b.response[last - 1] == 0 && b.response[last] == 0) --last;
  return {first, last};
}

// ∫ f g over [a, b] for f, g linear there (Simpson's rule is exact for their product).
double productIntegral(double a, double b, double fa, double fb, double ga, double gb) {
  return (b - a) / 6 * (fa * ga + 4 * 0.5 * (fa + fb) * 0.5 * (ga + gb) + fb * gb);
}

double linearAt(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return at == x.front() ? y.front() : 0;
  if (at >= x.back()) return at == x.back() ? y.back() : 0;
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double t = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return (1 - t) * y[i - 1] + t * y[i];
}

}  // namespace

double SensorBand::lowest_nm() const { return wavelength_nm[support(*this).first]; }
double SensorBand::highest_nm() const { return wavelength_nm[support(*this).second]; }

double SensorBand::centroid_nm() const {
  double moment = 0, area = 0;
  for (std::size_t i = 0; i + 1 < wavelength_nm.size(); ++i) {
    const double a = wavelength_nm[i], b = wavelength_nm[i + 1];
    moment += productIntegral(a, b, a, b, response[i], response[i + 1]);
    area += 0.5 * (b - a) * (response[i] + response[i + 1]);
  }
  return moment / area;
}

namespace {

SensorBands sensorBandsOf(const CsvText& t) {
  const std::string& file = t.file;
  if (t.header != std::vector<std::string>{"band", "wavelength_nm", "response"}) {
    throw InputError(fmt::format("{}:{}: expected the header band,wavelength_nm,response", file, t.headerLine));
  }
  SensorBands bands{file, {}};
  std::map<std::string, std::size_t> seen;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& name = t.rows[r][0];
    const double wavelength = numberAt(t, r, 1), response = numberAt(t, r, 2);
    const std::string where = fmt::format("{}:{}", file, t.lineOfRow[r]);
    if (!validBandName(name)) {
      throw InputError(fmt::format("{}: column 1 (band): \"{}\": expected a name of letters, digits, '_' and '-' that "
                                   "is not a wavelength label such as 550nm (it names PLY properties, CSV columns and "
                                   "image channels)",
                                   where, name));
    }
    if (!(wavelength > 0)) throw InputError(fmt::format("{}: wavelength_nm {} is not positive", where, wavelength));
    if (response < 0) throw InputError(fmt::format("{}: response {} is negative", where, response));
    if (bands.bands.empty() || bands.bands.back().name != name) {
      if (seen.count(name)) {
        throw InputError(fmt::format("{}: band \"{}\" continues after other bands (from line {}): keep a band's rows "
                                     "together",
                                     where, name, bands.bands[seen[name]].firstLine));
      }
      seen[name] = bands.bands.size();
      bands.bands.push_back({name, {}, {}, t.lineOfRow[r]});
    }
    SensorBand& band = bands.bands.back();
    if (!band.wavelength_nm.empty() && wavelength <= band.wavelength_nm.back()) {
      throw InputError(fmt::format("{}: band \"{}\": wavelength_nm {} does not increase (it follows {})", where, name,
                                   wavelength, band.wavelength_nm.back()));
    }
    band.wavelength_nm.push_back(wavelength);
    band.response.push_back(response);
  }
  if (bands.bands.empty()) throw InputError(fmt::format("{}: no band (expected rows after the header)", file));
  for (const SensorBand& band : bands.bands) {
    double area = 0;
    for (std::size_t i = 0; i + 1 < band.response.size(); ++i)
      area += 0.5 * (band.wavelength_nm[i + 1] - band.wavelength_nm[i]) * (band.response[i] + band.response[i + 1]);
    if (!(area > 0)) {
      throw InputError(fmt::format("{}:{}: band \"{}\" has no response above 0 over an interval (it needs two rows "
                                   "or more)",
                                   file, band.firstLine, band.name));
    }
  }
  return bands;
}

}  // namespace

SensorBands parseSensorBands(const std::string& text, const std::string& file) {
  return sensorBandsOf(parseCsvText(text, file));
}

SensorBands readSensorBands(const std::string& path) {
  return sensorBandsOf(readCsvText(path, "the sensor bands file"));
}

SensorBands sortedByCentroid(SensorBands bands) {
  std::stable_sort(bands.bands.begin(), bands.bands.end(),
                   [](const SensorBand& a, const SensorBand& b) { return a.centroid_nm() < b.centroid_nm(); });
  return bands;
}

std::vector<std::vector<double>> bandWeights(const SensorBands& bands, const SpectralGrid& grid) {
  std::vector<double> nodes;
  for (const SpectralChannel& c : grid.channels()) {
    if (c.fwhm_nm > 0) {
      throw InputError(fmt::format("{}: sensor bands integrate monochromatic channels; the grid has a band at {} nm "
                                   "(FWHM {} nm)",
                                   bands.file, c.centre_nm, c.fwhm_nm));
    }
    nodes.push_back(c.centre_nm);
  }
  std::vector<std::vector<double>> weights;
  for (const SensorBand& band : bands.bands) {
    const double lo = band.lowest_nm(), hi = band.highest_nm();
    if (lo < nodes.front() - 1e-9 || hi > nodes.back() + 1e-9) {
      throw InputError(fmt::format("{}:{}: band \"{}\" responds from {} to {} nm, outside the simulated "
                                   "wavelengths {}..{} nm",
                                   bands.file, band.firstLine, band.name, lo, hi, nodes.front(), nodes.back()));
    }
    // Breakpoints of both piecewise-linear functions inside the band's support.
    std::vector<double> x;
    for (double w : band.wavelength_nm) {
      if (w >= lo && w <= hi) x.push_back(w);
    }
    for (double w : nodes) {
      if (w > lo && w < hi) x.push_back(w);
    }
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    std::vector<double> w(nodes.size(), 0.0);
    double area = 0;
    for (std::size_t k = 0; k + 1 < x.size(); ++k) {
      const double a = x[k], b = x[k + 1];
      const double Ra = linearAt(band.wavelength_nm, band.response, a);
      const double Rb = linearAt(band.wavelength_nm, band.response, b);
      area += 0.5 * (b - a) * (Ra + Rb);
      if (nodes.size() == 1) {  // a band within one wavelength: its value there
        w[0] += 0.5 * (b - a) * (Ra + Rb);
        continue;
      }
      // The hat functions of the two channels around [a, b].
      const std::size_t upper = std::min<std::size_t>(
          std::max<std::size_t>(
              1, static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), 0.5 * (a + b)) - nodes.begin())),
          nodes.size() - 1);
      const double n0 = nodes[upper - 1], n1 = nodes[upper];
      const double ta = (a - n0) / (n1 - n0), tb = (b - n0) / (n1 - n0);
      w[upper - 1] += productIntegral(a, b, 1 - ta, 1 - tb, Ra, Rb);
      w[upper] += productIntegral(a, b, ta, tb, Ra, Rb);
    }
    for (double& v : w) v /= area;
    weights.push_back(std::move(w));
  }
  return weights;
}

}  // namespace plenoscene
