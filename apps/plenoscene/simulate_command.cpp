#include "commands.h"

#include "simulate/simulation.h"

#include <fmt/format.h>

#include <memory>

namespace plenoscene::cli {

std::function<void()> addSimulateCommand(CLI::App& app) {
  struct Arguments {
    std::string scene;
    std::string output = "results";
    bool quiet = false;
    bool noPreviews = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command =
      app.add_subcommand("simulate",
                         "Irradiance, outgoing radiance and the light-field store of a scene (formulas 1-13)");
  command->add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  command->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  addQuietFlag(command, args->quiet);
  command->add_flag("--no-previews", args->noPreviews, "Skip the PNG previews");
  return [command, args] {
    if (!command->parsed()) return;
    SimulateOptions options;
    options.showProgress = !args->quiet;
    options.writePreviews = !args->noPreviews;
    const nlohmann::json report = runSimulate(args->scene, args->output, options);
    if (args->quiet) return;
    fmt::print(stderr, "simulate: {} facets, {} rays in {:.3f} s; results in {}/\n",
               report["scene"]["facets"].get<std::size_t>(), report["rays"]["total"].get<std::uint64_t>(),
               report["wall_seconds"].get<double>(), args->output);
  };
}

}  // namespace plenoscene::cli
