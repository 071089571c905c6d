// The subcommands of the `plenoscene` command; each registers its options on the app.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace plenoscene::cli {

// `-q, --quiet`, spelled and meaning the same on every command that writes files: nothing on
// stderr on success (no progress, no summary); warnings and errors still print.
inline void addQuietFlag(CLI::App* command, bool& quiet) {
  command->add_flag("-q,--quiet", quiet, "Nothing on stderr on success (no progress, no summary)");
}

// Adds `simulate` to the app; the returned function runs it once arguments are parsed.
std::function<void()> addSimulateCommand(CLI::App& app);

// Adds `brf` (evaluate a reflectance model on an angle grid; docs/reflectance.md).
std::function<void()> addBrfCommand(CLI::App& app);

// Adds `atmosphere` (spectra, path terms and sky of a scene's atmosphere; docs/atmosphere.md).
std::function<void()> addAtmosphereCommand(CLI::App& app);

// Adds `generate` (a procedural test scene of a chosen facet count; docs/scene-generator.md).
std::function<void()> addGenerateCommand(CLI::App& app);

// Adds `inspect` (summary of a light-field store; docs/store-format.md).
std::function<void()> addInspectCommand(CLI::App& app);

// Adds `query` (at-sensor radiance from a light-field store; docs/query.md).
std::function<void()> addQueryCommand(CLI::App& app);

// Adds `list` (the names of every family of models: BRF models, atmosphere models, ...).
std::function<void()> addListCommand(CLI::App& app);

// Adds `study` (accuracy against time: sweeps, CSV, plots, study.md; docs/accuracy.md).
std::function<void()> addStudyCommand(CLI::App& app);

}  // namespace plenoscene::cli
