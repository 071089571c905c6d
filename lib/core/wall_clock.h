// Wall time of a stage, for timings in reports and studies (steady clock: never jumps).
#pragma once

#include <chrono>

namespace plenoscene {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace plenoscene
