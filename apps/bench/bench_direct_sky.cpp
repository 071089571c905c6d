// Benchmark of the foundation stages on the default scene: E_dir + E_sky wall time, the
// pipeline's rays per second against a bare Embree loop over the same rays in the same
// run, and the whole `simulate` run (background included, default settings) at 3 and at
// 211 wavelengths. Prints one table; every
// figure states its unit and whether higher is better. Not a test: numbers depend on the
// machine, so compare the ratios, which are measured side by side.
#include "core/freed_memory_reuse.h"
#include "core/json_reader.h"
#include "core/local_frame.h"
#include "irradiance/direct_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "irradiance/sky_quadrature.h"
#include "simulate/simulation.h"
#include "trace/ray_tracer.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

using namespace plenoscene;

namespace {

using Clock = std::chrono::steady_clock;

// Median wall time of `repeats` runs of `work`, in seconds.
double medianSeconds(int repeats, const std::function<void()>& work) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    work();
    t.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The rays the direct and sky stages trace, as structure-of-arrays per facet.
struct RaySet {
  std::vector<Vec3f> origins, directions;
  std::vector<std::size_t> firstRayOfFacet;  // facets + 1 entries
};

RaySet raysOfPipeline(const Scene& scene) {
  RaySet rays;
  const SkyQuadrature q = SkyQuadrature::make(scene.sky);
  const Vec3d s = scene.sun.towardSun();
  const Vec3f sun(float(s.x), float(s.y), float(s.z));
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    rays.firstRayOfFacet.push_back(rays.origins.size());
    if (!scene.facets.valid[f]) continue;
    const Vec3f origin = rayOriginAbove(scene.facets, f);
    const Vec3f& n = scene.facets.normal[f];
    if ((n ^ sun) > 0) {
      rays.origins.push_back(origin);
      rays.directions.push_back(sun);
    }
    const LocalFrame frame = LocalFrame::fromNormal(Vec3d(n.x, n.y, n.z));
    for (const Vec3d& local : q.localDirections) {
      const Vec3d d = frame.worldFromLocal(local);
      if (!scene.atmosphere->sky().covers(d)) continue;
      rays.origins.push_back(origin);
      rays.directions.emplace_back(float(d.x), float(d.y), float(d.z));
    }
  }
  rays.firstRayOfFacet.push_back(rays.origins.size());
  return rays;
}

// A bare Embree scene of the same triangles with the same build settings.
struct BareEmbree {
  RTCDevice device;
  RTCScene scene;
  explicit BareEmbree(const Scene& s) {
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, s.mesh.vertices_m.size()));
    for (std::size_t i = 0; i < s.mesh.vertices_m.size(); ++i) {
      v[3 * i] = s.mesh.vertices_m[i].x, v[3 * i + 1] = s.mesh.vertices_m[i].y, v[3 * i + 2] = s.mesh.vertices_m[i].z;
    }
    auto* t = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, s.mesh.triangles.size()));
    for (std::size_t i = 0; i < s.mesh.triangles.size(); ++i) std::copy_n(s.mesh.triangles[i].begin(), 3, t + 3 * i);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
  }
  ~BareEmbree() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }

  // rtcOccluded16 over each facet's rays, facets in parallel: the loop with nothing else.
  std::size_t trace(const RaySet& rays) const {
    std::vector<std::uint8_t> hit(rays.origins.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.firstRayOfFacet.size() - 1, 16), [&](const auto& r) {
      enableFlushToZeroForThisThread();
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      RTCRay16 packet;
      int valid[16];
      for (std::size_t f = r.begin(); f != r.end(); ++f) {
        for (std::size_t first = rays.firstRayOfFacet[f]; first < rays.firstRayOfFacet[f + 1]; first += 16) {
          const std::size_t n = std::min<std::size_t>(16, rays.firstRayOfFacet[f + 1] - first);
          for (std::size_t k = 0; k < 16; ++k) {
            const std::size_t i = first + std::min(k, n - 1);
            valid[k] = k < n ? -1 : 0;
            packet.org_x[k] = rays.origins[i].x, packet.org_y[k] = rays.origins[i].y,
            packet.org_z[k] = rays.origins[i].z;
            packet.dir_x[k] = rays.directions[i].x, packet.dir_y[k] = rays.directions[i].y;
            packet.dir_z[k] = rays.directions[i].z;
            packet.tnear[k] = 0, packet.tfar[k] = std::numeric_limits<float>::infinity();
            packet.mask[k] = ~0u, packet.time[k] = 0, packet.flags[k] = 0;
          }
          rtcOccluded16(valid, scene, &context, &packet);
          for (std::size_t k = 0; k < n; ++k) hit[first + k] = packet.tfar[k] < 0;
        }
      }
    });
    return static_cast<std::size_t>(std::count(hit.begin(), hit.end(), 1));
  }
};

// A copy of the scene with 211 bands (400-2500 nm at 10 nm) or its own wavelengths, with
// every default stage (background, outgoing radiance, store) or the foundation stages only.
std::string sceneCopy(const std::string& scenePath, const std::string& folder, bool hyperspectral, bool background) {
  nlohmann::json scene = JsonReader::parseFile(scenePath);
  if (hyperspectral) {
    scene["wavelengths"] = {{"range_nm", {400, 2500, 10}}};
    for (auto& material : scene["materials"]) material = {{"reflectance", 0.2}};  // tables may not span 400-2500 nm
    scene["output"] = {{"previews", {{"wavelengths_nm", {450, 550, 650}}}}};
  }
  if (!background) {  // the foundation stages only: no background, no light-field store
    scene["accuracy"]["background"] = {{"estimator", "none"}};
    scene["output"]["store"] = {{"enabled", false}};
  }
  const std::string path =
      fmt::format("{}/scene-{}-{}.json", folder, hyperspectral ? "211" : "own", background ? "bkg" : "nobkg");
  std::ofstream(path) << scene.dump();
  return path;
}

void row(const std::string& figure, double value, const std::string& unit, const std::string& better,
         const std::string& target) {
  fmt::print("| {:<52} | {:>12.4g} | {:<10} | {:<6} | {:<12} |\n", figure, value, unit, better, target);
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  const std::string scenePath = argc > 1 ? argv[1] : "assets/scenes/sphere-over-ground/scene.json";
  const int repeats = 7;
  const Scene scene = loadScene(scenePath);
  const RayTracer tracer(scene.mesh, scene.facets);

  std::uint64_t pipelineRays = 0;
  const SkyQuadrature quadrature = SkyQuadrature::make(scene.sky);
  const double pipeline_s = medianSeconds(repeats, [&] {
    StageStats direct, sky;
    computeDirectIrradiance(scene, tracer, direct);
    computeSkyIrradiance(scene, tracer, quadrature, sky, false);
    pipelineRays = direct.rays + sky.rays;
  });
  const RaySet rays = raysOfPipeline(scene);
  const BareEmbree bare(scene);
  const double bare_s = medianSeconds(repeats, [&] { bare.trace(rays); });

  const std::string folder = std::filesystem::temp_directory_path() / "plenoscene-bench";
  std::filesystem::create_directories(folder);
  SimulateOptions quiet;
  quiet.showProgress = false;
  double run_s[2][2];  // [background][hyperspectral]
  for (bool background : {false, true}) {
    for (bool hyperspectral : {false, true}) {
      const std::string copy = sceneCopy(scenePath, folder, hyperspectral, background);
      run_s[background][hyperspectral] = medianSeconds(5, [&] { runSimulate(copy, folder + "/run", quiet); });
    }
  }

  fmt::print("Default scene: {} facets, {} sky directions ({} {}x{}), {} wavelengths; median of {} runs\n\n",
             scene.facets.size(), SkyQuadrature::make(scene.sky).size(), nameOf(scene.sky.zenithRule),
             scene.sky.zenithSamples, scene.sky.azimuthSamples, scene.grid.size(), repeats);
  fmt::print("| {:<52} | {:>12} | {:<10} | {:<6} | {:<12} |\n", "figure", "value", "unit", "better", "target");
  fmt::print("|{:-<54}|{:->14}|{:-<12}|{:-<8}|{:-<14}|\n", "", "", "", "", "");
  row("E_dir + E_sky wall time", pipeline_s, "s", "lower", "< 0.1");
  row("rays traced by E_dir + E_sky (same rays in both loops)", double(pipelineRays), "rays", "-", "");
  row("pipeline rays per second", pipelineRays / pipeline_s / 1e6, "Mrays/s", "higher", "");
  row("bare Embree rtcOccluded16 loop, same rays", rays.origins.size() / bare_s / 1e6, "Mrays/s", "higher", "");
  row("ratio pipeline / bare Embree", (pipelineRays / pipeline_s) / (rays.origins.size() / bare_s), "", "higher",
      ">= 0.7");
  row("simulate, E_dir + E_sky, 3 wavelengths, outputs included", run_s[0][0], "s", "lower", "< 1");
  row("simulate, E_dir + E_sky, 211 bands (400-2500 nm)", run_s[0][1], "s", "lower", "");
  row("ratio 211 bands / 3 wavelengths (E_dir + E_sky)", run_s[0][1] / run_s[0][0], "", "lower", "<= 3");
  row("simulate, all default stages, 3 wavelengths", run_s[1][0], "s", "lower", "");
  row("simulate, all default stages, 211 bands", run_s[1][1], "s", "lower", "");
  row("ratio 211 bands / 3 wavelengths (all default stages)", run_s[1][1] / run_s[1][0], "", "lower", "");
  return 0;
}
