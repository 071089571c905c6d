// How `simulate` scales with the scene (issue 9): for each size (default 10 k, 100 k, 1 M and
// 5 M facets) a town is generated in a temporary folder (`plenoscene generate`, seed 1) and
// simulated with the generated scene's accuracy (Gauss 6 × 30 sky directions, gathering
// K = 64, one bounce, the SH-4 store, 3 wavelengths, previews), each size in its own child
// process so that its peak memory (VmHWM) is its own. Then, in the same child, bare loops
// over the same rays (the rays the effects planner lets each stage trace, generated and
// filtered beforehand and not timed, traced with the RayTracer calls the stages make) give
// each ray stage's throughput ratio (higher is better, target >= 0.7).
// Prints time per stage, peak memory, memory per facet and the fitted growth exponents
// (log-log least squares), and draws time and memory against facets into a PNG.
// Not a test: times depend on the machine; compare ratios measured in the same run.
#include "core/freed_memory_reuse.h"
#include "core/process_usage.h"
#include "core/wall_clock.h"
#include "generate/town_scene.h"
#include "io/plot.h"
#include "irradiance/cosine_weighted_lattice.h"
#include "irradiance/direct_irradiance.h"
#include "irradiance/sky_rays.h"
#include "simulate/effects_planner.h"
#include "simulate/simulation.h"
#include "trace/ray_tracer.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>

using namespace plenoscene;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// Wall and processor seconds of the timed parts of a loop.
struct Cost {
  double wall = 0, cpu = 0;
  std::uint64_t rays = 0;
  template <class Work>
  void add(Work&& work) {
    const auto t0 = Clock::now();
    const double c0 = processCpuSeconds();
    work();
    wall += secondsSince(t0);
    cpu += processCpuSeconds() - c0;
  }
  nlohmann::json json() const { return {{"wall", wall}, {"cpu", cpu}, {"rays", rays}}; }
};

// Keeps, in place, the first `count` directions that `filter` selects for facet f; returns
// how many: the rays the stage traces.
std::size_t keepSelected(const RayFilter& filter, std::size_t f, const Vec3f& origin, Vec3f* directions,
                         std::size_t count, std::vector<std::uint8_t>& trace) {
  trace.resize(count);
  filter.select(f, origin, directions, count, trace.data());
  std::size_t kept = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (trace[k]) directions[kept++] = directions[k];
  }
  return kept;
}

// A bare loop over each facet's rays from its ray origin, facets in chunks of kBareChunk:
// the chunk's rays are made first and not timed (`directionsOf(f, out)` writes facet f's
// candidate directions and returns how many; the stage's filter keeps some), then traced
// facet by facet with the call the stage makes (timed): `trace(origin, directions, count,
// slot)`, slot the facet's place in the chunk.
constexpr std::size_t kBareChunk = 16384;

template <class DirectionsOf, class Trace>
Cost bareFacetRays(const Scene& scene, const RayFilter& filter, std::size_t K, DirectionsOf&& directionsOf,
                   Trace&& trace) {
  std::vector<Vec3f> directions(kBareChunk * K), origins(kBareChunk);
  std::vector<std::uint32_t> count(kBareChunk);
  tbb::enumerable_thread_specific<std::vector<std::uint8_t>> selected;
  tbb::enumerable_thread_specific<std::uint64_t> rays(0);
  Cost cost;
  const std::size_t facets = scene.facets.size();
  for (std::size_t first = 0; first < facets; first += kBareChunk) {
    const std::size_t last = std::min(facets, first + kBareChunk);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last, 256), [&](const auto& r) {
      for (std::size_t f = r.begin(); f != r.end(); ++f) {
        const std::size_t i = f - first;
        count[i] = 0;
        if (!scene.facets.valid[f]) continue;
        const std::size_t n = directionsOf(f, &directions[i * K]);
        origins[i] = rayOriginAbove(scene.facets, f);
        count[i] =
            static_cast<std::uint32_t>(keepSelected(filter, f, origins[i], &directions[i * K], n, selected.local()));
        rays.local() += count[i];
      }
    });
    cost.add([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, last - first, 16), [&](const auto& r) {
        enableFlushToZeroForThisThread();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          if (count[i]) trace(origins[i], &directions[i * K], count[i], i);
        }
      });
    });
  }
  cost.rays = rays.combine(std::plus<>());
  return cost;
}

// Shadow rays: origins above each facet facing the sun that the planner lists (all of them
// without a list), in batches of 64 across facets.
Cost bareDirect(const Scene& scene, const RayTracer& tracer, const std::vector<std::uint32_t>* shadowRayFacets) {
  const Vec3d s = scene.sun.towardSun();
  const Vec3f sun(float(s.x), float(s.y), float(s.z));
  std::vector<Vec3f> origins, directions;
  const std::size_t count = shadowRayFacets ? shadowRayFacets->size() : scene.facets.size();
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t f = shadowRayFacets ? (*shadowRayFacets)[i] : i;
    if (!scene.facets.valid[f] || (scene.facets.normal[f] ^ sun) <= 0) continue;
    origins.push_back(rayOriginAbove(scene.facets, f));
    directions.push_back(sun);
  }
  std::vector<std::uint8_t> occluded(origins.size());
  Cost cost;
  cost.rays = origins.size();
  cost.add([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, origins.size(), 64), [&](const auto& r) {
      enableFlushToZeroForThisThread();
      for (std::size_t first = r.begin(); first < r.end(); first += 64) {
        const std::size_t n = std::min<std::size_t>(64, r.end() - first);
        tracer.occluded(&origins[first], &directions[first], n, std::numeric_limits<float>::infinity(),
                        &occluded[first]);
      }
    });
  });
  return cost;
}

// Below a million facets the direct stage takes milliseconds, where one timing is mostly
// the machine's noise: the stage (as simulate runs it) and its bare loop again, alternating,
// and the medians of each.
nlohmann::json repeatedDirect(const Scene& scene, const RayTracer& tracer, const EffectsPlanner& planner) {
  constexpr int kRepeats = 9;
  std::vector<double> stageWall, stageCpu, bareWall, bareCpu;
  for (int i = 0; i < kRepeats; ++i) {
    Cost stage;
    StageStats stats;
    stage.add([&] { computeDirectIrradiance(scene, tracer, stats, planner.shadowRayFacets()); });
    const Cost bare = bareDirect(scene, tracer, planner.shadowRayFacets());
    stageWall.push_back(stage.wall), stageCpu.push_back(stage.cpu);
    bareWall.push_back(bare.wall), bareCpu.push_back(bare.cpu);
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {{"repeats", kRepeats},
          {"stage_wall", median(stageWall)},
          {"stage_cpu", median(stageCpu)},
          {"bare_wall", median(bareWall)},
          {"bare_cpu", median(bareCpu)}};
}

// Sky rays: each facet's covered quadrature directions that the planner keeps, from its ray
// origin, packets of 16.
Cost bareSky(const Scene& scene, const RayTracer& tracer, const RayFilter& filter) {
  const SkyQuadrature q = SkyQuadrature::make(scene.sky);
  const SkyRadiance& sky = scene.atmosphere->sky();
  const std::size_t K = q.size();
  std::vector<std::uint8_t> occluded(kBareChunk * K);
  tbb::enumerable_thread_specific<FacetSkyRays> scratch([&] { return FacetSkyRays(K); });
  return bareFacetRays(
      scene, filter, K,
      [&](std::size_t f, Vec3f* out) {
        FacetSkyRays& rays = scratch.local();
        const std::size_t n = rays.fill(q, sky, scene.facets.normal[f]);
        std::copy_n(rays.directions.begin(), n, out);
        return n;
      },
      [&](const Vec3f& origin, const Vec3f* directions, std::size_t count, std::size_t slot) {
        tracer.occludedFromPoint(origin, directions, count, std::numeric_limits<float>::infinity(),
                                 &occluded[slot * K]);
      });
}

// Gathering rays: each facet's K lattice directions that the planner keeps, first hits in
// packets of 16.
Cost bareGathering(const Scene& scene, const RayTracer& tracer, const RayFilter& filter) {
  const std::size_t K = static_cast<std::size_t>(scene.background.raysPerFacet);
  const CosineWeightedLattice lattice(static_cast<int>(K));
  std::vector<std::int32_t> hits(kBareChunk * K);
  return bareFacetRays(
      scene, filter, K,
      [&](std::size_t f, Vec3f* out) {
        lattice.directionsFor(scene.facets.normal[f], scene.background.seed, f, out);
        return K;
      },
      [&](const Vec3f& origin, const Vec3f* directions, std::size_t count, std::size_t slot) {
        tracer.firstHitsFromPoint(origin, directions, count, &hits[slot * K]);
      });
}

struct Options {
  std::vector<long> sizes{10'000, 100'000, 1'000'000, 5'000'000};
  std::uint64_t seed = 1;
  double relief_m = ReliefSettings().amplitude_m;
  bool constantDensity = false;  // site side ∝ √facets instead of a fixed 160 m site
  bool bare = true;
  bool previews = true;
  std::string plot;
  std::string keep;
};

// One size, in this (child) process: generate, simulate, bare loops; the result as JSON.
nlohmann::json runOneSize(const Options& options, long facets, const fs::path& folder) {
  nlohmann::json result;
  TownSceneOptions town;
  town.town.facets = facets;
  town.town.seed = options.seed;
  town.town.relief.amplitude_m = options.relief_m;
  if (options.constantDensity) town.town.siteSize_m = 160 * std::sqrt(static_cast<double>(facets) / 50'000);
  result["site_size_m"] = town.town.siteSize_m;
  auto t0 = Clock::now();
  const TownSceneSummary summary = writeTownScene((folder / "scene").string(), town);
  result["generate_seconds"] = secondsSince(t0);
  result["facets"] = summary.facets;
  resetPeakResidentMemory();
  SimulateOptions simulate;
  simulate.showProgress = true;
  simulate.writePreviews = options.previews;
  t0 = Clock::now();
  const nlohmann::json report = runSimulate(summary.scenePath, (folder / "out").string(), simulate);
  result["simulate_seconds"] = secondsSince(t0);
  result["peak_MiB"] = peakResidentMemory_MiB();
  result["stages"] = report["stages"];
  result["transport_MiB"] = report["background"]["transport_MiB"];
  result["transport_entries"] = report["background"]["transport_entries"];
  result["store_voxels"] = report["store"]["active_voxels"];
  result["vertices"] = report["scene"]["vertices"];
  if (!options.bare) return result;
  fmt::print(stderr, "bench_scale: bare loops over the same rays ({} facets)\n", summary.facets);
  const Scene scene = loadScene(summary.scenePath);
  const RayTracer tracer(scene.mesh, scene.facets);
  const EffectsPlanner planner(scene);
  result["bare"] = {{"direct", bareDirect(scene, tracer, planner.shadowRayFacets()).json()},
                    {"sky", bareSky(scene, tracer, planner.skyRays()).json()},
                    {"background transport (gathering)", bareGathering(scene, tracer, planner.gatheringRays()).json()}};
  result["direct_repeated"] = repeatedDirect(scene, tracer, planner);
  return result;
}

// Runs one size in a child process and reads back what it wrote.
nlohmann::json runInChild(const Options& options, long facets) {
  char pattern[] = "/tmp/plenoscene_scale_XXXXXX";
  if (!mkdtemp(pattern)) throw std::runtime_error("cannot create a temporary folder");
  const fs::path folder(pattern);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    int status = 0;
    try {
      std::ofstream(folder / "result.json") << runOneSize(options, facets, folder).dump();
    } catch (const std::exception& e) {
      fmt::print(stderr, "bench_scale: {} facets: {}\n", facets, e.what());
      status = 1;
    }
    std::_Exit(status);
  }
  int status = 0;
  waitpid(child, &status, 0);
  nlohmann::json result;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    result = nlohmann::json::parse(std::ifstream(folder / "result.json"));
  if (!options.keep.empty()) {
    fs::create_directories(options.keep);
    fs::rename(folder, fs::path(options.keep) / fmt::format("town-{}", facets));
  } else {
    fs::remove_all(folder);
  }
  if (result.is_null()) throw std::runtime_error(fmt::format("the run at {} facets failed", facets));
  return result;
}

// Least-squares slope of log y against log x: the growth exponent.
double growthExponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The exponent over the sizes of at least 10⁵ facets, where fixed costs (the atmosphere,
// previews, the store's per-grid overhead) no longer dominate; NaN with fewer than two.
constexpr double kLargeFacets = 1e5;
double largeSizeExponent(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] >= kLargeFacets) lx.push_back(x[i]), ly.push_back(y[i]);
  }
  return lx.size() >= 2 ? growthExponent(lx, ly) : std::nan("");
}

double stageSeconds(const nlohmann::json& run, const std::string& name, const char* key = "seconds") {
  for (const auto& s : run["stages"]) {
    if (s["name"] == name) return s.value(key, 0.0);
  }
  return 0;
}

const std::vector<std::string> kStages{"read scene",
                                       "build Embree scene",
                                       "effects planner",
                                       "direct",
                                       "sky",
                                       "background transport (gathering)",
                                       "background bounces",
                                       "outgoing radiance",
                                       "store lobes",
                                       "store lobe error",
                                       "write lightfield.vdb",
                                       "write facets.ply",
                                       "write previews"};
const std::vector<std::string> kRayStages{"direct", "sky", "background transport (gathering)"};

void printTables(const std::vector<nlohmann::json>& runs) {
  fmt::print("\n| stage (wall s, lower is better) |");
  for (const auto& r : runs) fmt::print(" {} facets |", r["facets"].get<std::size_t>());
  fmt::print(" exponent | exponent, >= 1e5 facets |\n|---|");
  for (std::size_t i = 0; i <= runs.size() + 1; ++i) fmt::print("---|");
  fmt::print("\n");
  std::vector<double> n;
  for (const auto& r : runs) n.push_back(r["facets"].get<double>());
  const auto row = [&](const std::string& label, auto value) {
    std::vector<double> y;
    fmt::print("| {} |", label);
    for (const auto& r : runs) {
      y.push_back(value(r));
      fmt::print(" {:.3g} |", y.back());
    }
    const bool positive = std::all_of(y.begin(), y.end(), [](double v) { return v > 0; });
    const double large = positive ? largeSizeExponent(n, y) : std::nan("");
    fmt::print(" {} | {} |\n", runs.size() > 1 && positive ? fmt::format("{:.2f}", growthExponent(n, y)) : "-",
               std::isnan(large) ? "-" : fmt::format("{:.2f}", large));
  };
  for (const std::string& s : kStages) row(s, [&](const nlohmann::json& r) { return stageSeconds(r, s); });
  row("**simulate, whole run**", [](const nlohmann::json& r) { return r["simulate_seconds"].get<double>(); });
  row("simulate, processor seconds (all threads)", [](const nlohmann::json& r) {
    double cpu = 0;
    for (const auto& s : r["stages"]) cpu += s.value("cpu_seconds", 0.0);
    return cpu;
  });
  row("**peak memory (MiB, lower is better)**", [](const nlohmann::json& r) { return r["peak_MiB"].get<double>(); });
  row("peak memory per facet (bytes)",
      [](const nlohmann::json& r) { return r["peak_MiB"].get<double>() * 1048576.0 / r["facets"].get<double>(); });
  for (const std::string& s : kRayStages) {
    row(fmt::format("{}: rays (millions)", s), [&](const nlohmann::json& r) {
      for (const auto& st : r["stages"]) {
        if (st["name"] == s) return st.value("rays", 0.0) / 1e6;
      }
      return 0.0;
    });
  }
  for (const std::string& s : kStages) {
    row(fmt::format("{}: processor s", s), [&](const nlohmann::json& r) { return stageSeconds(r, s, "cpu_seconds"); });
  }
  if (!runs.front().contains("bare")) return;
  for (const std::string& s : kRayStages) {
    row(fmt::format("{}: bare loop, rays (millions; the stage's above)", s),
        [&](const nlohmann::json& r) { return r["bare"][s].value("rays", 0.0) / 1e6; });
    row(fmt::format("{}: bare loop, wall s", s),
        [&](const nlohmann::json& r) { return r["bare"][s]["wall"].get<double>(); });
    row(fmt::format("{}: bare loop, processor s", s),
        [&](const nlohmann::json& r) { return r["bare"][s]["cpu"].get<double>(); });
    row(fmt::format("**{}: throughput ratio, wall (bare / stage; higher is better, target >= 0.7)**", s),
        [&](const nlohmann::json& r) { return r["bare"][s]["wall"].get<double>() / stageSeconds(r, s); });
    row(fmt::format("{}: throughput ratio, processor time", s),
        [&](const nlohmann::json& r) { return r["bare"][s]["cpu"].get<double>() / stageSeconds(r, s, "cpu_seconds"); });
  }
  const auto repeated = [](const nlohmann::json& r, const char* key) {
    return r["direct_repeated"][key].get<double>();
  };
  const auto ratio = [&](const nlohmann::json& r, const char* bare, const char* stage) {
    return repeated(r, stage) > 0 ? repeated(r, bare) / repeated(r, stage) : 0.0;  // 0: no stage to time
  };
  const int repeats = runs.front()["direct_repeated"]["repeats"].get<int>();
  row(fmt::format("direct again, {} alternating runs: stage median wall s", repeats),
      [&](const nlohmann::json& r) { return repeated(r, "stage_wall"); });
  row("direct again: bare loop median wall s", [&](const nlohmann::json& r) { return repeated(r, "bare_wall"); });
  row("**direct again: throughput ratio of the medians, wall**",
      [&](const nlohmann::json& r) { return ratio(r, "bare_wall", "stage_wall"); });
  row("direct again: throughput ratio of the medians, processor time",
      [&](const nlohmann::json& r) { return ratio(r, "bare_cpu", "stage_cpu"); });
}

void printMemoryTable(const std::vector<nlohmann::json>& runs) {
  fmt::print("\nResident memory after each stage (MiB; the last size) and its growth per facet:\n\n");
  const nlohmann::json& r = runs.back();
  const double facets = r["facets"].get<double>();
  fmt::print("| after stage | resident MiB | bytes per facet |\n|---|---|---|\n");
  for (const auto& s : r["stages"]) {
    const double mib = s.value("resident_MiB_after", 0.0);
    fmt::print("| {} | {:.0f} | {:.0f} |\n", s["name"].get<std::string>(), mib, mib * 1048576.0 / facets);
  }
  fmt::print("| peak (VmHWM) | {:.0f} | {:.0f} |\n", r["peak_MiB"].get<double>(),
             r["peak_MiB"].get<double>() * 1048576.0 / facets);
  fmt::print("\ntransport: {} entries, {:.0f} MiB; store: {} voxels\n", r["transport_entries"].get<std::size_t>(),
             r["transport_MiB"].get<double>(), r["store_voxels"].get<std::size_t>());
}

// One log–log panel: the measured points and the least-squares lines y = a·n^b over every
// size (solid) and over the sizes of at least 10⁵ facets (dashed).
PlotPanel scalePanel(const std::vector<double>& n, const std::vector<double>& y, const std::string& title,
                     const std::string& yLabel) {
  PlotPanel panel{title, {"facets (count)", AxisScale::Log}, {yLabel, AxisScale::Log}, {}, {}};
  PlotSeries measured{"measured", {}};
  for (std::size_t i = 0; i < n.size(); ++i) measured.points.emplace_back(n[i], y[i]);
  measured.joined = false;
  measured.colour = Rgb{0.8, 0.2, 0.1};
  measured.marker = MarkerShape::Circle;
  const auto fit = [&](double minimum, const std::string& sizes, Dash dash, Rgb colour) {
    std::vector<double> fx, fy;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (n[i] >= minimum) fx.push_back(n[i]), fy.push_back(y[i]);
    }
    if (fx.size() < 2) return;
    const double b = growthExponent(fx, fy);
    double a = 0;
    for (std::size_t i = 0; i < fx.size(); ++i) a += std::log(fy[i]) - b * std::log(fx[i]);
    a /= static_cast<double>(fx.size());
    PlotSeries line{fmt::format("fit, {}: exponent {:.2f}", sizes, b), {}};
    for (double x : {fx.front(), fx.back()}) line.points.emplace_back(x, std::exp(a + b * std::log(x)));
    line.dash = dash;
    line.colour = colour;
    line.marker = MarkerShape::None;
    panel.series.push_back(std::move(line));
  };
  fit(0, "all sizes", Dash::Solid, {0.2, 0.4, 0.8});
  fit(kLargeFacets, "≥ 10⁵ facets", Dash::Dashed, {0.1, 0.6, 0.3});
  panel.series.push_back(std::move(measured));
  return panel;
}

void drawPlot(const std::string& path, const std::vector<nlohmann::json>& runs) {
  std::vector<double> n, t, m;
  for (const auto& r : runs) {
    n.push_back(r["facets"].get<double>());
    t.push_back(r["simulate_seconds"].get<double>());
    m.push_back(r["peak_MiB"].get<double>());
  }
  writeFigure(path, Figure{"plenoscene simulate against the facet count (generated towns)",
                           1100,
                           480,
                           {{scalePanel(n, t, "simulate wall time", "wall time (s)"),
                             scalePanel(n, m, "peak memory (VmHWM)", "peak resident memory (MiB)")}}});
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  Options options;
  CLI::App app{"bench_scale: simulate's time and memory against the facet count (issue 9)"};
  app.add_option("--sizes", options.sizes, "Facet counts")->delimiter(',')->capture_default_str();
  app.add_option("--seed", options.seed, "Generator seed")->capture_default_str();
  app.add_option("--relief", options.relief_m, "Terrain relief amplitude, m")->capture_default_str();
  app.add_flag("--constant-density", options.constantDensity,
               "Grow the site with the facet count (160 m at 50 000 facets) instead of refining one site");
  app.add_flag("!--no-bare", options.bare, "Skip the bare Embree loops");
  app.add_flag("!--no-previews", options.previews, "Skip the PNG previews");
  app.add_option("--plot", options.plot, "PNG of time and memory against facets");
  app.add_option("--keep", options.keep, "Keep each size's scene and results in this folder");
  CLI11_PARSE(app, argc, argv);
  std::sort(options.sizes.begin(), options.sizes.end());
  std::vector<nlohmann::json> runs;
  try {
    for (long size : options.sizes) {
      fmt::print(stderr, "bench_scale: {} facets\n", size);
      runs.push_back(runInChild(options, size));
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_scale: {}\n", e.what());
    return 1;
  }
  fmt::print(
      "bench_scale: town scenes (seed {}, {}), 3 wavelengths, Gauss 6 x 30 sky, gathering K = 64, 1 bounce, "
      "SH-4 store; {} threads; each size in its own process\n",
      options.seed, options.constantDensity ? "site growing with the facets" : "one 160 m site refined",
      tbb::info::default_concurrency());
  printTables(runs);
  printMemoryTable(runs);
  if (!options.plot.empty() && runs.size() > 1) drawPlot(options.plot, runs);
  return 0;
}
