#include "commands.h"

#include "study/study.h"

#include <fmt/format.h>

#include <memory>

namespace plenoscene::cli {

std::function<void()> addStudyCommand(CLI::App& app) {
  struct Arguments {
    std::string scene;
    std::string output = "study";
    bool quick = false;
    bool quiet = false;
    std::vector<std::string> sweeps;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command =
      app.add_subcommand("study",
                         "What each accuracy setting costs in time and buys in error: sweeps, CSV, plots, study.md "
                         "(docs/accuracy.md)");
  command->add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  command->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  command->add_flag("--quick", args->quick, "Fewer and smaller settings (seconds, for tests)");
  command->add_option("--sweeps", args->sweeps, "Only these sweeps, comma-separated (default: every one)")
      ->delimiter(',')
      ->check(CLI::IsMember(kStudySweeps));
  addQuietFlag(command, args->quiet);
  return [command, args] {
    if (!command->parsed()) return;
    StudyOptions options;
    options.quick = args->quick;
    options.showProgress = !args->quiet;
    options.sweeps = args->sweeps;
    const StudyResult result = runStudy(args->scene, args->output, options);
    if (args->quiet) return;
    fmt::print(stderr, "study: {} files in {}/ ({:.1f} s); report {}/study.md\n", result.files.size(), args->output,
               result.seconds, args->output);
  };
}

}  // namespace plenoscene::cli
