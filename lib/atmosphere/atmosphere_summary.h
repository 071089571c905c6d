// What `plenoscene atmosphere` writes: per channel E0, τd, direct normal, direct horizontal
// and diffuse horizontal irradiance, and τu, L_path for one surface point and sensor
// (atmosphere.csv); the sky radiance on a 5° × 10° grid (sky_radiance.csv); PNG plots of the
// spectra and of the sky radiance seen from below (North up, East right). Files are
// written atomically.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/spectral_grid.h"

#include <string>
#include <vector>

namespace plenoscene {

struct AtmosphereSummaryRow {
  double wavelength_nm, fwhm_nm, E0, tau_d, directNormal, directHorizontal, diffuseHorizontal, tau_u, L_path;
};

// Diffuse horizontal irradiance is ∫ Ls cos θ dΩ of the model's sky (Gauss–Legendre 48 × 192),
// whatever the model.
std::vector<AtmosphereSummaryRow> summariseAtmosphere(const Atmosphere& atmosphere, const SpectralGrid& grid,
                                                      const Sun& sun, const Vec3d& surface_world_m,
                                                      const Vec3d& sensor_world_m);

// Writes the files into `directory` (created if missing) and returns their paths.
std::vector<std::string> writeAtmosphereSummary(const Atmosphere& atmosphere, const SpectralGrid& grid, const Sun& sun,
                                                const Vec3d& surface_world_m, const Vec3d& sensor_world_m,
                                                const std::string& directory);

}  // namespace plenoscene
