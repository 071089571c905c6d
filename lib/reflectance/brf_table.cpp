#include "reflectance/brf_table.h"

#include "core/units.h"
#include "reflectance/directional_model.h"

#include <fmt/format.h>

#include <cmath>

namespace plenoscene {
namespace {

std::vector<double> viewZeniths(double step_deg) {
  std::vector<double> zeniths;
  for (int v = 0; v * step_deg < 90 - 1e-9; ++v) zeniths.push_back(v * step_deg);
  zeniths.push_back(90);
  return zeniths;
}

}  // namespace

double brfAt(const ReflectanceModel& model, double incidence_deg, double view_deg, double azimuth_deg,
             std::size_t channel) {
  const auto [in, out] = directionsFromAngles(radiansFromDegrees(incidence_deg), radiansFromDegrees(view_deg),
                                              radiansFromDegrees(azimuth_deg));
  return model.brf(in, out, channel);
}

std::string brfTableText(const ReflectanceModel& model, const SpectralGrid& grid, const BrfTableAngles& angles,
                         const std::string& label) {
  std::string csv = "# plenoscene brf: " + label + "; BRF = pi * BRDF; relative azimuth 0 = backscatter\n";
  csv += "incidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf\n";
  const int azimuths = static_cast<int>(std::ceil(360 / angles.azimuthStep_deg - 1e-9));
  for (const double zi : angles.incidence_deg) {
    for (const double zo : viewZeniths(angles.viewStep_deg)) {
      for (int a = 0; a < azimuths; ++a) {
        const double phi = a * angles.azimuthStep_deg;
        for (std::size_t c = 0; c < grid.size(); ++c) {
          csv +=
              fmt::format("{:g},{:g},{:g},{:g},{:.6g}\n", zi, zo, phi, grid[c].centre_nm, brfAt(model, zi, zo, phi, c));
        }
      }
    }
  }
  return csv;
}

}  // namespace plenoscene
