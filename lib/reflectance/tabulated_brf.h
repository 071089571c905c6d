// A measured (or simulated) BRF given as a table over incidence zenith, view zenith,
// relative azimuth and wavelength, read from a CSV file (format in docs/reflectance.md §4):
//   # comment lines
//   incidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf
//   30,0,0,550,0.052
//   ...
// every combination of the distinct values of the first four columns once. Wavelengths are
// sampled onto the spectral grid like any spectrum (linear, Gaussian band averages, error
// outside); the angles are interpolated trilinearly (linear in degrees on each axis).
// Relative azimuth φ = 0 is backscatter; a table whose azimuths stop at 180° is taken as
// mirror-symmetric about the principal plane (φ and 360° − φ alike), otherwise it wraps
// at 0/360°. The table must cover zeniths 0–90° on both axes (the model is asked about
// the whole hemisphere), unless clampZenith is set, which holds the edge values beyond it.
// The same CSV is what `plenoscene brf` writes, so its output can be read back.
// Shared read-only by every thread.
#pragma once

#include "io/file_source.h"

#include "core/spectral_grid.h"
#include "io/csv_table.h"
#include "reflectance/directional_model.h"

#include <string>

namespace plenoscene {

class JsonReader;

class TabulatedBrf final : public DirectionalModel {
 public:
  // Throws InputError naming the file (and line) for a malformed or incomplete table.
  static std::shared_ptr<TabulatedBrf> fromCsv(const std::string& path, const SpectralGrid& grid, bool clampZenith);
  static std::shared_ptr<TabulatedBrf> fromCsvTable(const CsvTable& table, const SpectralGrid& grid, bool clampZenith);

  struct Axes {
    std::vector<double> incidence_deg;
    std::vector<double> view_deg;
    std::vector<double> azimuth_deg;  // increasing, spanning 0..180 (mirror) or 0..360 (wrap)
    bool mirror = false;
  };

  // `values[((c·ni + i)·nv + v)·na + a]` per channel c on the axes.
  TabulatedBrf(std::string source, Axes axes, std::vector<double> values, std::size_t channels);

  std::string name() const override { return "tabulated"; }
  const std::string& source() const { return source_; }
  const Axes& axes() const { return axes_; }

 protected:
  double evaluate(const BrfGeometry& g, std::size_t channel) const override;
  std::vector<double> parameterKey(std::size_t channel) const override;

 private:
  std::string source_;
  Axes axes_;
  std::vector<double> values_;
};

// The material object's keys of the scene file (docs/scene-format.md §5; brf_models.h).
std::shared_ptr<const ReflectanceModel> readTabulatedBrf(const JsonReader& material, const SpectralGrid& grid,
                                                         const FileSource& files);

}  // namespace plenoscene
