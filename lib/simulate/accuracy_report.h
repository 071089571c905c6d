// report.json "accuracy": the tolerance of accuracy.tolerance and, per effect, what its
// error control achieved (largest and RMS estimated error relative to each facet's
// reference, the share of facets above the effect's tolerance, rays and time), so a run
// says how accurate it is and what that cost (docs/accuracy.md).
#pragma once

#include "simulate/run_state.h"

#include <nlohmann/json.hpp>

namespace plenoscene {

nlohmann::json accuracyReport(const RunState& run);

}  // namespace plenoscene
