// libRadtran uvspec standard output (libRadtran user guide, "Output from uvspec"; layouts
// in NOTES.md §5.2), read directly:
//   - one line per wavelength: lambda edir edn eup uavgdir uavgdn uavgup (disort family) or
//     lambda edir edn eup uavg (twostr, rodents);
//   - with umu only: the 7 columns followed by umu(i) u0u(i) pairs;
//   - with umu and phi: per wavelength the 7-column line, a line of phi values, then one
//     line per umu: umu u0u uu(phi_0) … uu(phi_m).
// Values are in the units of the run's solar source file (mW m⁻² nm⁻¹ for libRadtran's).
#pragma once

#include <string>
#include <vector>

namespace plenoscene {

struct LibradtranSpectrum {
  double wavelength_nm = 0;
  double edir = 0, edn = 0, eup = 0;    // direct horizontal, diffuse down, diffuse up
  std::vector<double> umu;              // cosines of the polar angle (< 0: looking up, downwelling)
  std::vector<double> u0u;              // azimuthally averaged radiance per umu
  std::vector<double> phi_deg;          // libRadtran sensor azimuths (empty: umu only)
  std::vector<std::vector<double>> uu;  // [umu][phi]
};

// Throws InputError naming file and line for a layout it does not recognise.
std::vector<LibradtranSpectrum> readLibradtranOutput(const std::string& path);

// The same from the text of a file; `file` names it in messages.
std::vector<LibradtranSpectrum> parseLibradtranOutput(const std::string& contents, const std::string& file);

}  // namespace plenoscene
