#include "simulate/pipeline.h"

#include "simulate/standard_stages.h"

#include <algorithm>
#include <stdexcept>

namespace plenoscene {
namespace {

bool holds(const std::vector<Product>& products, Product p) {
  return std::find(products.begin(), products.end(), p) != products.end();
}

double tracedRays(const std::vector<StageStats>& parts) {
  double rays = 0;
  for (const StageStats& s : parts) rays += double(s.rays);
  return rays;
}

}  // namespace

const char* nameOf(Product product) {
  switch (product) {
    case Product::Tracer: return "tracer";
    case Product::Plan: return "plan";
    case Product::DirectIrradiance: return "E_dir";
    case Product::SkyIrradiance: return "E_sky";
    case Product::Background: return "E_bkg";
    case Product::IncidentIrradiance: return "E_in";
    case Product::OutgoingRadiance: return "outgoing radiance";
    case Product::ViewRadiance: return "L_o";
    case Product::Lobes: return "lobes";
    case Product::LobeError: return "lobe error";
    case Product::Sheets: return "sheets";
    case Product::SpectralBasis: return "spectral basis";
    case Product::BandFields: return "band fields";
  }
  return "?";
}

Pipeline Pipeline::standard() {
  Pipeline pipeline;
  for (auto& stage : standardStages()) pipeline.add(std::move(stage));
  return pipeline;
}

void Pipeline::add(std::unique_ptr<const Stage> stage) {
  for (Product p : stage->outputs()) {
    if (maker(p)) {
      throw std::logic_error("pipeline: stages '" + maker(p)->name() + "' and '" + stage->name() + "' both make " +
                             nameOf(p));
    }
  }
  stages_.push_back(std::move(stage));
}

const Stage* Pipeline::maker(Product product) const {
  for (const auto& stage : stages_) {
    if (holds(stage->outputs(), product)) return stage.get();
  }
  return nullptr;
}

std::vector<const Stage*> Pipeline::stagesFor(const std::vector<Product>& wanted, const RunState& run) const {
  // Products to make, found by walking each one's inputs back to what `run` holds.
  std::vector<Product> needed;
  std::vector<Product> pending = wanted;
  while (!pending.empty()) {
    const Product p = pending.back();
    pending.pop_back();
    if (holds(run.made, p) || holds(needed, p)) continue;
    const Stage* stage = maker(p);
    if (!stage) throw std::logic_error(std::string("pipeline: no stage makes ") + nameOf(p));
    needed.push_back(p);
    for (Product input : stage->inputs()) pending.push_back(input);
  }
  std::vector<const Stage*> order;  // in the order the stages were added
  for (const auto& stage : stages_) {
    const auto& out = stage->outputs();
    if (std::any_of(out.begin(), out.end(), [&](Product p) { return holds(needed, p); })) order.push_back(stage.get());
  }
  return order;
}

std::vector<RunProgress::Step> Pipeline::plannedSteps(const std::vector<Product>& wanted, const RunState& run) const {
  std::vector<RunProgress::Step> steps;
  for (const Stage* stage : stagesFor(wanted, run)) steps.push_back({stage->name(), stage->expectedWork(run)});
  return steps;
}

void Pipeline::run(RunState& run, const std::vector<Product>& wanted) const {
  for (const Stage* stage : stagesFor(wanted, run)) {
    for (Product input : stage->inputs()) {
      if (!holds(run.made, input)) {
        throw std::logic_error("pipeline: stage '" + stage->name() + "' runs before its input " + nameOf(input));
      }
    }
    std::vector<StageStats> parts;
    if (run.runProgress) run.runProgress->begin(stage->name(), stage->expectedWork(run));
    const StageStats measured = measuredStep(stage->name(), [&] { parts = stage->run(run); });
    if (run.runProgress) run.runProgress->end(std::max(stage->expectedWork(run), tracedRays(parts)));
    if (parts.size() == 1) {  // a stage's own time of its loops is kept
      StageStats& s = parts.front();
      if (s.name.empty()) s.name = measured.name;
      if (s.seconds == 0) s.seconds = measured.seconds;
      s.cpuSeconds = measured.cpuSeconds;
      s.residentMiB = measured.residentMiB;
    }
    run.stages.insert(run.stages.end(), parts.begin(), parts.end());
    for (Product p : stage->outputs()) run.made.push_back(p);
  }
}

}  // namespace plenoscene
