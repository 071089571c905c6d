// Benchmark of the background stage (formulas 6–12) on the default scene: the exact pair
// sum against hemisphere gathering with K = 64, 256, 1024 rays (time, and error against the
// exact result), sky-via-background on and off, bounces, and the whole `simulate` run with
// the default settings. Prints one table; units and "better" stated per row. Ratios are
// measured side by side in one run.
#include "core/freed_memory_reuse.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_transport.h"
#include "simulate/simulation.h"
#include "study/background_comparison.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

using namespace plenoscene;

namespace {

using Clock = std::chrono::steady_clock;

double secondsOf(const std::function<void()>& work) {
  const auto start = Clock::now();
  work();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void row(const std::string& figure, double value, const std::string& unit, const std::string& better,
         const std::string& note = "") {
  fmt::print("| {:<58} | {:>11.4g} | {:<8} | {:<6} | {} |\n", figure, value, unit, better, note);
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  const std::string scenePath = argc > 1 ? argv[1] : "assets/scenes/sphere-over-ground/scene.json";
  Scene scene = loadScene(scenePath);
  const RayTracer tracer(scene.mesh, scene.facets);
  const IrradianceResult light = [&] {
    Scene noBackground = loadScene(scenePath);
    noBackground.background.estimator = BackgroundSettings::Estimator::None;
    return computeIrradiance(noBackground, tracer, false);
  }();
  const std::size_t n = scene.facets.size();
  const std::size_t channel = scene.grid.size() / 2;
  const auto oneBounce = [&](const TransportMatrix& m, bool sky) {
    return bounceOnce(scene, m, light.E_dir, sky ? &light.E_sky : nullptr);
  };

  fmt::print("Default scene: {} facets, {} wavelengths; errors at {} against the exact pair sum, one bounce\n\n", n,
             scene.grid.size(), scene.grid.label(scene.grid.size() / 2));
  fmt::print("| {:<58} | {:>11} | {:<8} | {:<6} | note |\n", "figure", "value", "unit", "better");
  fmt::print("|{:-<60}|{:->13}|{:-<10}|{:-<8}|------|\n", "", "", "", "");

  StageStats exactStats;
  TransportMatrix exact;
  const double exactBuild_s = secondsOf(
      [&] { exact = buildExactTransport(scene, tracer, scene.background.nearFieldRatio, exactStats, false); });
  SpectralField reference;
  const double exactGather_s = secondsOf([&] { reference = oneBounce(exact, true).total; });
  row("exact pair sum: build (pair tests + visibility rays)", exactBuild_s, "s", "lower",
      fmt::format("{} rays, {} pairs culled", exactStats.rays, exactStats.raysSkipped));
  row("exact pair sum: one bounce through the stored matrix", exactGather_s, "s", "lower",
      fmt::format("{} entries, {:.0f} MiB", exact.entries(), exact.bytes() / 1048576.0));
  row("exact pair sum: visibility rays per second", exactStats.rays / exactBuild_s / 1e6, "Mrays/s", "higher");
  exact = TransportMatrix();

  double gather256_s = 0;
  TransportMatrix gather256;
  for (int K : {64, 256, 1024}) {
    StageStats stats;
    TransportMatrix m;
    const double build_s = secondsOf([&] { m = buildGatheringTransport(scene, tracer, K, 1, stats, false); });
    OneBounce b;
    const double gather_s = secondsOf([&] { b = oneBounce(m, true); });
    const FieldError e = errorAgainst(scene, b.total, reference, &b.stderr_, channel);
    row(fmt::format("gathering K = {}: trace + one bounce", K), build_s + gather_s, "s", "lower",
        fmt::format("{:.1f} Mrays/s; {} entries", stats.rays / build_s / 1e6, m.entries()));
    row(fmt::format("gathering K = {}: RMS error / max E_bkg", K), e.rms, "", "lower",
        fmt::format("stated standard error (mean) {:.3g}; error of the scene total {:+.2e}", e.meanStderr, e.total));
    if (K == 256) gather256_s = build_s + gather_s, gather256 = std::move(m);
  }

  // Sky via background: on shared rays, the sky part is one more spectrum per hit.
  SpectralField withSky, sunOnly;
  const double sky_s = secondsOf([&] { withSky = oneBounce(gather256, true).total; });
  const double sun_s = secondsOf([&] { sunOnly = oneBounce(gather256, false).total; });
  // Area-weighted share of the sky part in E_bkg, per material (the paper's Fig. 7 is the sphere's).
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    double skyPart = 0, total = 0;
    for (std::size_t f = 0; f < n; ++f) {
      if (scene.facets.material[f] != m) continue;
      for (std::size_t c = 0; c < scene.grid.size(); ++c) {
        skyPart += scene.facets.area_m2[f] * (withSky.at(f, c) - sunOnly.at(f, c));
        total += scene.facets.area_m2[f] * withSky.at(f, c);
      }
    }
    row(fmt::format("sky via background: share of E_bkg on '{}', all channels", scene.materials[m].name),
        total > 0 ? skyPart / total : 0.0, "", "-", "the paper: at most 9 % on the sphere");
  }
  row("sky via background: bounce time with / without (K = 256)", sky_s / sun_s, "ratio", "lower",
      "the paper: 70x, tracing the sky again from each background facet");
  row("sky via background: on / off, whole stage (trace included)", (gather256_s - sun_s + sky_s) / gather256_s,
      "ratio", "lower");

  SimulateOptions quiet;
  quiet.showProgress = false;
  const std::string folder = std::filesystem::temp_directory_path() / "plenoscene-bench-background";
  nlohmann::json report;
  const double run_s = secondsOf([&] { report = runSimulate(scenePath, folder, quiet); });
  row("whole simulate run, the scene's own settings", run_s, "s", "lower", "target < 1 s");
  row("bounces done by auto mode", report["background"]["bounces_done"].get<double>(), "", "-",
      fmt::format("last bounce's largest share {:.2e}",
                  report["background"]["last_bounce_largest_share"].get<double>()));
  return 0;
}
