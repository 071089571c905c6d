// What many wavelengths cost, side by side in one run on a self-contained scene (the
// default scene unless one is given): `simulate` with the scene's own wavelengths, with a
// range of many (by default 420–2260 nm every 8.76 nm, 211 channels) and the store in its
// spectral basis, and with the same range and one lobe per channel
// (output.store.spectral_tolerance 0): wall time of the run and of the store's stages, file
// size, rank and residuals of the basis; each variant runs --repeat times in interleaved
// rounds and its fastest run counts. Then the many-channel store opened three ways —
// everything, one wavelength, one wavelength without the voxel lobes (as `query` opens a
// store with the surface) — with the time and the peak memory of each. Every step runs in a
// child process so that its peak memory is its own. Not a test: times depend on the machine.
#include "core/freed_memory_reuse.h"
#include "core/wall_clock.h"
#include "lightfield/lightfield_store.h"
#include "simulate/simulation.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

using namespace plenoscene;

namespace {

struct ChildCost {
  double seconds = 0;
  double peakMiB = 0;
};

// Runs `work` in a child process; its wall time and peak resident memory. Throws if it fails.
ChildCost inChild(const std::string& what, const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      work();
    } catch (const std::exception& e) {
      fmt::print(stderr, "bench_hyperspectral: {}: {}\n", what, e.what());
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(what + " failed");
  return {secondsSince(start), double(usage.ru_maxrss) / 1024.0};
}

struct RunRow {
  std::string label;
  std::size_t channels = 0;
  double wall = 0, store = 0, bytes = 0;
  nlohmann::json spectral;
};

RunRow simulateVariant(const std::string& label, const nlohmann::json& scene, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const std::string scenePath = (folder / "scene.json").string();
  std::ofstream(scenePath) << scene.dump(1);
  fmt::print(stderr, "bench_hyperspectral: simulate, {}\n", label);
  inChild(label, [&] { runSimulate(scenePath, folder.string(), {false, true}); });
  std::ifstream in(folder / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  RunRow row{label, 0, report.at("wall_seconds").get<double>(), 0,
             report.at("store").at("file_bytes").get<double>(), report.at("store").at("spectral_basis")};
  for (const auto& stage : report.at("stages")) {
    const std::string name = stage.at("name");
    if (name.rfind("store", 0) == 0 || name == "write lightfield.vdb") row.store += stage.at("seconds").get<double>();
  }
  row.channels = report.at("scene").at("wavelengths_nm").size();
  return row;
}

std::string residualText(const nlohmann::json& s) {
  if (s.at("rank").get<int>() == 0) return "per channel";
  return fmt::format("rank {}, voxels {:.2g} / sheets {:.2g} largest", s.at("rank").get<int>(),
                     s.at("voxels").at("largest_relative").get<double>(),
                     s.at("sheets").at("largest_relative").get<double>());
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  CLI::App app{"Cost of many wavelengths: run time, store size, opening the store"};
  std::string scenePath = "assets/scenes/sphere-over-ground/scene.json", out = "bench-hyperspectral";
  std::vector<double> range{420, 2260, 8.76};
  app.add_option("scene", scenePath, "Self-contained scene file (it names no other file)")->capture_default_str();
  app.add_option("--range", range, "Many-channel wavelengths: start, stop, step (nm)")->expected(3)->delimiter(',');
  app.add_option("-o,--out", out, "Folder for the runs")->capture_default_str();
  int repeat = 3;
  app.add_option("--repeat", repeat, "Runs of each variant, interleaved; the fastest counts")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  CLI11_PARSE(app, argc, argv);
  try {
    std::ifstream in(scenePath);
    if (!in) throw std::runtime_error(scenePath + ": cannot open the scene");
    nlohmann::json scene = nlohmann::json::parse(in);
    struct Variant {
      std::string label, folder;
      nlohmann::json scene;
    };
    std::vector<Variant> variants{{"scene's wavelengths", "few", scene}};
    scene["wavelengths"] = {{"range_nm", range}};
    variants.push_back({"many, spectral basis", "many", scene});
    scene["output"]["store"]["spectral_tolerance"] = 0;
    variants.push_back({"many, per channel", "many-per-channel", scene});
    // Rounds of every variant in turn; each variant's fastest run is kept, so that a
    // slow spell of a shared machine does not fall on one variant only.
    std::vector<RunRow> rows(variants.size());
    std::vector<double> slowest(variants.size(), 0.0);
    for (int round = 0; round < repeat; ++round) {
      for (std::size_t v = 0; v < variants.size(); ++v) {
        const RunRow row = simulateVariant(variants[v].label, variants[v].scene, std::filesystem::path(out) / variants[v].folder);
        if (round == 0 || row.wall < rows[v].wall) rows[v] = row;
        slowest[v] = std::max(slowest[v], row.wall);
      }
    }

    fmt::print("Fastest of {} interleaved runs of each\n\n", repeat);
    fmt::print("| run | channels | wall s | slowest run s | store stages s | store MB | spectral basis |\n"
               "|---|---|---|---|---|---|---|\n");
    for (std::size_t v = 0; v < rows.size(); ++v) {
      const RunRow& r = rows[v];
      fmt::print("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {} |\n", r.label, r.channels, r.wall, slowest[v], r.store,
                 r.bytes / 1e6, residualText(r.spectral));
    }
    fmt::print("\nmany / few: run {:.2f}x, store {:.2f}x (spectral basis); run {:.2f}x, store {:.2f}x (per channel)\n",
               rows[1].wall / rows[0].wall, rows[1].bytes / rows[0].bytes, rows[2].wall / rows[0].wall,
               rows[2].bytes / rows[0].bytes);

    const std::string store = (std::filesystem::path(out) / "many" / "lightfield.vdb").string();
    const double middle = range[0] + std::floor((range[1] - range[0]) / range[2] / 2) * range[2];
    const std::vector<std::pair<std::string, StoreSelection>> opens{
        {"every wavelength, voxel lobes", {}},
        {fmt::format("{:g} nm, voxel lobes", middle), {{middle}, true}},
        {fmt::format("{:g} nm, surface only", middle), {{middle}, false}}};
    fmt::print("\n| opening the many-channel store | s | peak MiB |\n|---|---|---|\n");
    for (const auto& [label, selection] : opens) {
      const ChildCost cost = inChild(label, [&] { LightFieldStore::open(store, selection); });
      fmt::print("| {} | {:.3f} | {:.0f} |\n", label, cost.seconds, cost.peakMiB);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_hyperspectral: {}\n", e.what());
    return 1;
  }
  return 0;
}
