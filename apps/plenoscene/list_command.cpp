// `plenoscene list`: every family of models chosen by name in an input (the registries,
// docs/design.md "Registries"), where its names are given, each name and what it is.
#include "commands.h"

#include "atmosphere/atmosphere_models.h"
#include "core/quadrature_rules.h"
#include "io/image_writers.h"
#include "lightfield/lobe_bases.h"
#include "query/camera_models.h"
#include "reflectance/brf_models.h"
#include "scene/background_estimators.h"
#include "scene/geometry_types.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene::cli {
namespace {

template <class T>
void print(const Registry<T>& registry) {
  std::size_t width = 0;
  for (const auto& e : registry.entries()) width = std::max(width, e.name.size());
  fmt::print("{} ({})\n", registry.family(), registry.usage());
  for (const auto& e : registry.entries()) fmt::print("  {:<{}}  {}\n", e.name, width, e.doc);
}

}  // namespace

std::function<void()> addListCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "list",
      "The names each family of models accepts (BRF models, atmosphere models, cameras, ...), with what each is");
  return [command] {
    if (!command->parsed()) return;
    print(brfModels());
    print(atmosphereModels());
    print(geometryTypes());
    print(skyRules());
    print(backgroundEstimators());
    print(lobeBases());
    print(cameraModels());
    print(imageWriters());
  };
}

}  // namespace plenoscene::cli
