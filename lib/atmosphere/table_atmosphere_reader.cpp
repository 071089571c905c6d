#include "atmosphere/table_atmosphere_reader.h"

#include "atmosphere/gridded_sky.h"
#include "atmosphere/isotropic_sky.h"
#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"

#include <fmt/format.h>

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

DirectTransmittanceTable readDirectTransmittance(const JsonReader& a, const std::vector<double>& wavelengths,
                                                 const SpectralGrid& grid) {
  DirectTransmittanceTable table;
  if (!a.isObject("tau_d")) {
    table.sunZenith_rad = {0.0};
    const std::vector<double> tau = a.nonNegativeNumbers("tau_d", wavelengths.size());
    for (double t : tau) {
      if (t > 1) a.fail("tau_d", "transmittances in [0, 1]");
    }
    table.perChannel.push_back(sampled(a, "tau_d", wavelengths, tau, grid));
    return table;
  }
  const JsonReader t = a.object("tau_d");
  const std::vector<double> zenith_deg = t.numbers("sun_zenith_deg");
  for (std::size_t i = 0; i < zenith_deg.size(); ++i) {
    if (zenith_deg[i] < 0 || zenith_deg[i] > 90 || (i > 0 && zenith_deg[i] <= zenith_deg[i - 1])) {
      t.fail("sun_zenith_deg", "increasing angles in [0, 90]");
    }
  }
  const auto rows = t.rows("values", zenith_deg.size(), wavelengths.size(), true);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    table.perChannel.push_back(sampled(t, fmt::format("values/{}", i), wavelengths, rows[i], grid));
    for (double tau : rows[i]) {
      if (tau > 1) t.fail("values", "transmittances in [0, 1]");
    }
  }
  table.sunZenith_rad = radians(zenith_deg);
  t.finish();
  return table;
}

std::unique_ptr<SkyRadiance> readSky(const JsonReader& a, const std::vector<double>& wavelengths,
                                     const SpectralGrid& grid) {
  const JsonReader s = a.object("sky_radiance");
  const bool belowHorizonToo = s.boolean("below_horizon", false);
  if (s.has("isotropic")) {
    auto sky = std::make_unique<IsotropicSky>(
        sampled(s, "isotropic", wavelengths, s.nonNegativeNumbers("isotropic", wavelengths.size()), grid),
        belowHorizonToo);
    s.finish();
    return sky;
  }
  if (belowHorizonToo) s.fail("below_horizon", "false for a gridded sky (extend zenith_deg past 90 instead)");
  const std::vector<double> zenith_deg = s.numbers("zenith_deg");
  const std::vector<double> azimuth_deg = s.numbers("azimuth_deg");
  const auto values = s.blocks("values", zenith_deg.size(), azimuth_deg.size(), wavelengths.size(), true);
  std::vector<std::vector<double>> perNode;
  for (std::size_t iz = 0; iz < values.size(); ++iz) {
    for (std::size_t ia = 0; ia < values[iz].size(); ++ia) {
      perNode.push_back(sampled(s, fmt::format("values/{}/{}", iz, ia), wavelengths, values[iz][ia], grid));
    }
  }
  s.finish();
  try {
    return std::make_unique<GriddedSky>(radians(zenith_deg), radians(azimuth_deg), std::move(perNode));
  } catch (const InputError& e) {
    throw InputError(s.whereSelf() + ": " + e.what());
  }
}

}  // namespace

std::unique_ptr<TableAtmosphere> readTableAtmosphere(const JsonReader& a, const SpectralGrid& grid) {
  a.string("model");
  const std::string source = a.string("source", "not stated");
  const std::vector<double> wavelengths = a.numbers("wavelengths_nm");
  std::vector<double> E0 = sampled(a, "E0", wavelengths, a.nonNegativeNumbers("E0", wavelengths.size()), grid);
  DirectTransmittanceTable tau_d = readDirectTransmittance(a, wavelengths, grid);
  std::unique_ptr<SkyRadiance> sky = readSky(a, wavelengths, grid);
  a.finish();
  return std::make_unique<TableAtmosphere>(source, std::move(E0), std::move(tau_d), std::move(sky));
}

}  // namespace plenoscene
