#include "reflectance/tabulated_brf.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"
#include "io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace plenoscene {

namespace {

// Index of `value` in the sorted `axis` (values closer than 1e-6 count as equal).
std::size_t indexOf(const std::vector<double>& axis, double value) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), value - 1e-6);
  return static_cast<std::size_t>(it - axis.begin());
}

std::vector<double> distinctSorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || x - out.back() > 1e-6) out.push_back(x);
  }
  return out;
}

// Cell and weight of x on an increasing axis, x held to the axis' range.
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double x) {
  if (axis.size() == 1) return {0, 0.0};
  x = std::clamp(x, axis.front(), axis.back());
  std::size_t i = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin());
  i = std::clamp<std::size_t>(i, 1, axis.size() - 1) - 1;
  return {i, (x - axis[i]) / (axis[i + 1] - axis[i])};
}

}  // namespace

TabulatedBrf::TabulatedBrf(std::string source, Axes axes, std::vector<double> values, std::size_t channels)
    : DirectionalModel(channels), source_(std::move(source)), axes_(std::move(axes)), values_(std::move(values)) {
  tabulate();
}

std::shared_ptr<TabulatedBrf> TabulatedBrf::fromCsv(const std::string& path, const SpectralGrid& grid,
                                                    bool clampZenith) {
  return fromCsvTable(readCsvTable(path, "tabulated BRF"), grid, clampZenith);
}

std::shared_ptr<TabulatedBrf> TabulatedBrf::fromCsvTable(const CsvTable& table, const SpectralGrid& grid,
                                                         bool clampZenith) {
  const std::string& path = table.file;
  table.requireHeader({"incidence_zenith_deg", "view_zenith_deg", "relative_azimuth_deg", "wavelength_nm", "brf"});
  struct Row {
    double i, v, a, w, brf;
    int line;
  };
  std::vector<Row> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& x = table.rows[r];
    const std::string where = table.where(r);
    if (x[0] < 0 || x[0] > 90 || x[1] < 0 || x[1] > 90) {
      throw InputError(fmt::format("{}: zenith angles must be in [0, 90] degrees, got {} and {}", where, x[0], x[1]));
    }
    if (x[2] < 0 || x[2] > 360) {
      throw InputError(fmt::format("{}: relative azimuth must be in [0, 360] degrees, got {}", where, x[2]));
    }
    if (x[3] <= 0) throw InputError(fmt::format("{}: wavelength must be positive, got {} nm", where, x[3]));
    if (x[4] < 0) throw InputError(fmt::format("{}: BRF must be non-negative, got {}", where, x[4]));
    rows.push_back({x[0], x[1], x[2], x[3], x[4], table.lineOfRow[r]});
  }

  std::vector<double> is, vs, as, ws;
  for (const Row& r : rows) {
    is.push_back(r.i), vs.push_back(r.v), as.push_back(r.a), ws.push_back(r.w);
  }
  Axes axes;
  axes.incidence_deg = distinctSorted(is);
  axes.view_deg = distinctSorted(vs);
  const std::vector<double> tableAzimuths = distinctSorted(as);
  const std::vector<double> wavelengths = distinctSorted(ws);
  const std::size_t ni = axes.incidence_deg.size(), nv = axes.view_deg.size(), na = tableAzimuths.size(),
                    nw = wavelengths.size();
  if (rows.size() != ni * nv * na * nw) {
    throw InputError(fmt::format(
        "{}: {} data rows, but the distinct values ({} incidence zeniths × {} view zeniths × {} azimuths × {} "
        "wavelengths) make a grid of {}: every combination must appear exactly once",
        path, rows.size(), ni, nv, na, nw, ni * nv * na * nw));
  }
  std::vector<double> grid4(ni * nv * na * nw, -1.0);
  for (const Row& r : rows) {
    const std::size_t k =
        ((indexOf(axes.incidence_deg, r.i) * nv + indexOf(axes.view_deg, r.v)) * na + indexOf(tableAzimuths, r.a)) *
            nw +
        indexOf(wavelengths, r.w);
    if (grid4[k] >= 0) {
      throw InputError(
          fmt::format("{}:{}: the combination ({}°, {}°, {}°, {} nm) appears twice", path, r.line, r.i, r.v, r.a, r.w));
    }
    grid4[k] = r.brf;
  }

  // Hemisphere coverage: zeniths 0..90 on both axes, azimuth 0..180 (mirror) or around.
  const auto covers = [](const std::vector<double>& axis) { return axis.front() <= 1e-6 && axis.back() >= 90 - 1e-6; };
  if (!clampZenith && (!covers(axes.incidence_deg) || !covers(axes.view_deg))) {
    throw InputError(fmt::format(
        "{}: the table covers incidence zenith {}..{}° and view zenith {}..{}°, but the model is asked about the "
        "whole hemisphere (0..90° on both); extend the table or set \"zenith_beyond_table\": \"clamp\" to hold "
        "its edge values",
        path, axes.incidence_deg.front(), axes.incidence_deg.back(), axes.view_deg.front(), axes.view_deg.back()));
  }
  axes.mirror = tableAzimuths.back() <= 180 + 1e-6;
  std::vector<std::size_t> azimuthSource;  // table azimuth index of each model azimuth node
  if (axes.mirror) {
    if (tableAzimuths.front() > 1e-6 || tableAzimuths.back() < 180 - 1e-6) {
      throw InputError(fmt::format(
          "{}: the relative azimuths cover {}..{}°; a table that stops at 180° is read as symmetric about the "
          "principal plane and must include 0° (backscatter) and 180° (forward)",
          path, tableAzimuths.front(), tableAzimuths.back()));
    }
    axes.azimuth_deg = tableAzimuths;
    for (std::size_t a = 0; a < na; ++a) azimuthSource.push_back(a);
  } else {
    // Wrap: the node at 0° (or 360°) closes the circle at the other end.
    if (tableAzimuths.front() > 1e-6) {
      axes.azimuth_deg.push_back(tableAzimuths.back() - 360);
      azimuthSource.push_back(na - 1);
    }
    for (std::size_t a = 0; a < na; ++a) {
      axes.azimuth_deg.push_back(tableAzimuths[a]);
      azimuthSource.push_back(a);
    }
    if (tableAzimuths.back() < 360 - 1e-6) {
      axes.azimuth_deg.push_back(tableAzimuths.front() + 360);
      azimuthSource.push_back(0);
    }
  }

  const std::size_t channels = grid.size(), nModelAz = axes.azimuth_deg.size();
  std::vector<double> values(channels * ni * nv * nModelAz);
  for (std::size_t i = 0; i < ni; ++i) {
    for (std::size_t v = 0; v < nv; ++v) {
      for (std::size_t a = 0; a < nModelAz; ++a) {
        const std::size_t base = ((i * nv + v) * na + azimuthSource[a]) * nw;
        std::vector<double> spectrum(grid4.begin() + base, grid4.begin() + base + nw);
        const std::vector<double> sampled = TabulatedSpectrum(path, wavelengths, std::move(spectrum)).sampledOn(grid);
        for (std::size_t c = 0; c < channels; ++c) values[((c * ni + i) * nv + v) * nModelAz + a] = sampled[c];
      }
    }
  }
  return std::make_shared<TabulatedBrf>(path, std::move(axes), std::move(values), channels);
}

// Formula (7) from the table: trilinear in (θ_in, θ_out, φ) degrees.
double TabulatedBrf::evaluate(const BrfGeometry& g, std::size_t channel) const {
  const double zi = degreesFromRadians(std::atan2(g.sin_in, g.cos_in));
  const double zo = degreesFromRadians(std::atan2(g.sin_out, g.cos_out));
  double phi = degreesFromRadians(std::atan2(g.sin_phi, g.cos_phi));
  if (phi < 0) phi += 360;
  if (axes_.mirror && phi > 180) phi = 360 - phi;
  const std::size_t ni = axes_.incidence_deg.size(), nv = axes_.view_deg.size(), na = axes_.azimuth_deg.size();
  const auto [i, wi] = locate(axes_.incidence_deg, zi);
  const auto [v, wv] = locate(axes_.view_deg, zo);
  const auto [a, wa] = locate(axes_.azimuth_deg, phi);
  const double* t = &values_[channel * ni * nv * na];
  const auto at = [&, i = i, v = v, a = a](std::size_t di, std::size_t dv, std::size_t da) {
    const std::size_t ii = std::min(i + di, ni - 1), vv = std::min(v + dv, nv - 1), aa = std::min(a + da, na - 1);
    return t[(ii * nv + vv) * na + aa];
  };
  double sum = 0;
  for (int di = 0; di < 2; ++di) {
    for (int dv = 0; dv < 2; ++dv) {
      for (int da = 0; da < 2; ++da) {
        sum += (di ? wi : 1 - wi) * (dv ? wv : 1 - wv) * (da ? wa : 1 - wa) * at(di, dv, da);
      }
    }
  }
  return sum;
}

std::vector<double> TabulatedBrf::parameterKey(std::size_t channel) const {
  const std::size_t n = axes_.incidence_deg.size() * axes_.view_deg.size() * axes_.azimuth_deg.size();
  return std::vector<double>(values_.begin() + channel * n, values_.begin() + (channel + 1) * n);
}

std::shared_ptr<const ReflectanceModel> readTabulatedBrf(const JsonReader& item, const SpectralGrid& grid,
                                                         const FileSource& files) {
  const std::string file = files.resolve(item.string("file"));
  const std::string beyond = item.string("zenith_beyond_table", "error");
  if (beyond != "error" && beyond != "clamp") item.fail("zenith_beyond_table", "\"error\" or \"clamp\"");
  try {
    return TabulatedBrf::fromCsvTable(parseCsvTable(files.text(file, "tabulated BRF"), file), grid, beyond == "clamp");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", item.where("file"), e.what()));
  }
}

}  // namespace plenoscene
