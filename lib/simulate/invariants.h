// Checks of what a stage made, where a result can go wrong: irradiance and radiance that
// are not finite or are negative, and an E_bkg above the effects planner's rigorous bound.
// A failed check raises NumericalError naming the stage, the field, the facet, the
// wavelength and the value, so that the case can be re-run alone.
#pragma once

#include "core/effect_bound.h"
#include "core/spectral_field.h"
#include "core/work_range.h"
#include "lightfield/surface_sheets.h"
#include "lightfield/voxel_lobes.h"

#include <string>

namespace plenoscene {

// Every value of `field` on the facets of `facets` is finite and >= 0.
void requireFiniteNonNegative(const std::string& stage, const SpectralField& field, WorkRange facets);

// E_bkg on the facets of `facets` is at most the bound's absolute value: by 1e-3 relative
// plus `noiseMargin` standard errors of E_bkg_stderr (a Monte Carlo estimate may exceed
// the mean it estimates). Checked only for a rigorous bound.
void requireWithinBound(const std::string& stage, const SpectralField& E_bkg, const SpectralField& E_bkg_stderr,
                        const EffectBound& bound, double noiseMargin, WorkRange facets);

// Every coefficient of every lobe is finite (lobe coefficients may be negative).
void requireFiniteLobes(const std::string& stage, const VoxelLobes& lobes);
// The sheets' lit fractions in [0, 1] and their diffuse lobes finite.
void requireFiniteSheets(const std::string& stage, const SurfaceSheets& sheets);

}  // namespace plenoscene
