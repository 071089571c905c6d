// A reflectance model evaluated on an angle grid, as the CSV that TabulatedBrf reads
// (docs/reflectance.md §4): what `plenoscene brf` writes. With the default angles the table
// covers zeniths 0–90° on both axes, so it reads back as a tabulated BRF without options.
#pragma once

#include "core/spectral_grid.h"
#include "reflectance/reflectance_model.h"

#include <string>
#include <vector>

namespace plenoscene {

struct BrfTableAngles {
  std::vector<double> incidence_deg{0, 15, 30, 45, 60, 75, 90};
  double viewStep_deg = 5;      // view zeniths 0, step, …, and 90 always
  double azimuthStep_deg = 15;  // relative azimuths 0, step, … below 360 (the table wraps)
};

// BRF = π·BRDF (formula 7) at the geometry given in degrees; relative azimuth 0 = backscatter.
double brfAt(const ReflectanceModel& model, double incidence_deg, double view_deg, double azimuth_deg,
             std::size_t channel);

// The CSV text: a comment naming `label`, the header row, then one row per incidence, view
// zenith, azimuth and channel, BRF to 6 significant digits.
std::string brfTableText(const ReflectanceModel& model, const SpectralGrid& grid, const BrfTableAngles& angles,
                         const std::string& label);

}  // namespace plenoscene
