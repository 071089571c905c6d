// A sky rule that is not a product: the N directions of the cosine-weighted Fibonacci
// lattice (cosine_weighted_lattice.h), each weighted π/N, so that Σ w_k V_k Ls(ω_k)
// estimates formula (5) with nodes spread evenly in projected solid angle. A visibility
// edge then costs an error that falls faster with N than a product rule's, whose nodes
// line up along rings (docs/accuracy.md). Its nodes form no zenith × azimuth grid, so
// SkyQuadrature::nearestNode does not apply: it serves E_sky (computeSkyIrradiance
// without a SkyVisibility) and the study, not the outgoing radiance (13).
#pragma once

#include "irradiance/sky_quadrature.h"

namespace plenoscene {

SkyQuadrature makeFibonacciSkyQuadrature(int directions);

}  // namespace plenoscene
