// What `plenoscene query` costs (issue 7) on the default scene's store: a 1024 × 1024
// pinhole image at 3 wavelengths (target < 1 s) and 10 000-point CSV queries (target
// < 0.2 s) — a flight line (sensors 300 m up along 200 m, looking at ground and sphere
// points) and a hemisphere of view directions (sensors 30–60 m away, view zenith 0–60°,
// every azimuth) — each split into first-surface search (the store's triangles; for the
// image also the voxel lobes alone, side by side), radiance evaluation, path-term tabulation and
// application; plus the cost of the first direct Atmosphere::path call and of later ones,
// and the first-surface rate; the points again with the path tolerance at 1e-3 instead of
// 1e-4. Each run rebuilds the atmosphere from the store (as a query process does). Median
// of 3 runs, side by side in one process. Not a test: times depend on the machine.
// Usage: bench_query [STORE.vdb] (default: simulates the default scene first).
#include "core/freed_memory_reuse.h"
#include "core/units.h"
#include "core/wall_clock.h"
#include "query/image_query.h"
#include "query/pinhole_camera.h"
#include "query/point_query.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"
#include "simulate/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

using namespace plenoscene;

namespace {

using Clock = std::chrono::steady_clock;

struct Run {
  double total_s;
  QueryTimes times;
};

Run medianOf(std::vector<Run> runs) {
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.total_s < b.total_s; });
  return runs[runs.size() / 2];
}

void printRow(const std::string& name, const Run& r, double target_s) {
  const QueryTimes& t = r.times;
  const PathTableQuality& q = t.pathTable;
  fmt::print("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} ({} calls, {}×{}×{}×{}) | {:.3f} | {:.1e} / {:.1e} | {} |\n",
             name, r.total_s, t.marching_s, t.lobes_s, t.pathTable_s, q.atmosphereCalls, q.nodes[0], q.nodes[1],
             q.nodes[2], q.nodes[3], t.pathTerms_s, q.largestTauError, q.largestPathRadianceError,
             r.total_s < target_s ? fmt::format("< {} s: met", target_s) : fmt::format("< {} s: not met", target_s));
}

std::string writePoints(const std::filesystem::path& file, bool flightLine) {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::ofstream out(file);
  out << "x_m,y_m,z_m,tx_m,ty_m,tz_m\n";
  for (int i = 0; i < 10000; ++i) {
    // Targets: ground points, and every fifth a point on the sphere (centre (0, 0, 12), r 2).
    Vec3d target(10 * unit(random) - 5, 10 * unit(random) - 5, 0);
    if (i % 5 == 0)
      target = Vec3d(0, 0, 12) + directionFromAngles(0.5 * kPi * unit(random), 2 * kPi * unit(random)) * 2.0;
    Vec3d sensor;
    if (flightLine) {
      sensor = Vec3d(-100 + 200 * unit(random), 30, 300);
    } else {
      const double zenith = radiansFromDegrees(60 * std::sqrt(unit(random)));
      sensor = target + directionFromAngles(zenith, 2 * kPi * unit(random)) * (30 + 30 * unit(random));
    }
    out << fmt::format("{},{},{},{},{},{}\n", sensor.x, sensor.y, sensor.z, target.x, target.y, target.z);
  }
  return file.string();
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "plenoscene_bench_query";
  std::filesystem::create_directories(folder);
  std::string storePath = argc > 1 ? argv[1] : "";
  if (storePath.empty()) {
    runSimulate("assets/scenes/sphere-over-ground/scene.json", (folder / "default").string(),
                SimulateOptions{false, false});
    storePath = (folder / "default" / "lightfield.vdb").string();
  }
  auto t = Clock::now();
  const LightFieldStore store = LightFieldStore::open(storePath);
  const double open_s = secondsSince(t);
  t = Clock::now();
  const RebuiltAtmosphere rebuilt = atmosphereOfStore(store, storePath);
  const double atmosphere_s = secondsSince(t);
  t = Clock::now();
  const StoredSurface surface(store, storePath);
  const double surface_s = secondsSince(t);
  SensorQuery query;
  query.store = &store;
  query.atmosphere = rebuilt.atmosphere.get();
  query.surface = &surface;
  for (std::size_t c = 0; c < std::min<std::size_t>(3, store.description().grid.size()); ++c)
    query.channels.push_back(c);

  // The first direct call (the clear sky builds its sun-ward column table there), then one
  // call as the path table makes them (a 40 m path and a 300 m one).
  t = Clock::now();
  rebuilt.atmosphere->path(Vec3d(0, 0, 0), Vec3d(25, -25, 20));
  const double first_ms = secondsSince(t) * 1e3;
  const auto callCost_ms = [&](const Vec3d& sensor) {
    const auto t0 = Clock::now();
    for (int i = 0; i < 200; ++i) rebuilt.atmosphere->path(Vec3d(0, 0, 0), sensor + Vec3d(0, 0, 0.01 * i));
    return secondsSince(t0) / 200 * 1e3;
  };
  const double call_ms = callCost_ms(Vec3d(25, -25, 20)), longCall_ms = callCost_ms(Vec3d(-60, 30, 300));

  PinholeSettings s;
  s.position_m = Vec3d(18, -18, 16);
  s.lookAt_m = Vec3d(0, 0, 4);
  s.verticalFov_rad = radiansFromDegrees(45);
  s.width = s.height = 1024;
  const PinholeCamera camera(s);
  const std::string flight = writePoints(folder / "flight_line.csv", true);
  const std::string hemisphere = writePoints(folder / "hemisphere.csv", false);
  // Each run gets an atmosphere rebuilt from the store, as a `plenoscene query` process does,
  // so that what the atmosphere prepares at its first path call is inside the run's time.
  const auto timed = [&](double pathTolerance, const std::function<QueryTimes(const SensorQuery&)>& run) {
    const RebuiltAtmosphere fresh = atmosphereOfStore(store, storePath);
    SensorQuery q = query;
    q.atmosphere = fresh.atmosphere.get();
    q.pathTolerance = pathTolerance;
    const auto t0 = Clock::now();
    const QueryTimes times = run(q);
    return Run{secondsSince(t0), times};
  };
  const auto points = [&](const std::string& in, const std::string& out) {
    return [&folder, in, out](const SensorQuery& q) { return runPointQuery(q, in, (folder / out).string()); };
  };
  const double tight = query.pathTolerance, loose = 1e-3;
  std::vector<Run> image, voxelImage, line, wide, lineLoose, wideLoose;
  for (int repeat = 0; repeat < 3; ++repeat) {
    image.push_back(timed(tight, [&](const SensorQuery& q) {
      QueryTimes times;
      renderSensorImage(q, camera, std::nullopt, &times);
      return times;
    }));
    voxelImage.push_back(timed(tight, [&](SensorQuery q) {
      q.surface = nullptr;
      QueryTimes times;
      renderSensorImage(q, camera, std::nullopt, &times);
      return times;
    }));
    line.push_back(timed(tight, points(flight, "flight_line_out.csv")));
    wide.push_back(timed(tight, points(hemisphere, "hemisphere_out.csv")));
    lineLoose.push_back(timed(loose, points(flight, "flight_line_out.csv")));
    wideLoose.push_back(timed(loose, points(hemisphere, "hemisphere_out.csv")));
  }
  const Run img = medianOf(image);
  fmt::print(
      "Query on {} ({} voxels of {} m, {} {} lobes, {} triangles in {} sheets, {} channels queried); open {:.3f} s, "
      "surface (materials and ray tracer) built in {:.3f} s, atmosphere rebuilt in {:.3f} s; first Atmosphere::path "
      "call {:.2f} ms, then {:.3f} ms per call (40 m path), {:.3f} ms (300 m); first surface {:.2f} Mrays/s on the "
      "triangles, {:.2f} Mrays/s through the voxels (2 threads, pinhole rays). Median of 3 runs.\n\n",
      storePath, store.activeVoxels(), store.voxelSize_m(), store.basis().name(), store.basis().order(),
      store.sheets()->triangles.size(), store.sheets()->size(), query.channels.size(), open_s, surface_s, atmosphere_s,
      first_ms, call_ms, longCall_ms, 1e-6 * img.times.rays / img.times.marching_s,
      1e-6 * img.times.rays / medianOf(voxelImage).times.marching_s);
  fmt::print(
      "| query | total (s, lower is better) | first surface (s) | radiance (s) | path table (s) | path terms (s) | "
      "table error τu / L_path (relative, at its check paths) | target |\n|---|---|---|---|---|---|---|---|\n");
  printRow("pinhole 1024 × 1024, 3 wavelengths", img, 1.0);
  printRow("the same from the voxel lobes alone", medianOf(voxelImage), 1.0);
  printRow("10 000 points, flight line 300 m up (CSV in and out)", medianOf(line), 0.2);
  printRow("10 000 points, hemisphere 30–60 m (CSV in and out)", medianOf(wide), 0.2);
  printRow("the flight line, path tolerance 1e-3", medianOf(lineLoose), 0.2);
  printRow("the hemisphere, path tolerance 1e-3", medianOf(wideLoose), 0.2);
  return 0;
}
