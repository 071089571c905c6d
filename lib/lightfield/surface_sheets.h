// The surface inside the voxels, as the store keeps it next to the voxel lobes: the
// mesh's triangles (local frame, as the simulation traced them), each belonging to one
// radiance sheet, and per sheet what formula (13) needs to be evaluated at query time:
//   Lo(ω) = ρ_m(ω_sun, ω)/π · F · τd E0 · max(0, n_t·ω_sun)     (the sun, exact)
//         + Σ_k d_k(λ) Y_k(ω)                                   (all other light, a lobe)
// with the material m of the sheet, its lit fraction F (formula 2, area-averaged), the
// beam τd E0 of the store's sun, the normal n_t of the triangle the ray meets, and the
// sheet's diffuse lobe d (real spherical harmonics, lightfield/spherical_harmonics_basis.h)
// of the light that is not the direct sun on the facets themselves. A sheet is a cluster
// of the facets whose centroid lies in one voxel and that agree, within the store's sheet
// tolerance, on material, lit fraction and diffuse light (store/sheet_builder.h).
#pragma once

#include "core/direction.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct SurfaceSheets {
  std::size_t channels = 0;
  int order = 0;                 // SH degree of the diffuse lobes
  std::size_t coefficients = 0;  // (order + 1)²
  double tolerance = 0;          // sheet tolerance: the clustering's bound, relative to E_in

  // Per sheet.
  std::vector<std::array<std::int32_t, 3>> voxel;  // the voxel holding its facets' centroids
  std::vector<Vec3f> centroid_m;                   // area-weighted centroid of its facets, local frame
  std::vector<Vec3f> normal;                       // unit, area-weighted mean of its facets'
  std::vector<float> area_m2;
  std::vector<std::uint32_t> material;  // index into the store's materials
  std::vector<float> litFraction;       // F in [0, 1]
  std::vector<float> diffuse;           // [sheet · channels · coefficients + c · coefficients + k], W m-2 sr-1 nm-1

  // Per triangle: its corners (local frame, m) and its sheet.
  std::vector<std::array<Vec3f, 3>> triangles;
  std::vector<std::uint32_t> sheetOfTriangle;

  std::size_t size() const { return area_m2.size(); }
  const float* diffuseLobe(std::size_t sheet, std::size_t channel) const {
    return &diffuse[(sheet * channels + channel) * coefficients];
  }
};

}  // namespace plenoscene
