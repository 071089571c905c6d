#include "atmosphere/table_atmosphere_reader.h"

#include "atmosphere/builtin_tables.h"
#include "atmosphere/gridded_sky.h"
#include "atmosphere/isotropic_sky.h"
#include "atmosphere/libradtran_output.h"
#include "atmosphere/solar_geometry.h"
#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"
#include "io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace plenoscene {
namespace {

std::vector<double> sampled(const JsonReader& r, const std::string& key, const std::vector<double>& wavelengths,
                            const std::vector<double>& values, const SpectralGrid& grid) {
  return TabulatedSpectrum(r.where(key), wavelengths, values).sampledOn(grid);
}

std::vector<double> radians(const std::vector<double>& degrees) {
  std::vector<double> r;
  for (double d : degrees) r.push_back(radiansFromDegrees(d));
  return r;
}

// What the parts of one table atmosphere share while it is read.
struct Context {
  const JsonReader& a;
  const SpectralGrid& grid;
  const Sun& sun;
  const FileSource& files;
  double distanceFactor = 1;
  std::vector<double> wavelengths() const { return a.numbers("wavelengths_nm"); }  // inline parts only
  std::string file(const JsonReader& r, const std::string& key) const { return files.resolve(r.string(key)); }
  CsvTable csv(const std::string& file) const { return parseCsvTable(files.text(file, "CSV"), file); }
};

// libRadtran values are in the units of the run's solar file.
double libradtranUnit(const JsonReader& r) {
  const std::string unit = r.string("unit", "mW m-2 nm-1");
  if (unit == "mW m-2 nm-1") return 1e-3;
  if (unit == "W m-2 nm-1") return 1.0;
  r.fail("unit", "\"mW m-2 nm-1\" or \"W m-2 nm-1\" (radiances per sr)");
}

std::vector<LibradtranSpectrum> readLibradtran(const Context& ctx, const JsonReader& r) {
  try {
    const std::string file = ctx.file(r, "libradtran");
    return parseLibradtranOutput(ctx.files.text(file, "uvspec output"), file);
  } catch (const InputError& e) {
    throw InputError(r.where("libradtran") + ": " + e.what());
  }
}

TabulatedSpectrum readE0(const Context& ctx) {
  const JsonReader& a = ctx.a;
  if (!a.isObject("E0")) {
    const std::vector<double> w = ctx.wavelengths();
    return TabulatedSpectrum(a.where("E0"), w, a.nonNegativeNumbers("E0", w.size()));
  }
  const JsonReader e = a.object("E0");
  if (e.has("file") == e.has("builtin")) e.fail("file", "exactly one of \"file\" (CSV) or \"builtin\"");
  if (e.has("builtin")) {
    const std::string name = e.string("builtin");
    e.finish();
    if (name == "gueymard2004") {
      return TabulatedSpectrum("Gueymard (2004) E0", builtin::kGueymard2004_wavelength_nm, builtin::kGueymard2004_E0);
    }
    if (name == "astm_g173")
      return TabulatedSpectrum("ASTM G173 E0", builtin::kAstmG173_wavelength_nm, builtin::kAstmG173_E0);
    e.fail("builtin", "\"gueymard2004\" or \"astm_g173\"");
  }
  const std::string path = ctx.file(e, "file");
  e.finish();
  const CsvTable t = ctx.csv(path);
  t.requireHeader({"wavelength_nm", "E0_W_m2_nm"});
  std::vector<double> w, v;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][1] < 0) throw InputError(fmt::format("{}:{}: E0 must be >= 0", path, t.lineOfRow[r]));
    w.push_back(t.rows[r][0]);
    v.push_back(t.rows[r][1]);
  }
  return TabulatedSpectrum(path, w, v);
}

DirectTransmittanceTable readDirectTransmittance(const Context& ctx, const TabulatedSpectrum& E0) {
  const JsonReader& a = ctx.a;
  DirectTransmittanceTable table;
  if (!a.isObject("tau_d")) {
    const std::vector<double> wavelengths = ctx.wavelengths();
    table.sunZenith_rad = {0.0};
    const std::vector<double> tau = a.nonNegativeNumbers("tau_d", wavelengths.size());
    for (double t : tau) {
      if (t > 1) a.fail("tau_d", "transmittances in [0, 1]");
    }
    table.perChannel.push_back(sampled(a, "tau_d", wavelengths, tau, ctx.grid));
    return table;
  }
  const JsonReader t = a.object("tau_d");
  if (t.has("file")) {
    // CSV: sun_zenith_deg,wavelength_nm,tau_d; linear in sun zenith as the inline form.
    const std::string path = ctx.file(t, "file");
    t.finish();
    const CsvTable csv = ctx.csv(path);
    csv.requireHeader({"sun_zenith_deg", "wavelength_nm", "tau_d"});
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      if (csv.rows[r][0] < 0 || csv.rows[r][0] > 90 || csv.rows[r][2] < 0 || csv.rows[r][2] > 1) {
        throw InputError(
            fmt::format("{}:{}: expected sun_zenith_deg in [0, 90] and tau_d in [0, 1]", path, csv.lineOfRow[r]));
      }
    }
    for (const auto& [key, g] : groupByKeys(csv, 2, 1)) {
      table.sunZenith_rad.push_back(radiansFromDegrees(key[0]));
      table.perChannel.push_back(
          TabulatedSpectrum(fmt::format("{} (sun zenith {} deg)", path, key[0]), g.wavelengths_nm, g.values[0])
              .sampledOn(ctx.grid));
    }
    return table;
  }
  if (t.has("libradtran")) {
    // τd = edir / (E0 · D · cos θs): edir is the direct irradiance on the horizontal plane.
    const std::vector<LibradtranSpectrum> spectra = readLibradtran(ctx, t);
    const double unit = libradtranUnit(t);
    const double zenith_deg = t.numberInRange("sun_zenith_deg", 0, 89.99);
    t.finish();
    if (ctx.sun.zenith_rad < kPi / 2 && std::abs(degreesFromRadians(ctx.sun.zenith_rad) - zenith_deg) > 0.01) {
      throw InputError(fmt::format("{}: the uvspec run is for sun zenith {} deg but /sun gives {:.4f} deg",
                                   t.where("sun_zenith_deg"), zenith_deg, degreesFromRadians(ctx.sun.zenith_rad)));
    }
    std::vector<double> w, tau;
    for (const LibradtranSpectrum& s : spectra) {
      const double e0 = E0.at(s.wavelength_nm) * ctx.distanceFactor;
      w.push_back(s.wavelength_nm);
      tau.push_back(e0 > 0 ? std::clamp(s.edir * unit / (e0 * std::cos(radiansFromDegrees(zenith_deg))), 0.0, 1.0)
                           : 0.0);
    }
    table.sunZenith_rad = {radiansFromDegrees(zenith_deg)};
    table.perChannel.push_back(TabulatedSpectrum(t.where("libradtran"), w, tau).sampledOn(ctx.grid));
    return table;
  }
  const std::vector<double> wavelengths = ctx.wavelengths();
  const std::vector<double> zenith_deg = t.numbers("sun_zenith_deg");
  for (std::size_t i = 0; i < zenith_deg.size(); ++i) {
    if (zenith_deg[i] < 0 || zenith_deg[i] > 90 || (i > 0 && zenith_deg[i] <= zenith_deg[i - 1])) {
      t.fail("sun_zenith_deg", "increasing angles in [0, 90]");
    }
  }
  const auto rows = t.rows("values", zenith_deg.size(), wavelengths.size(), true);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    table.perChannel.push_back(sampled(t, fmt::format("values/{}", i), wavelengths, rows[i], ctx.grid));
    for (double tau : rows[i]) {
      if (tau > 1) t.fail("values", "transmittances in [0, 1]");
    }
  }
  table.sunZenith_rad = radians(zenith_deg);
  t.finish();
  return table;
}

std::unique_ptr<SkyRadiance> gridded(const JsonReader& s, std::vector<double> zenith_rad,
                                     std::vector<double> azimuth_rad, std::vector<std::vector<double>> perNode) {
  try {
    return std::make_unique<GriddedSky>(std::move(zenith_rad), std::move(azimuth_rad), std::move(perNode));
  } catch (const InputError& e) {
    throw InputError(s.whereSelf() + ": " + e.what());
  }
}

// Sky radiance from uvspec radiance blocks (umu < 0 looks up). libRadtran azimuths run
// S = 0, W = 90, N = 180, E = 270, so world φ = φ_sun − (phi − phi0): the sky turns with
// the scene's sun (1-D solvers depend on phi − phi0 only).
std::unique_ptr<SkyRadiance> libradtranSky(const Context& ctx, const JsonReader& s) {
  const std::vector<LibradtranSpectrum> spectra = readLibradtran(ctx, s);
  const double unit = libradtranUnit(s);
  const double phi0 = s.numberInRange("phi0_deg", -360, 360, 0);
  const bool extend = s.boolean("extend_to_horizon", true);
  s.finish();
  std::vector<double> w;
  for (const auto& sp : spectra) w.push_back(sp.wavelength_nm);
  const LibradtranSpectrum& first = spectra.front();
  if (first.umu.empty()) {  // irradiances only: an isotropic sky with the same diffuse irradiance
    std::vector<double> L;
    for (const auto& sp : spectra) L.push_back(std::max(0.0, sp.edn * unit / kPi));
    return std::make_unique<IsotropicSky>(TabulatedSpectrum(s.where("libradtran"), w, L).sampledOn(ctx.grid), false);
  }
  // Rows looking up, by increasing sky zenith angle acos(−umu).
  std::vector<std::size_t> up;
  for (std::size_t i = 0; i < first.umu.size(); ++i) {
    if (first.umu[i] < 0) up.push_back(i);
  }
  std::sort(up.begin(), up.end(), [&](std::size_t x, std::size_t y) { return first.umu[x] < first.umu[y]; });
  if (up.empty() || std::abs(first.umu[up.front()] + 1) > 1e-6) {
    s.fail("libradtran", "a uvspec run with umu = -1 (the zenith) among its umu < 0");
  }
  std::vector<double> zenith;
  for (std::size_t i : up) zenith.push_back(std::acos(-first.umu[i]));
  const bool addHorizon = extend && zenith.back() < kPi / 2 - 1e-9;
  if (addHorizon) zenith.push_back(kPi / 2);
  const std::size_t nPhi = std::max<std::size_t>(1, first.phi_deg.size());
  std::vector<std::pair<double, std::size_t>> azimuth;  // world azimuth, libRadtran column
  for (std::size_t j = 0; j < first.phi_deg.size(); ++j) {
    double a = ctx.sun.azimuth_rad - radiansFromDegrees(first.phi_deg[j] - phi0);
    a = std::fmod(a, 2 * kPi);
    if (a < 0) a += 2 * kPi;
    if (a >= 2 * kPi - 1e-12) a = 0;
    azimuth.push_back({a, j});
  }
  if (azimuth.empty()) azimuth.push_back({0.0, 0});
  std::sort(azimuth.begin(), azimuth.end());
  for (std::size_t j = 1; j < azimuth.size(); ++j) {
    if (azimuth[j].first - azimuth[j - 1].first < 1e-9) s.fail("libradtran", "distinct phi values modulo 360");
  }
  std::vector<std::vector<double>> perNode;
  for (std::size_t iz = 0; iz < zenith.size(); ++iz) {
    const std::size_t row = up[std::min(iz, up.size() - 1)];  // the horizon row repeats the last umu
    for (const auto& [a, column] : azimuth) {
      std::vector<double> L;
      for (const auto& sp : spectra) {
        if (sp.umu.size() != first.umu.size() || sp.uu.size() != first.uu.size() ||
            (!sp.uu.empty() && sp.uu[row].size() != nPhi)) {
          s.fail("libradtran", "the same umu and phi for every wavelength");
        }
        L.push_back(std::max(0.0, unit * (sp.uu.empty() ? sp.u0u[row] : sp.uu[row][column])));
      }
      perNode.push_back(TabulatedSpectrum(s.where("libradtran"), w, L).sampledOn(ctx.grid));
    }
  }
  std::vector<double> az;
  for (const auto& p : azimuth) az.push_back(p.first);
  return gridded(s, std::move(zenith), std::move(az), std::move(perNode));
}

std::unique_ptr<SkyRadiance> readSky(const Context& ctx) {
  const JsonReader s = ctx.a.object("sky_radiance");
  if (s.has("libradtran")) return libradtranSky(ctx, s);
  if (s.has("file")) {
    // CSV: zenith_deg,azimuth_deg,wavelength_nm,L_W_m2_sr_nm on a full grid.
    const std::string path = ctx.file(s, "file");
    s.finish();
    const CsvTable csv = ctx.csv(path);
    csv.requireHeader({"zenith_deg", "azimuth_deg", "wavelength_nm", "L_W_m2_sr_nm"});
    const auto groups = groupByKeys(csv, 3, 1);
    std::set<double> zs, as;
    for (const auto& [key, g] : groups) zs.insert(key[0]), as.insert(key[1]);
    if (groups.size() != zs.size() * as.size()) {
      throw InputError(fmt::format("{}: {} zeniths × {} azimuths need {} spectra, the file has {}", path, zs.size(),
                                   as.size(), zs.size() * as.size(), groups.size()));
    }
    std::vector<std::vector<double>> perNode;
    for (const auto& [key, g] : groups) {
      for (double v : g.values[0]) {
        if (v < 0) throw InputError(fmt::format("{}: negative radiance at zenith {} azimuth {}", path, key[0], key[1]));
      }
      perNode.push_back(TabulatedSpectrum(fmt::format("{} (zenith {} deg, azimuth {} deg)", path, key[0], key[1]),
                                          g.wavelengths_nm, g.values[0])
                            .sampledOn(ctx.grid));
    }
    return gridded(s, radians({zs.begin(), zs.end()}), radians({as.begin(), as.end()}), std::move(perNode));
  }
  const bool belowHorizonToo = s.boolean("below_horizon", false);
  if (s.has("isotropic")) {
    const std::vector<double> wavelengths = ctx.wavelengths();
    auto sky = std::make_unique<IsotropicSky>(sampled(s, "isotropic", wavelengths,
                                                      s.nonNegativeNumbers("isotropic", wavelengths.size()), ctx.grid),
                                              belowHorizonToo);
    s.finish();
    return sky;
  }
  if (belowHorizonToo) s.fail("below_horizon", "false for a gridded sky (extend zenith_deg past 90 instead)");
  const std::vector<double> wavelengths = ctx.wavelengths();
  const std::vector<double> zenith_deg = s.numbers("zenith_deg");
  const std::vector<double> azimuth_deg = s.numbers("azimuth_deg");
  const auto values = s.blocks("values", zenith_deg.size(), azimuth_deg.size(), wavelengths.size(), true);
  std::vector<std::vector<double>> perNode;
  for (std::size_t iz = 0; iz < values.size(); ++iz) {
    for (std::size_t ia = 0; ia < values[iz].size(); ++ia) {
      perNode.push_back(sampled(s, fmt::format("values/{}/{}", iz, ia), wavelengths, values[iz][ia], ctx.grid));
    }
  }
  s.finish();
  return gridded(s, radians(zenith_deg), radians(azimuth_deg), std::move(perNode));
}

}  // namespace

std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& a, const SpectralGrid& grid, const Sun& sun) {
  return readTableAtmosphere(a, grid, sun, DiskFiles(a.file()));
}

std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& a, const SpectralGrid& grid, const Sun& sun,
                                                     const FileSource& files) {
  a.string("model");
  Context ctx{a, grid, sun, files};
  const std::string source = a.string("source", "not stated");
  // E0 tables are at 1 AU; "day_of_year" scales them to the date (Spencer 1971).
  const long day = a.integer("day_of_year", 0, 366, 0);
  if (day > 0) ctx.distanceFactor = earthSunDistanceFactor(static_cast<int>(day));
  const TabulatedSpectrum E0table = readE0(ctx);
  std::vector<double> E0 = E0table.sampledOn(grid);
  for (double& e : E0) e *= ctx.distanceFactor;
  DirectTransmittanceTable tau_d = readDirectTransmittance(ctx, E0table);
  std::unique_ptr<SkyRadiance> sky = readSky(ctx);
  std::unique_ptr<PathTable> path;
  if (a.has("path")) {
    const JsonReader p = a.object("path");
    const std::string file = ctx.file(p, "file");
    p.finish();
    path = PathTable::fromCsvTable(ctx.csv(file), grid);
  }
  a.finish();
  return std::make_unique<TableAtmosphere>(source, std::move(E0), std::move(tau_d), std::move(sky), std::move(path),
                                           sun.zenith_rad);
}

std::shared_ptr<const Atmosphere> readTableAtmosphereModel(const JsonReader& a, const SpectralGrid& grid,
                                                           const Sun& sun, const FileSource& files) {
  auto table = readTableAtmosphere(a, grid, sun, files);
  if (sun.zenith_rad < kPi / 2) {  // check the table's sun-zenith range now
    try {
      table->directTransmittance(sun.zenith_rad);
    } catch (const InputError& e) {
      throw InputError(a.where("tau_d") + ": " + e.what() + " (the sun's zenith, /sun/zenith_deg)");
    }
  }
  return table;
}

}  // namespace plenoscene
