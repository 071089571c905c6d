// τu and L_path of formula (14) tabulated by view zenith angle and sensor height above the
// surface point, e.g. from MODTRAN or libRadtran runs for one sun position; bilinear in
// (view zenith, height), each node's spectrum sampled on the grid. A height-0 row with
// τu = 1, L_path = 0 is implied when the table starts above 0. Outside the table: an error.
#pragma once

#include "atmosphere/atmosphere.h"
#include "core/spectral_grid.h"
#include "io/csv_table.h"

#include <memory>
#include <string>
#include <utility>

namespace plenoscene {

class PathTable {
 public:
  // CSV with the header view_zenith_deg,sensor_height_m,wavelength_nm,tau_u,L_path_W_m2_sr_nm,
  // a full grid of (view zenith, height) pairs.
  static std::unique_ptr<PathTable> fromCsv(const std::string& path, const SpectralGrid& grid);
  // The same from a table already read (its `file` names it).
  static std::unique_ptr<PathTable> fromCsvTable(const CsvTable& table, const SpectralGrid& grid);

  // Throws InputError outside the tabulated zenith or height range.
  PathTerms at(double viewZenith_rad, double height_m) const;
  std::string source() const { return source_; }
  std::pair<double, double> zenithRange_rad() const { return {zenith_rad_.front(), zenith_rad_.back()}; }

 private:
  std::string source_;
  std::vector<double> zenith_rad_, height_m_;
  std::vector<std::vector<double>> tau_, L_;  // [zenith · heights + height][channel]
};

}  // namespace plenoscene
