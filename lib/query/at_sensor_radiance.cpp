#include "query/at_sensor_radiance.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/progress.h"
#include "core/wall_clock.h"

#include <fmt/format.h>
#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace plenoscene {
namespace {

using Clock = std::chrono::steady_clock;

// Runs work(index) for every ray, in tiles of 16 rows × 16 columns of the ray set.
template <class Work>
void forEachRayInTiles(const RaySet& rays, Work&& work) {
  const std::size_t columnsPerTile = rays.height() == 1 ? 256 : 16;
  tbb::parallel_for(tbb::blocked_range2d<std::size_t>(0, rays.height(), 16, 0, rays.width(), columnsPerTile),
                    [&](const tbb::blocked_range2d<std::size_t>& tile) {
                      for (std::size_t row = tile.rows().begin(); row < tile.rows().end(); ++row) {
                        for (std::size_t column = tile.cols().begin(); column < tile.cols().end(); ++column) {
                          work(row * rays.width() + column);
                        }
                      }
                    });
}

// A table that missed its tolerance at its own check paths would hand out path terms whose
// error nobody sees: the query stops instead, naming the error and the option that relaxes it.
void requireWithinTolerance(const PathTableQuality& q) {
  const double reached = std::max(q.largestTauError, q.largestPathRadianceError);
  if (reached <= q.tolerance) return;
  throw NumericalError(fmt::format(
      "the path-term table of formula (14) reached a relative error of {:.2g} (tau_u) and {:.2g} (L_path) at its {} "
      "check paths with {}x{}x{}x{} nodes and {} atmosphere calls, above its tolerance {:g}; the query's paths span "
      "more than the table resolves: query fewer or more alike paths, or accept the error with --path-tolerance {:.2g}",
      q.largestTauError, q.largestPathRadianceError, q.checkedPaths, q.nodes[0], q.nodes[1], q.nodes[2], q.nodes[3],
      q.atmosphereCalls, q.tolerance, 1.5 * reached));
}

}  // namespace

SensorQuery SensorQuery::ofEveryChannel(const LightFieldStore& store, const Atmosphere& atmosphere,
                                        const StoredSurface* surface) {
  SensorQuery query;
  query.store = &store;
  query.atmosphere = &atmosphere;
  query.surface = surface;
  for (std::size_t c = 0; c < store.description().grid.size(); ++c) query.channels.push_back(c);
  return query;
}

double queryBytesPerRay(std::size_t channels, bool keepParts) {
  return 4.0 * static_cast<double>(channels) * (keepParts ? 4 : 2) + 1 + 8 + 12 + 8 + 4;
}

QueryTimes computeAtSensorRadiance(const SensorQuery& query, const RaySet& rays, bool keepParts, RayRadiance& out) {
  const LightFieldStore& store = *query.store;
  const Atmosphere& atmosphere = *query.atmosphere;
  const std::size_t n = rays.size(), C = query.channels.size();
  requireMemory(queryBytesPerRay(C, keepParts) * static_cast<double>(n),
                fmt::format("query of {} x {} rays", rays.width(), rays.height()),
                fmt::format("at-sensor radiance at {} wavelengths", C));
  QueryTimes times;
  times.rays = n;
  out.L_sensor.assign(n * C, 0.f);
  out.seen.assign(n, Seen::Nothing);
  out.distance_m.assign(n, 0.0);
  out.voxel.assign(n, {0, 0, 0});
  std::vector<std::int64_t> surfaceOfRay(n, -1);  // the triangle met, or the voxel's index into lobes()
  const StoredSurface* surface = query.surface;

  // 1. The first surface along every ray.
  auto start = Clock::now();
  {
    tbb::enumerable_thread_specific<LightFieldStore::Accessor> accessors([&] { return store.accessor(); });
    Progress progress("query: tracing rays", n, query.showProgress && n >= 1'000'000);
    forEachRayInTiles(rays, [&](std::size_t i) {
      const SensorRay ray = rays.ray(i);
      if (surface) {
        if (const auto hit = surface->firstHit(ray.origin_m, ray.direction)) {
          surfaceOfRay[i] = hit->triangle;
          out.distance_m[i] = hit->distance_m;
          out.voxel[i] = surface->voxelOf(hit->triangle);
        }
      } else if (const auto hit = accessors.local().firstSurface(ray.origin_m, ray.direction)) {
        surfaceOfRay[i] = static_cast<std::int64_t>(hit->voxel);
        out.distance_m[i] = hit->distance_m;
        out.voxel[i] = hit->ijk;
      }
      if (i % 4096 == 0) progress.add(4096);
    });
  }
  times.marching_s = secondsSince(start);

  // 2. Lo toward the sensor for surface rays; the sky for rays going up.
  start = Clock::now();
  {
    tbb::enumerable_thread_specific<LightFieldStore::Accessor> accessors([&] { return store.accessor(); });
    tbb::enumerable_thread_specific<std::unique_ptr<SkyAccumulator>> skies(
        [&] { return atmosphere.sky().makeAccumulator(); });
    tbb::enumerable_thread_specific<std::vector<double>> scratch(
        [&] { return std::vector<double>(std::max(C, atmosphere.extraterrestrialIrradiance().size())); });
    tbb::enumerable_thread_specific<std::vector<float>> skyScratch(
        [&] { return std::vector<float>(atmosphere.extraterrestrialIrradiance().size()); });
    forEachRayInTiles(rays, [&](std::size_t i) {
      const SensorRay ray = rays.ray(i);
      float* L = &out.L_sensor[i * C];
      if (surfaceOfRay[i] >= 0) {
        std::vector<double>& Lo = scratch.local();
        const bool front = surface
                               ? surface->radiance(static_cast<std::uint32_t>(surfaceOfRay[i]), -ray.direction,
                                                   query.channels.data(), C, Lo.data())
                               : accessors.local().radianceOfVoxel(static_cast<std::size_t>(surfaceOfRay[i]),
                                                                   -ray.direction, query.channels.data(), C, Lo.data());
        out.seen[i] = front ? Seen::Surface : Seen::SurfaceFromBehind;
        for (std::size_t c = 0; c < C; ++c) L[c] = front ? static_cast<float>(Lo[c]) : 0.f;
      } else if (ray.direction.z > 0 && atmosphere.sky().covers(ray.direction)) {
        // The sky radiance toward the ray's direction: one node of weight 1, not occluded.
        const double one = 1;
        const std::uint8_t open = 0;
        SkyAccumulator& sky = *skies.local();
        sky.addVisible(&ray.direction, &one, &open, 1);
        std::vector<float>& Ls = skyScratch.local();
        sky.finish(Ls.data());
        for (std::size_t c = 0; c < C; ++c) L[c] = Ls[query.channels[c]];
        out.seen[i] = Seen::Sky;
      }
    });
  }
  if (keepParts) {
    out.Lo = out.L_sensor;
    for (std::size_t i = 0; i < n; ++i) {
      if (out.seen[i] == Seen::Sky) std::fill_n(&out.Lo[i * C], C, 0.f);
    }
    out.tau_u.assign(n * C, 0.f);
    out.L_path.assign(n * C, 0.f);
  }
  times.lobes_s = secondsSince(start);

  // 3. τu and L_path per surface ray from a table built for this query's paths.
  std::vector<std::size_t> surfaceRays;
  for (std::size_t i = 0; i < n; ++i) {
    if (surfaceOfRay[i] >= 0) surfaceRays.push_back(i);
  }
  times.surfaceRays = surfaceRays.size();
  for (const Seen s : out.seen) times.skyRays += s == Seen::Sky;
  const auto pathOf = [&](std::size_t i) {
    const SensorRay ray = rays.ray(i);
    const Vec3d point = ray.origin_m + ray.direction * out.distance_m[i];
    return PathGeometry{point, rays.sensorFor(ray, point)};
  };
  start = Clock::now();
  const PathTermTable table(
      atmosphere, Vec3d(0, 0, store.description().origin_m.z), surfaceRays.size(),
      [&](std::size_t k) { return pathOf(surfaceRays[k]); }, query.channels, query.pathTolerance, query.pathCallBudget);
  times.pathTable_s = secondsSince(start);
  times.pathTable = table.quality();
  requireWithinTolerance(table.quality());
  start = Clock::now();
  tbb::enumerable_thread_specific<std::vector<double>> terms([&] { return std::vector<double>(2 * C); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, surfaceRays.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::vector<double>& t = terms.local();
                      for (std::size_t k = r.begin(); k < r.end(); ++k) {
                        const std::size_t i = surfaceRays[k];
                        const PathGeometry path = pathOf(i);
                        table.at(path, t.data(), t.data() + C);
                        out.distance_m[i] = (path.sensor_m - path.surface_m).length();
                        float* L = &out.L_sensor[i * C];
                        for (std::size_t c = 0; c < C; ++c) {
                          L[c] = static_cast<float>(L[c] * t[c] + t[C + c]);  // (14)
                          if (keepParts) {
                            out.tau_u[i * C + c] = static_cast<float>(t[c]);
                            out.L_path[i * C + c] = static_cast<float>(t[C + c]);
                          }
                        }
                      }
                    });
  times.pathTerms_s = secondsSince(start);

  // 4. The share of the ground's sky radiance seen from each sky ray's sensor.
  std::vector<std::size_t> skyRays;
  for (std::size_t i = 0; i < n; ++i) {
    if (out.seen[i] == Seen::Sky) skyRays.push_back(i);
  }
  start = Clock::now();
  const auto skyRayOf = [&](std::size_t k) {
    const SensorRay ray = rays.ray(skyRays[k]);
    return SkyRayGeometry{ray.origin_m, ray.direction};
  };
  const SkyShareTable shares(atmosphere, Vec3d(0, 0, store.description().origin_m.z), skyRays.size(), skyRayOf,
                             query.channels, query.skyShareTolerance, query.skyShareCallBudget);
  times.skyShare = shares.quality();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, skyRays.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::vector<double>& share = terms.local();
                      for (std::size_t k = r.begin(); k < r.end(); ++k) {
                        shares.at(skyRayOf(k), share.data());
                        float* L = &out.L_sensor[skyRays[k] * C];
                        for (std::size_t c = 0; c < C; ++c) L[c] = static_cast<float>(L[c] * share[c]);
                      }
                    });
  times.skyShare_s = secondsSince(start);
  return times;
}

}  // namespace plenoscene
