// The store's radiance sheets (lightfield/surface_sheets.h) from the facets: the facets
// whose centroid lies in one voxel are clustered greedily, each joining the first sheet
// whose first facet (its seed) agrees with it, and otherwise starting a new one. A facet
// i agrees with a seed s when they share the material, both face the sun or neither does,
// and on every channel
//   |F_i − F_s| · τd E0 · max(cos θs'_i, cos θs'_s, 0) ≤ δ/2 · ref_i   (the direct sun, formula 2)
//   |E_d,i − E_d,s|                                  ≤ δ/2 · ref_i   (E_sky + E_bkg)
// with ref_i = max(E_in,i, 5 % of an open horizontal facet's E_in), δ the sheet tolerance;
// for a directional BRF their normals also lie within 5°, since its diffuse lobe turns with
// the normal. A sheet's lit fraction and diffuse lobe are the area-weighted means of its
// facets', each within δ/2 of the seed's, so the radiance a query evaluates on a facet is
// off its own formula (13) by about δ·ρ/π·ref_i at most in the diffuse light and the sun
// (plus the lobe's fit of the diffuse part); the sun's directional shape is exact. Shadow
// edges and silhouettes stay as sharp as the mesh: the triangles are kept as they are.
#pragma once

#include "lightfield/spherical_harmonics_basis.h"
#include "lightfield/surface_sheets.h"
#include "radiance/outgoing_radiance.h"

namespace plenoscene {

// The largest angle between the normals of one sheet of a directional BRF.
inline constexpr double kSheetNormalSpread_deg = 5;

SurfaceSheets buildSurfaceSheets(const Scene& scene, const OutgoingRadiance& radiance,
                                 const SphericalHarmonicsBasis& basis, double voxelSize_m, double tolerance);

}  // namespace plenoscene
