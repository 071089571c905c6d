// plenoscene: spectral light field of 3D scenes for optical remote sensing.
#include "commands.h"
#include "core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"plenoscene: spectral light field of 3D scenes for optical remote sensing"};
  app.require_subcommand(1);
  const auto simulate = plenoscene::cli::addSimulateCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    simulate();
  } catch (const plenoscene::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
