#include "commands.h"

#include "generate/town_scene.h"

#include <fmt/format.h>

#include <memory>

namespace plenoscene::cli {

std::function<void()> addGenerateCommand(CLI::App& app) {
  struct Arguments {
    std::string output = "town";
    TownSceneOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  TownSceneOptions& o = args->options;
  CLI::App* command = app.add_subcommand(
      "generate", "Write a procedural test scene (terrain, sports ground, buildings, trees) as OBJ + scene.json");
  command->add_option("-o,--output", args->output, "Output folder (scene.json and one OBJ per material)")
      ->capture_default_str();
  command->add_option("-n,--facets", o.town.facets, "Target facet count (the result is within a few %)")
      ->capture_default_str();
  command->add_option("--seed", o.town.seed, "Random seed: the same seed gives the same bytes")->capture_default_str();
  command->add_option("--site-size", o.town.siteSize_m, "Side of the square site, m")->capture_default_str();
  command->add_option("--relief", o.town.relief.amplitude_m, "Terrain relief amplitude, m (0: flat)")
      ->capture_default_str();
  command->add_option("--wavelengths", o.wavelengths_nm, "Channel wavelengths, nm (420-800)")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--rays", o.backgroundRays, "Background gathering rays per facet K")->capture_default_str();
  command->add_option("--bounces", o.bounces, "Background bounces (0: auto)")->capture_default_str();
  addQuietFlag(command, args->quiet);
  return [command, args] {
    if (!command->parsed()) return;
    const TownSceneSummary s = writeTownScene(args->output, args->options);
    if (args->quiet) return;
    fmt::print(stderr, "generate: {} facets (target {}), {} buildings, {} trees; {}\n", s.facets,
               args->options.town.facets, s.buildings, s.trees, s.scenePath);
  };
}

}  // namespace plenoscene::cli
