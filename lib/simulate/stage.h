// One stage of a run: what it needs, what it makes, and the work that makes it. The
// pipeline (simulate/pipeline.h) runs the stages a caller's products need, in order.
#pragma once

#include "core/process_usage.h"
#include "core/stage_stats.h"
#include "core/wall_clock.h"
#include "simulate/product.h"
#include "simulate/run_state.h"

#include <chrono>
#include <string>
#include <vector>

namespace plenoscene {

// A stage's record with its name only; the pipeline adds time and memory.
inline StageStats stageRecord(const std::string& name) {
  StageStats stats;
  stats.name = name;
  return stats;
}

// Runs `work` and returns its record: wall and processor time, resident memory after it.
template <class Work>
StageStats measuredStep(const std::string& name, Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  work();
  StageStats stats = stageRecord(name);
  stats.seconds = secondsSince(start);
  stats.cpuSeconds = processCpuSeconds() - cpu0;
  stats.residentMiB = residentMemory_MiB();
  return stats;
}

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  virtual std::vector<Product> inputs() const = 0;
  virtual std::vector<Product> outputs() const = 0;
  // Makes the outputs from the inputs in `run`, on the work range `run.facets` where the
  // stage's items are facets. Returns what it did: one entry, or one per part of the stage
  // that the report lists apart; the pipeline adds the time, processor time and memory of
  // a stage that returns one entry.
  virtual std::vector<StageStats> run(RunState& run) const = 0;
  // The work the stage expects, in ray equivalents, for the whole run's progress line
  // (core/run_progress.h): the rays it may trace, and its other work counted at the cost of
  // a traced ray (about 0.2 µs of processor time; the stages' rules are ratios measured on
  // the default scene and a generated town). Asked before the run and again when the stage
  // starts, when what it depends on (the planner's lists) is known. By default, one per facet.
  virtual double expectedWork(const RunState& run) const { return double(run.scene.facets.size()); }
};

}  // namespace plenoscene
