// At-sensor radiance from the store (query/at_sensor_radiance.h, formula 14), checked
// against independent evaluations: the direct formula (13) on each voxel's facets, the
// atmosphere's own path terms, the Embree ray tracer on the mesh, and geometry.
#include "core/error.h"
#include "core/units.h"
#include "query/image_query.h"
#include "query/orthographic_camera.h"
#include "query/pinhole_camera.h"
#include "query_fixture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

using Voxel = LightFieldStore::VoxelCoord;

OrthographicCamera atSurface(double zenith_deg, double azimuth_deg, double gsd_m) {
  OrthographicSettings s;
  s.viewZenith_rad = radiansFromDegrees(zenith_deg);
  s.viewAzimuth_rad = radiansFromDegrees(azimuth_deg);
  const double half = 3 + gsd_m / 2;  // pixel centres on the voxel centres of the 6 m plate
  s.west_m = s.south_m = -half;
  s.east_m = s.north_m = half;
  s.groundSampleDistance_m = gsd_m;
  s.sensor = OrthographicSettings::Sensor::AtDistance;
  s.sensorDistance_m = 0;
  return OrthographicCamera(s, 20);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

TEST_CASE("at-sensor radiance: a nadir view at zero distance returns each voxel's radiance (13)", "[sensor]") {
  // Reference: sampleVoxel, the direct evaluation of formula (13) on the voxel's facets
  // toward the zenith that the lobe was fitted to; tolerance: the lobe error the store
  // measured (measureLobeError, relative to the largest radiance). At zero distance
  // τu = 1 and L_path = 0 exactly (Atmosphere::path's contract), so L_sensor = Lo.
  const QueryFixture& f = sharedQueryFixture();
  const double h = QueryFixture::kVoxelSize_m;
  const OrthographicCamera camera = atSurface(0, 0, h);
  RayRadiance out;
  computeAtSensorRadiance(f.query(), camera, true, out);
  const Scene& scene = f.simulated->scene;
  const VoxelMembers members = binFacets(scene, h);
  std::map<Voxel, std::size_t> memberOf;
  for (std::size_t v = 0; v < members.voxels.size(); ++v) memberOf[members.voxels[v]] = v;
  std::map<std::pair<int, int>, int> topOfColumn;  // brute force: the highest active voxel per column
  for (const auto& v : f.written.voxels) {
    auto [it, inserted] = topOfColumn.emplace(std::pair{v[0], v[1]}, v[2]);
    if (!inserted) it->second = std::max(it->second, v[2]);
  }
  const std::size_t C = scene.grid.size();
  double peak = 0;
  for (float x : f.written.radiance) peak = std::max(peak, double(x));
  std::size_t surface = 0, exact = 0;
  double worst = 0;
  for (std::size_t i = 0; i < camera.size(); ++i) {
    const SensorRay ray = camera.ray(i);
    const Voxel column = f.store->voxelOf(ray.origin_m);
    const auto top = topOfColumn.find({column[0], column[1]});
    if (out.seen[i] == Seen::Nothing) {
      CHECK(top == topOfColumn.end());
      continue;
    }
    REQUIRE(out.seen[i] == Seen::Surface);
    REQUIRE(top != topOfColumn.end());
    CHECK(out.voxel[i] == Voxel{column[0], column[1], top->second});
    ++surface;
    const VoxelSamples direct =
        sampleVoxel(scene, *f.simulated->radiance, members, memberOf.at(out.voxel[i]), {Vec3d(0, 0, 1)});
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t k = i * C + c;
      worst = std::max(worst, std::abs(out.Lo[k] - direct.radiance[c]) / peak);
      exact += out.L_sensor[k] == out.Lo[k] && out.tau_u[k] == 1.f && out.L_path[k] == 0.f;
    }
  }
  CAPTURE(worst, f.lobeError.largest, f.lobeError.rms, surface);
  CHECK(surface == 25 * 25);  // every pixel sees the plate or the sphere
  CHECK(exact == surface * C);
  CHECK(worst <= f.lobeError.largest);
  CHECK(worst <= f.lobeError.rms);  // measured 2.6 % of the peak, against a stated RMS of 4.9 % (RPV lobes, SH 4)
}

TEST_CASE("at-sensor radiance: a sensor moved away follows Lo·τu + L_path of the atmosphere", "[sensor]") {
  // Reference: Atmosphere::path called directly for each path, and the store's own lobe
  // (Accessor::radiance) toward the sensor. 60 sensors at 5 m to 500 m, within 25° of
  // zenith 30°, azimuth 120°, looking at ground points: the query tabulates the path
  // terms; its error must stay well below 1e-3 (the table's own tolerance is 1e-4).
  const QueryFixture& f = sharedQueryFixture();
  const Atmosphere& atmosphere = *f.atmosphere.atmosphere;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<SensorRay> rays;
  const Vec3d axis = directionFromAngles(radiansFromDegrees(30), radiansFromDegrees(120));
  for (int i = 0; i < 60; ++i) {
    const Vec3d target(2.5 * unit(random) - 0.5, -2.8 + unit(random), 0);  // on the plate, clear of the sphere
    const double zenith = radiansFromDegrees(10 + 40 * unit(random)),
                 azimuth = radiansFromDegrees(80 + 80 * unit(random));
    const Vec3d toSensor = directionFromAngles(zenith, azimuth);
    REQUIRE((toSensor ^ axis) > std::cos(radiansFromDegrees(45)));
    const double distance = 5 * std::pow(100.0, unit(random));
    rays.push_back({target + toSensor * distance, -toSensor});
  }
  const RayList list(rays);
  RayRadiance out;
  const QueryTimes times = computeAtSensorRadiance(f.query(), list, true, out);
  const auto access = f.store->accessor();
  const std::size_t C = f.store->description().grid.size();
  double tauError = 0, pathError = 0, sensorError = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    REQUIRE(out.seen[i] == Seen::Surface);
    const Vec3d surface = rays[i].origin_m + rays[i].direction * out.distance_m[i];
    const PathTerms direct = atmosphere.path(surface, rays[i].origin_m);  // origin_m = 0: local = world
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t k = i * C + c;
      const auto& ijk = out.voxel[i];
      const std::optional<double> Lo =
          access.radiance(Vec3d(ijk[0], ijk[1], ijk[2]) * QueryFixture::kVoxelSize_m, -rays[i].direction, c);
      REQUIRE(Lo);
      CHECK(out.Lo[k] == Approx(*Lo).epsilon(1e-6));
      tauError = std::max(tauError, std::abs(out.tau_u[k] / direct.transmittance[c] - 1));
      pathError = std::max(pathError, std::abs(out.L_path[k] / direct.radiance[c] - 1));
      const double expected = *Lo * direct.transmittance[c] + direct.radiance[c];
      sensorError = std::max(sensorError, std::abs(out.L_sensor[k] / expected - 1));
    }
  }
  CAPTURE(tauError, pathError, sensorError, times.pathTable.atmosphereCalls, times.pathTable.largestTauError,
          times.pathTable.largestPathRadianceError);
  CHECK(times.pathTable.largestPathRadianceError <= 1e-4);
  CHECK(tauError <= 1e-4);
  CHECK(pathError <= 5e-4);
  CHECK(sensorError <= 2e-4);
}

TEST_CASE("at-sensor radiance: a sensor placed along a facet's normal sees that facet's voxel", "[sensor]") {
  // Reference: geometry. A sensor 15 m from a facet's centroid along its normal, looking
  // at the centroid, meets first the voxel that holds the centroid, at 15 m less the part
  // of the voxel before it (at most √3·h), when no other surface comes near the line of
  // sight: the ray tracer on the mesh finds nothing before the facet's plane on rays
  // 0.45 m around it (a voxel widens a surface by up to √3·h/2 = 0.22 m).
  const QueryFixture& f = sharedQueryFixture();
  const Scene& scene = f.simulated->scene;
  const double h = QueryFixture::kVoxelSize_m;
  std::vector<SensorRay> rays;
  std::vector<std::size_t> facets;
  for (std::size_t facet = 0; facet < scene.facets.size(); facet += 11) {
    const Vec3d c(scene.facets.centroid_m[facet]), n(scene.facets.normal[facet]);
    const Vec3d sensor = c + n * 15.0;
    const Vec3d side = std::abs(n.z) < 0.9 ? (n % Vec3d(0, 0, 1)).normalized() : Vec3d(1, 0, 0);
    const Vec3d other = n % side;
    bool clear = true;
    for (int k = 0; k < 8 && clear; ++k) {
      const double angle = kPi / 4 * k;
      const Vec3d offset = (side * std::cos(angle) + other * std::sin(angle)) * 0.45;
      const RayTracer::Hit hit = f.simulated->tracer->firstHit(Vec3f(sensor + offset), Vec3f(-n), 20.f);
      clear = hit.facet < 0 || hit.distance_m > 15.0 - 0.5;
    }
    const RayTracer::Hit hit = f.simulated->tracer->firstHit(Vec3f(sensor), Vec3f(-n), 20.f);
    if (!clear || hit.facet < 0 || std::abs(hit.distance_m - 15.0) > 1e-3) continue;
    if (sensor.z < f.store->lowerCorner_m().z) continue;  // below ground
    rays.push_back({sensor, -n});
    facets.push_back(facet);
  }
  REQUIRE(rays.size() > 50);
  const RayList list(rays);
  RayRadiance out;
  computeAtSensorRadiance(f.query(), list, true, out);
  std::size_t same = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Vec3d c(scene.facets.centroid_m[facets[i]]);
    CAPTURE(facets[i], c.x, c.y, c.z);
    REQUIRE(out.seen[i] == Seen::Surface);
    const Voxel expected = f.store->voxelOf(c);
    same += out.voxel[i] == expected;
    // The voxel seen holds the centroid or touches its voxel (the ray may clip a
    // neighbour that holds another part of the surface just before it).
    for (int a = 0; a < 3; ++a) CHECK(std::abs(out.voxel[i][a] - expected[a]) <= 1);
    CHECK(out.distance_m[i] <= 15.0 + 1e-9);
    CHECK(out.distance_m[i] >= 15.0 - std::sqrt(3.0) * h - 1e-9);
  }
  CAPTURE(same, rays.size());
  CHECK(same >= 0.85 * rays.size());
}

TEST_CASE("at-sensor radiance: the paper's three view directions reproduce simulate's L_o per pixel", "[sensor]") {
  // Reference: the facet the Embree ray tracer finds along the same ray, and its L_o
  // toward the view direction from OutgoingRadiance (what facets.ply and the previews of
  // simulate hold, Fig. 8). The store averages a voxel's facets, so pixels on shading
  // edges differ; the bulk must agree to the lobe error.
  const QueryFixture& f = sharedQueryFixture();
  const Scene& scene = f.simulated->scene;
  const std::size_t C = scene.grid.size();
  for (const auto& [zenith_deg, azimuth_deg] : std::vector<std::pair<double, double>>{{0, 0}, {30, 120}, {60, 240}}) {
    CAPTURE(zenith_deg, azimuth_deg);
    const OrthographicCamera camera = atSurface(zenith_deg, azimuth_deg, 0.1);
    RayRadiance out;
    computeAtSensorRadiance(f.query(), camera, true, out);
    const Vec3d toViewer = camera.towardSensor();
    std::vector<double> relative;
    std::size_t agree = 0, pixels = 0;
    std::vector<float> L(C);
    for (std::size_t i = 0; i < camera.size(); ++i) {
      const SensorRay ray = camera.ray(i);
      const RayTracer::Hit hit = f.simulated->tracer->firstHit(Vec3f(ray.origin_m), Vec3f(ray.direction), 1e30f);
      const bool storeSees = out.seen[i] == Seen::Surface || out.seen[i] == Seen::SurfaceFromBehind;
      // Whether a pixel sees a surface, away from the plate's edge (voxels widen it by h/2).
      const Vec3d ground = ray.origin_m + ray.direction * (ray.origin_m.z / -ray.direction.z);
      if (std::max(std::abs(ground.x), std::abs(ground.y)) < 3 - QueryFixture::kVoxelSize_m) {
        ++pixels;
        agree += storeSees == (hit.facet >= 0);
      }
      if (hit.facet < 0 || out.seen[i] != Seen::Surface) continue;
      f.simulated->radiance->toward(static_cast<std::size_t>(hit.facet), {toViewer}, L.data());
      for (std::size_t c = 0; c < C; ++c) {
        REQUIRE(L[c] > 0);
        relative.push_back(std::abs(out.L_sensor[i * C + c] / L[c] - 1));
      }
    }
    REQUIRE(relative.size() > 1000);
    const double median = quantile(relative, 0.5), p90 = quantile(relative, 0.9);
    const double p80 = quantile(relative, 0.8);
    CAPTURE(agree, pixels, median, p80, p90, relative.size());
    CHECK(agree >= 0.99 * pixels);
    // The tail (p90 up to 40 %) is pixels on shadow and silhouette edges, where a 0.25 m
    // voxel mixes lit and shaded facets or the sphere and the ground behind it.
    CHECK(median <= 0.02);
    CHECK(p80 <= 0.05);
  }
}

TEST_CASE("at-sensor radiance: odd sensors give documented results, never NaN", "[sensor]") {
  const QueryFixture& f = sharedQueryFixture();
  const Atmosphere& atmosphere = *f.atmosphere.atmosphere;
  const std::size_t C = f.store->description().grid.size();
  const auto finite = [](const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
  };
  SECTION("a sensor inside the sphere sees its walls from behind: L = L_path alone") {
    // Reference: facets emit from their front only (Lo = 0) and the path radiance of the
    // atmosphere from the wall to the sensor remains (Atmosphere::path directly).
    PinholeSettings s;
    s.position_m = Vec3d(0.3, -0.2, 2.5);
    s.lookAt_m = Vec3d(1.3, -0.2, 2.5);
    s.width = s.height = 16;
    s.verticalFov_rad = radiansFromDegrees(90);
    const PinholeCamera camera(s);
    RayRadiance out;
    const QueryTimes times = computeAtSensorRadiance(f.query(), camera, true, out);
    CHECK(finite(out.L_sensor));
    CAPTURE(times.pathTable.atmosphereCalls, times.pathTable.largestPathRadianceError, times.pathTable.nodes[0],
            times.pathTable.nodes[1], times.pathTable.nodes[2], times.pathTable.nodes[3]);
    for (std::size_t i = 0; i < camera.size(); ++i) {
      REQUIRE(out.seen[i] == Seen::SurfaceFromBehind);
      const SensorRay ray = camera.ray(i);
      const PathTerms direct = atmosphere.path(ray.origin_m + ray.direction * out.distance_m[i], ray.origin_m);
      for (std::size_t c = 0; c < C; ++c) {
        CHECK(out.Lo[i * C + c] == 0.f);
        CHECK(out.L_sensor[i * C + c] == Approx(direct.radiance[c]).epsilon(1e-3));
      }
    }
  }
  SECTION("a camera that sees nothing: every pixel the mask value 0, none on a surface") {
    PinholeSettings s;
    s.position_m = Vec3d(100, 0, 5);
    s.lookAt_m = Vec3d(150, 0, -60);  // every ray goes down, away from the scene
    s.width = s.height = 8;
    const PinholeCamera camera(s);
    RayRadiance out;
    const QueryTimes times = computeAtSensorRadiance(f.query(), camera, false, out);
    CHECK(times.surfaceRays == 0);
    CHECK(times.skyRays == 0);
    CHECK(std::all_of(out.L_sensor.begin(), out.L_sensor.end(), [](float x) { return x == 0.f; }));
    CHECK(std::all_of(out.seen.begin(), out.seen.end(), [](Seen x) { return x == Seen::Nothing; }));
  }
  SECTION("rays going up that meet nothing see the sky radiance toward them, the share left above the sensor") {
    // Reference: SkyRadiance::radiance, the atmosphere's downwelling sky at the ground,
    // times Atmosphere::skyShareAbove (which the query calls itself for 3 rays); from
    // 400 km, above the atmosphere, no sky at all.
    const Vec3d up = directionFromAngles(radiansFromDegrees(40), radiansFromDegrees(200));
    const RayList list({{Vec3d(0, 0, 10), up}, {Vec3d(5, 5, 3000), Vec3d(0, 0, 1)}, {Vec3d(0, 0, 400e3), up}});
    RayRadiance out;
    computeAtSensorRadiance(f.query(), list, true, out);
    const std::vector<double> sky0 = atmosphere.sky().radiance(up), sky1 = atmosphere.sky().radiance(Vec3d(0, 0, 1));
    const std::vector<double> share0 = atmosphere.skyShareAbove(Vec3d(0, 0, 10), up);
    const std::vector<double> share1 = atmosphere.skyShareAbove(Vec3d(5, 5, 3000), Vec3d(0, 0, 1));
    for (std::size_t c = 0; c < C; ++c) {
      CHECK(out.seen[0] == Seen::Sky);
      CHECK(share1[c] < 0.9);
      CHECK(out.L_sensor[c] == Approx(sky0[c] * share0[c]).epsilon(1e-5));
      CHECK(out.L_sensor[C + c] == Approx(sky1[c] * share1[c]).epsilon(1e-5));
      CHECK(out.L_sensor[2 * C + c] == 0.f);
      CHECK(out.Lo[c] == 0.f);
    }
  }
}

TEST_CASE("at-sensor radiance: a camera's sky is tabulated within the estimate it reports", "[sensor][sky]") {
  // Reference: SkyRadiance::radiance times Atmosphere::skyShareAbove, called directly for
  // every 7th pixel of a 100 × 100 pinhole looking level from 3 km (its 5 000 rays above
  // the horizon outnumber the 4 000 calls the table may spend: the query tabulates the share).
  const QueryFixture& f = sharedQueryFixture();
  const Atmosphere& atmosphere = *f.atmosphere.atmosphere;
  PinholeSettings s;
  s.position_m = Vec3d(0, 0, 3000);
  s.lookAt_m = Vec3d(100, 0, 3000);
  s.width = 100, s.height = 100;
  s.verticalFov_rad = radiansFromDegrees(120);
  const PinholeCamera camera(s);
  RayRadiance out;
  const QueryTimes times = computeAtSensorRadiance(f.query(), camera, false, out);
  REQUIRE(times.skyRays > f.query().skyShareCallBudget);
  CHECK_FALSE(times.skyShare.direct);
  const std::size_t C = f.query().channels.size();
  double largest = 0;
  for (std::size_t i = 0; i < camera.size(); i += 7) {
    if (out.seen[i] != Seen::Sky) continue;
    const Vec3d d = camera.ray(i).direction;
    const std::vector<double> sky = atmosphere.sky().radiance(d), share = atmosphere.skyShareAbove(s.position_m, d);
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t k = f.query().channels[c];
      largest = std::max(largest, std::abs(out.L_sensor[i * C + c] - sky[k] * share[k]) / sky[k]);
    }
  }
  CAPTURE(times.skyShare.zenithNodes, times.skyShare.azimuthNodes, times.skyShare.largestError, largest);
  CHECK(times.skyShare.largestError <= f.query().skyShareTolerance);
  CHECK(largest <= times.skyShare.largestError + 1e-6);  // float storage
}

TEST_CASE("at-sensor radiance: an image measures its pixels' spacing on the surface and warns below the voxels",
          "[sensor]") {
  // Reference: a nadir orthographic view of the flat plate, whose neighbouring pixels meet
  // the plate's top at the same height, one ground sample distance apart.
  const QueryFixture& f = sharedQueryFixture();
  const double h = QueryFixture::kVoxelSize_m;
  const SpectralImage coarse = renderSensorImage(f.query(), atSurface(0, 0, h), std::nullopt);
  CHECK(coarse.metadata["surface_pixel_spacing_m"].get<double>() == Approx(h).epsilon(1e-6));
  CHECK_FALSE(coarse.metadata.contains("warnings"));
  const SpectralImage fine = renderSensorImage(f.query(), atSurface(0, 0, h / 8), std::nullopt);
  CHECK(fine.metadata["surface_pixel_spacing_m"].get<double>() == Approx(h / 8).epsilon(1e-6));
  REQUIRE(fine.metadata.contains("warnings"));
  CHECK_THAT(fine.metadata["warnings"][0].get<std::string>(),
             Catch::Contains("8 times finer than the store's 0.25 m voxels"));
}
