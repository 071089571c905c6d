// The pipeline of a run: the stages in the order of formula (1) to the store, each run
// once when a product a caller asks for needs it (docs/design.md, "The pipeline"). It
// asks the effects planner once (the planning stage), passes the parsed scene and every
// product in memory (RunState), records each stage's time, processor time, rays, memory and
// error estimate in RunState::stages, and checks the invariants of what each stage made
// (simulate/invariants.h), raising NumericalError naming the stage, facet and value.
#pragma once

#include "core/run_progress.h"
#include "simulate/run_state.h"
#include "simulate/stage.h"

#include <memory>
#include <vector>

namespace plenoscene {

class Pipeline {
 public:
  // Every stage of `plenoscene simulate`: tracer, planner, direct, sky, background,
  // incident, outgoing radiance, view radiance, lobes, lobe error.
  static Pipeline standard();

  // Adds a stage; its outputs must be made by no other stage.
  void add(std::unique_ptr<const Stage> stage);

  // The stages that make `wanted` from what `run` already holds, in order.
  std::vector<const Stage*> stagesFor(const std::vector<Product>& wanted, const RunState& run) const;

  // Those stages' names and expected work, for the run's progress line.
  std::vector<RunProgress::Step> plannedSteps(const std::vector<Product>& wanted, const RunState& run) const;

  // Runs those stages; products already in `run` are not made again. Each is a step of
  // run.runProgress when the caller gave one.
  void run(RunState& run, const std::vector<Product>& wanted) const;

 private:
  const Stage* maker(Product product) const;

  std::vector<std::unique_ptr<const Stage>> stages_;
};

}  // namespace plenoscene
