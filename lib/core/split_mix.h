// SplitMix64's output function (Steele, Lea & Flood 2014): a well-mixed 64-bit hash, for
// seeds and per-facet rotations that must be the same on every platform.
#pragma once

#include <cstdint>

namespace plenoscene {

inline std::uint64_t splitMix64Hash(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace plenoscene
