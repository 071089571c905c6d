// The irradiance of an open horizontal facet (nothing above it), per channel, W m⁻² nm⁻¹:
// the direct beam τd·E0·cos θs of formula (2) with F = 1, plus formula (5) with V = 1
// (open_sky_integral.h). Its 5 % is the floor
// below which accuracy.tolerance holds a facet's error in absolute terms (docs/accuracy.md).
#pragma once

#include "scene/scene.h"

#include <vector>

namespace plenoscene {

std::vector<double> openHorizontalIrradiance(const Scene& scene);

}  // namespace plenoscene
