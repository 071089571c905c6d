// How closely a query of the light-field store answers like the scene it came from: on
// the default scene (5 cm pixels) and on a generated town (0.5 m pixels), for a nadir and
// a 30° orthographic view and a pinhole view, every pixel's radiance at the surface from
// the store against formula (13) on the mesh: the facet the Embree ray tracer finds on the
// scene's own mesh along the same ray and its L_o toward the ray (OutgoingRadiance, what
// facets.ply holds). Both store answers side by side: the store's triangles and sheets
// (format 3) and the voxel lobes alone. A pixel is within a bound when both see a front
// surface and every channel is within it; pixels where neither sees one are left out.
// Orthographic pixel grids are shifted by 0.37 and 0.61 pixels off the scene's grid lines,
// where a ray through a shared edge may meet either triangle. Prints a markdown table.
// Not a test: it simulates each scene twice (once through `simulate` for the store, once
// in process for the reference).
// Usage: bench_store_fidelity [--town-facets N] [--no-town] [--figure PNG]
#include "core/freed_memory_reuse.h"
#include "core/units.h"
#include "generate/town_scene.h"
#include "io/canvas.h"
#include "io/colormap.h"
#include "io/plot.h"
#include "query/at_sensor_radiance.h"
#include "query/orthographic_camera.h"
#include "query/pinhole_camera.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"
#include "simulate/pipeline.h"
#include "simulate/run_state.h"
#include "simulate/simulation.h"
#include "study/pixel_agreement.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>

using namespace plenoscene;
namespace fs = std::filesystem;

namespace {

std::string percent(double x) {
  return x >= PixelAgreement::kUnmatched ? "unmatched" : fmt::format("{:.2g} %", 100 * x);
}

// The per-pixel differences of two answers side by side, on one logarithmic colour bar;
// each pixel drawn as kZoom × kZoom.
void writeDifferenceFigure(const std::string& path, const RaySet& rays, const PixelAgreement& left,
                           const PixelAgreement& right, const std::string& subtitle) {
  constexpr int kGap = 16, kZoom = 2;
  const int w = int(rays.width()), h = int(rays.height()), W = 2 * w * kZoom + kGap, H = h * kZoom;
  const ColourBar bar{1e-4, 1, "|store / mesh − 1| (worst channel)", BarPalette::Viridis, AxisScale::Log};
  const RasterFigure figure{"Light-field store against formula (13) on the mesh, per pixel",
                            {subtitle, "left: the store's triangles and radiance sheets; right: its voxel lobes alone",
                             "white: no surface; differences below 1e-4 at the bottom of the bar, above 1 and "
                             "unmatched pixels at its top"},
                            W,
                            H,
                            {bar}};
  const RasterLayout layout = layoutRasterFigure(figure);
  constexpr std::uint32_t kBackground = 0xFF000000u;
  std::vector<std::uint32_t> pixels(std::size_t(W) * H, kBackground);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const int panel = x < w * kZoom + kGap / 2 ? 0 : 1, px = x - panel * (w * kZoom + kGap);
      if (px < 0 || px >= w * kZoom) continue;
      const double d = (panel == 0 ? left : right).map[std::size_t(y / kZoom) * w + px / kZoom];
      if (d == PixelAgreement::kNoSurface) continue;
      const auto rgb = viridis(bar.position(std::max(d, bar.lo)));
      pixels[std::size_t(y) * W + x] = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
    }
  }
  Canvas canvas(layout.width, layout.height);
  canvas.pixels(int(layout.image.x0), int(layout.image.y0), W, H, pixels.data(), kBackground);
  drawRasterFrame(canvas, figure, layout);
  canvas.writePng(path);
}

struct Box {
  Vec3d lo{1e300}, hi{-1e300};
};

Box boxOf(const FacetTable& facets) {
  Box b;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], double(facets.centroid_m[f][a]));
      b.hi[a] = std::max(b.hi[a], double(facets.centroid_m[f][a]));
    }
  }
  return b;
}

std::unique_ptr<RaySet> orthographic(const Box& b, double zenith_deg, double azimuth_deg, double gsd) {
  OrthographicSettings s;
  s.viewZenith_rad = radiansFromDegrees(zenith_deg);
  s.viewAzimuth_rad = radiansFromDegrees(azimuth_deg);
  s.west_m = b.lo.x + 0.37 * gsd;
  s.east_m = b.hi.x + 0.37 * gsd;
  s.south_m = b.lo.y + 0.61 * gsd;
  s.north_m = b.hi.y + 0.61 * gsd;
  s.groundSampleDistance_m = gsd;
  s.sensor = OrthographicSettings::Sensor::AtDistance;
  s.sensorDistance_m = 0;
  return std::make_unique<OrthographicCamera>(s, b.hi.z - b.lo.z + 10);
}

std::unique_ptr<RaySet> pinhole(const Box& b) {
  const Vec3d centre = (b.lo + b.hi) * 0.5, size = b.hi - b.lo;
  PinholeSettings s;
  s.lookAt_m = Vec3d(centre.x, centre.y, b.lo.z);
  s.position_m = s.lookAt_m + Vec3d(-0.6, -0.6, 0.8) * std::max(size.x, size.y);
  s.verticalFov_rad = radiansFromDegrees(50);
  s.width = s.height = 512;
  return std::make_unique<PinholeCamera>(s);
}

void measure(const std::string& name, const std::string& scenePath, const fs::path& folder, double gsd,
             const std::string& figurePath) {
  fmt::print(stderr, "{}: simulate\n", name);
  const SimulateOptions quiet{false, false};
  runSimulate(scenePath, (folder / name).string(), quiet);
  const std::string storePath = (folder / name / "lightfield.vdb").string();
  fmt::print(stderr, "{}: reference in process\n", name);
  const Scene scene = loadScene(scenePath);
  RunState run(scene, false);
  Pipeline::standard().run(run, {Product::OutgoingRadiance});
  const LightFieldStore store = LightFieldStore::open(storePath);
  const StoredSurface surface(store, storePath);
  const RebuiltAtmosphere rebuilt = atmosphereOfStore(store, storePath);
  SensorQuery query = SensorQuery::ofEveryChannel(store, *rebuilt.atmosphere, &surface);
  const Box box = boxOf(scene.facets);
  std::vector<std::pair<std::string, std::unique_ptr<RaySet>>> views;
  views.emplace_back(fmt::format("orthographic nadir, {:g} m pixels", gsd), orthographic(box, 0, 0, gsd));
  views.emplace_back(fmt::format("orthographic 30° / 120°, {:g} m pixels", gsd), orthographic(box, 30, 120, gsd));
  views.emplace_back("pinhole 512 × 512, 50° field, 45° down", pinhole(box));
  for (const auto& [view, rays] : views) {
    std::vector<PixelAgreement> answers;
    for (const bool withSurface : {true, false}) {
      query.surface = withSurface ? &surface : nullptr;
      RayRadiance out;
      computeAtSensorRadiance(query, *rays, true, out);
      const PixelAgreement a = agreementWithMesh(scene, *run.tracer, *run.radiance, *rays, out);
      fmt::print("| {} ({} facets, store {:.1f} MB) | {} | {} | {} | {:.2f} % | {:.2f} % | {} | {} |\n", name,
                 scene.facets.size(), double(fs::file_size(storePath)) / 1e6, view,
                 withSurface ? "triangles and sheets" : "voxel lobes alone", a.pixels, 100 * a.shareWithin1(),
                 100 * a.shareWithin5(), percent(a.quantile(0.99)), percent(a.quantile(1.0)));
      answers.push_back(a);
    }
    if (!figurePath.empty() && &view == &views.front().first) {
      writeDifferenceFigure(figurePath, *rays, answers[0], answers[1],
                            fmt::format("{}, {}; store voxels {:g} m, SH degree {}", name, view, store.voxelSize_m(),
                                        store.basis().order()));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  CLI::App app("Store queries against formula (13) on the mesh, pixel by pixel");
  long townFacets = 20000;
  bool noTown = false;
  std::string figure;
  app.add_option("--town-facets", townFacets, "Facets of the generated town")->check(CLI::PositiveNumber);
  app.add_flag("--no-town", noTown, "The default scene only");
  app.add_option("--figure", figure, "PNG of the default scene's nadir view: both answers' differences per pixel");
  CLI11_PARSE(app, argc, argv);
  const fs::path folder = fs::temp_directory_path() / "plenoscene_bench_store_fidelity";
  fs::create_directories(folder);
  fmt::print(
      "| scene | view | store answer | pixels | within 1 % | within 5 % | 99th percentile | largest |\n"
      "|---|---|---|---|---|---|---|---|\n");
  measure("default scene", "assets/scenes/sphere-over-ground/scene.json", folder, 0.05, figure);
  if (!noTown) {
    TownSceneOptions town;
    town.town.facets = townFacets;
    const TownSceneSummary summary = writeTownScene((folder / "town-scene").string(), town);
    measure("generated town", summary.scenePath, folder, 0.5, "");
  }
  return 0;
}
