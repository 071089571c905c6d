// What a stage of the pipeline did and cost, for report.json.
#pragma once

#include <cstdint>
#include <string>

namespace plenoscene {

struct StageStats {
  std::string name;
  double seconds = 0;
  std::uint64_t rays = 0;         // visibility rays traced
  std::uint64_t raysSkipped = 0;  // rays not traced because their answer was known (see stage)
  std::string method;             // e.g. "shadow ray per lit facet", "gauss 6 x 30"
  double cpuSeconds = 0;          // processor time of all threads during the stage, when measured
  double residentMiB = 0;         // resident memory at the stage's end, when measured
  // The stage's own estimate of its error, when it has one (negative: none), and what it is.
  double errorEstimate = -1;
  std::string errorMeaning;  // e.g. "bound on further bounces, relative to E_in"
};

}  // namespace plenoscene
