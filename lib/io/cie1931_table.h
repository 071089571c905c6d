// The CIE 1931 2° standard colorimetric observer: colour-matching functions x̄, ȳ, z̄ at
// 360–830 nm in 5 nm steps, compiled into the library. Generated from
// assets/data/colour/cie1931_2deg_xyz_5nm.csv (source and licence in assets/data/README.md)
// by assets/data/make_cie1931_table.py.
#pragma once

#include <array>
#include <cstddef>

namespace plenoscene::cie1931 {

constexpr double kFirstWavelength_nm = 360;
constexpr double kStep_nm = 5;
constexpr std::size_t kSampleCount = 95;  // 360, 365, ..., 830 nm

// kColourMatching[i] = {x̄, ȳ, z̄} at kFirstWavelength_nm + i·kStep_nm.
extern const std::array<std::array<double, 3>, kSampleCount> kColourMatching;

}  // namespace plenoscene::cie1931
