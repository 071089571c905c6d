// The viridis colour map (van der Walt & Smith, matplotlib; perceptually uniform, CC0),
// as its 11 published stops at t = 0, 0.1, ..., 1, linear in between.
#pragma once

#include <array>
#include <cstdint>

namespace plenoscene {

std::array<std::uint8_t, 3> viridis(double t);  // t clamped to [0, 1]

}  // namespace plenoscene
