// What the light-field store costs per basis: on the default scene, for SH
// degrees 2, 4, 6, 8 and HEALPix N_side 2, 4, 8 — lobe build time, write time, file size,
// bytes per voxel, and the reconstruction error against a direct evaluation of formula (13)
// (measureLobeError: every 4th voxel, 256 golden-spiral directions, relative to the voxel's
// largest radiance in the channel) — and the default settings' write against the targets
// (< 1 s for lobes and file together, < 50 MB). Prints a markdown table; wall and CPU times
// are the fastest of --repeat runs. Not a test: times depend on the machine.
#include "core/freed_memory_reuse.h"
#include "core/wall_clock.h"
#include "lightfield/lightfield_file.h"
#include "lightfield/lightfield_store.h"
#include "simulate/simulation.h"
#include "store/lobe_error.h"
#include "store/voxel_lobe_builder.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

using namespace plenoscene;

namespace {

using Clock = std::chrono::steady_clock;
// CPU time of the process, all threads: less sensitive than wall time to the other users of
// a shared machine.
double cpuSecondsSince(std::clock_t c0) { return double(std::clock() - c0) / CLOCKS_PER_SEC; }

struct Row {
  std::string basis;
  int order;
  std::size_t coefficients;
  double buildSeconds, buildCpuSeconds, writeSeconds, writeCpuSeconds, openSeconds, bytes, bytesPerVoxel, rms, largest;
};

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  CLI::App app("Light-field store cost per basis and order on a scene");
  std::string scenePath = "assets/scenes/sphere-over-ground/scene.json";
  std::string only;
  int repeats = 1;
  app.add_option("scene", scenePath, "Scene file");
  app.add_option("--only", only, "Only this basis and order, e.g. sh:4 (besides the default settings)");
  app.add_option("--repeat", repeats, "Runs per basis; the times are the fastest")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const Scene scene = loadScene(scenePath);
  const RayTracer tracer(scene.mesh, scene.facets);
  const auto t0 = Clock::now();
  const IrradianceResult irradiance = computeIrradiance(scene, tracer, false);
  const double irradianceSeconds = secondsSince(t0);
  const OutgoingRadiance radiance(scene, irradiance.quadrature, irradiance.skyVisibility, irradiance.E_dir,
                                  irradiance.E_sky, irradiance.background);
  const double voxelSize = scene.store.voxelSize_m > 0 ? scene.store.voxelSize_m : defaultVoxelSize(scene.facets);
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "plenoscene_bench_store";
  std::filesystem::create_directories(folder);

  const auto run = [&](const std::string& name, int order) {
    const auto basis = makeLobeBasis(name, order);
    auto t = Clock::now();
    auto c = std::clock();
    const VoxelLobes lobes = buildVoxelLobes(scene, radiance, *basis, voxelSize);
    Row row{name, order, basis->size(), secondsSince(t), cpuSecondsSince(c), 0, 0, 0, 0, 0, 0, 0};
    StoreDescription d;
    d.grid = scene.grid;
    d.basis = name;
    d.order = order;
    d.origin_m = scene.mesh.origin_m;
    d.atmosphere = scene.atmosphere->description();
    d.settings = {{"scene", scenePath}, {"voxel_size_m", voxelSize}};
    d.halfFloats = scene.store.halfFloats;
    const std::string path = (folder / fmt::format("{}{}.vdb", name, order)).string();
    t = Clock::now();
    c = std::clock();
    writeLightField(path, lobes, d);
    row.writeSeconds = secondsSince(t);
    row.writeCpuSeconds = cpuSecondsSince(c);
    t = Clock::now();
    const LightFieldStore store = LightFieldStore::open(path);
    row.openSeconds = secondsSince(t);
    row.bytes = static_cast<double>(std::filesystem::file_size(path));
    row.bytesPerVoxel = row.bytes / static_cast<double>(store.activeVoxels());
    const LobeError e = measureLobeError(scene, radiance, *basis, lobes, 4, 256);
    row.rms = e.rms;
    row.largest = e.largest;
    std::filesystem::remove(path);
    return std::make_pair(row, lobes.voxels.size());
  };

  // The fastest of `repeats` runs: on a shared machine the minimum is the least disturbed.
  const auto fastest = [&](const std::string& name, int order) {
    auto best = run(name, order);
    for (int r = 1; r < repeats; ++r) {
      const auto again = run(name, order);
      best.first.buildSeconds = std::min(best.first.buildSeconds, again.first.buildSeconds);
      best.first.buildCpuSeconds = std::min(best.first.buildCpuSeconds, again.first.buildCpuSeconds);
      best.first.writeSeconds = std::min(best.first.writeSeconds, again.first.writeSeconds);
      best.first.writeCpuSeconds = std::min(best.first.writeCpuSeconds, again.first.writeCpuSeconds);
      best.first.openSeconds = std::min(best.first.openSeconds, again.first.openSeconds);
    }
    return best;
  };
  std::vector<Row> rows;
  const auto wanted = [&](const std::string& name, int order) {
    return only.empty() || only == fmt::format("{}:{}", name, order);
  };
  for (int order : {2, 4, 6, 8}) {
    if (wanted("sh", order)) rows.push_back(fastest("sh", order).first);
  }
  for (int nside : {2, 4, 8}) {
    if (wanted("healpix", nside)) rows.push_back(fastest("healpix", nside).first);
  }
  const auto [defaults, voxels] = fastest(scene.store.basis, scene.store.order);

  fmt::print(
      "Light-field store on {} ({} facets, {} channels; irradiance stages {:.2f} s): voxel size {:.4g} m "
      "(default), {} active voxels, Blosc, {} floats. Error: lobe vs direct formula (13) at 256 "
      "golden-spiral directions on every 4th voxel, relative to the voxel's largest radiance.\n\n",
      scenePath, scene.facets.size(), scene.grid.size(), irradianceSeconds, voxelSize, voxels,
      scene.store.halfFloats ? "half" : "32-bit");
  fmt::print(
      "| basis | order | coefficients per lobe | lobe build (s, lower is better) | lobe build CPU (s, lower is "
      "better) | write (s, lower is better) | write CPU (s, lower is better) | open (s, lower is better) "
      "| file (MB, lower is better) | bytes per voxel (lower is better) | RMS error (%, lower is better) "
      "| largest error (%, lower is better) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    fmt::print("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {:.0f} | {:.2f} | {:.1f} |\n",
               r.basis, r.order, r.coefficients, r.buildSeconds, r.buildCpuSeconds, r.writeSeconds, r.writeCpuSeconds,
               r.openSeconds, r.bytes / 1e6, r.bytesPerVoxel, 100 * r.rms, 100 * r.largest);
  }
  // The store costs its lobes and its file: the target holds for both together.
  const double storeSeconds = defaults.buildSeconds + defaults.writeSeconds;
  const bool timeOk = storeSeconds < 1, sizeOk = defaults.bytes < 50e6;
  fmt::print(
      "\nDefault settings ({} order {}): lobes {:.3f} s + write {:.3f} s = {:.3f} s (target < 1 s: {}; CPU "
      "{:.3f} s), file {:.2f} MB (target < 50 MB: {}).\n",
      defaults.basis, defaults.order, defaults.buildSeconds, defaults.writeSeconds, storeSeconds,
      timeOk ? "met" : "MISSED", defaults.buildCpuSeconds + defaults.writeCpuSeconds, defaults.bytes / 1e6,
      sizeOk ? "met" : "MISSED");
  return 0;
}
