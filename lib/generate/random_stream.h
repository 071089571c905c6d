// A deterministic stream of uniform random numbers for the scene generator: SplitMix64
// (Steele, Lea & Flood 2014). The standard library's distributions are implementation-
// defined, so the generator draws its own numbers to give the same scene, byte for byte,
// for a seed on any platform.
#pragma once

#include "core/split_mix.h"

#include <cstdint>

namespace plenoscene {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ull;
    return splitMix64Hash(state_ - 0x9e3779b97f4a7c15ull);
  }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

}  // namespace plenoscene
