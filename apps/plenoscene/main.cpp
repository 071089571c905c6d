// plenoscene: spectral light field of 3D scenes for optical remote sensing.
#include "core/freed_memory_reuse.h"
#include "commands.h"
#include "core/build_revision.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "simulate/report.h"

#include <fmt/format.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace {

std::string versionText() {
  std::string text =
      fmt::format("plenoscene {} (git {})\n  CLI11 {}", PLENOSCENE_VERSION, plenoscene::buildRevision(), CLI11_VERSION);
  const nlohmann::json libraries = plenoscene::libraryVersions();
  for (const auto& [library, version] : libraries.items()) {
    text += fmt::format("\n  {} {}", library, version.get<std::string>());
  }
  return text;
}

// The first argument when it is neither an option nor a command: an error that names it and
// lists the commands (exit 2, a usage error).
bool isUnknownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->check_name(argv[1])) return false;
  }
  std::string names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  fmt::print(stderr, "error: unknown command \"{}\"; the commands are {} (plenoscene --help)\n", argv[1], names);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  CLI::App app{"plenoscene: spectral light field of 3D scenes for optical remote sensing"};
  app.require_subcommand(1);
  // Each subcommand registers its options and returns what runs it once parsed.
  const std::vector<std::function<void()>> commands{
      plenoscene::cli::addSimulateCommand(app),   plenoscene::cli::addBrfCommand(app),
      plenoscene::cli::addAtmosphereCommand(app), plenoscene::cli::addInspectCommand(app),
      plenoscene::cli::addQueryCommand(app),      plenoscene::cli::addStudyCommand(app),
      plenoscene::cli::addGenerateCommand(app),   plenoscene::cli::addListCommand(app),
  };
  app.set_version_flag("--version", versionText());
  bool force = false;
  app.add_flag("--force", force,
               "Run even where the least memory a step needs exceeds the memory available (docs/reliability.md)");
  // --threads before or after the command: CLI11 hands flags, not options with a value, on
  // to the parent, so every command carries the option too.
  std::size_t threads = 0;
  const auto addThreadsOption = [&threads](CLI::App* on) {
    on->add_option("--threads", threads, "Threads to compute with (default: every core)")->check(CLI::PositiveNumber);
  };
  addThreadsOption(&app);
  for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) addThreadsOption(command);
  app.fallthrough();  // --force may follow the command
  if (isUnknownCommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and --version exit 0; every usage error exits 2, whatever CLI11's own code.
    return app.exit(e) == 0 ? 0 : 2;
  }
  plenoscene::enforceMemoryBudget(!force);
  std::optional<tbb::global_control> threadCap;
  if (threads > 0) threadCap.emplace(tbb::global_control::max_allowed_parallelism, threads);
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
