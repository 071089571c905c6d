// plenoscene: spectral light field of 3D scenes for optical remote sensing.
#include "commands.h"
#include "core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"plenoscene: spectral light field of 3D scenes for optical remote sensing"};
  app.require_subcommand(1);
  // Each subcommand registers its options and returns what runs it once parsed.
  const std::vector<std::function<void()>> commands{
      plenoscene::cli::addSimulateCommand(app),   plenoscene::cli::addBrfCommand(app),
      plenoscene::cli::addAtmosphereCommand(app), plenoscene::cli::addInspectCommand(app),
      plenoscene::cli::addQueryCommand(app),      plenoscene::cli::addStudyCommand(app),
      plenoscene::cli::addGenerateCommand(app),   plenoscene::cli::addListCommand(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& run : commands) run();
  } catch (const plenoscene::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
