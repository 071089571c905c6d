#include "study/sheet_sweep.h"

#include "core/progress.h"
#include "core/units.h"
#include "core/wall_clock.h"
#include "query/orthographic_camera.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"
#include "store/sheet_builder.h"
#include "store/store_description.h"
#include "store/voxel_lobe_builder.h"
#include "study/pixel_agreement.h"
#include "study/voxel_size_sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace plenoscene {
namespace {

// An orthographic view at the surface (L_sensor = Lo) over the facets' box, its pixel grid
// shifted off the scene's grid lines (a ray through a shared edge may meet either triangle).
OrthographicCamera viewOf(const FacetTable& facets, double zenith_deg, double azimuth_deg, double gsd) {
  Vec3d lo(1e300), hi(-1e300);
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(facets.centroid_m[f][a]));
      hi[a] = std::max(hi[a], double(facets.centroid_m[f][a]));
    }
  }
  OrthographicSettings s;
  s.viewZenith_rad = radiansFromDegrees(zenith_deg);
  s.viewAzimuth_rad = radiansFromDegrees(azimuth_deg);
  s.west_m = lo.x + 0.37 * gsd;
  s.east_m = hi.x + 0.37 * gsd;
  s.south_m = lo.y + 0.61 * gsd;
  s.north_m = hi.y + 0.61 * gsd;
  s.groundSampleDistance_m = gsd;
  s.sensor = OrthographicSettings::Sensor::AtDistance;
  s.sensorDistance_m = 0;
  return OrthographicCamera(s, hi.z - lo.z + 10);
}

SheetViewResult measureView(const StudyContext& context, const SensorQuery& query, const OrthographicCamera& view) {
  RayRadiance out;
  computeAtSensorRadiance(query, view, true, out);
  const PixelAgreement a = agreementWithMesh(context.scene, context.tracer, context.radiance, view, out);
  return {a.shareWithin1(), a.shareWithin5(), a.quantile(0.99), a.quantile(1.0)};
}

}  // namespace

SheetSweep runSheetSweep(const StudyContext& context) {
  const Scene& scene = context.scene;
  SheetSweep sweep;
  sweep.channels = fmt::format("{} channels", scene.grid.size());
  sweep.voxelSize_m = sceneVoxelSize(scene);
  sweep.order = scene.store.sheetOrder;
  const SphericalHarmonicsBasis basis(sweep.order);
  const std::unique_ptr<LobeBasis> lobeBasis = makeLobeBasis(scene.store.basis, scene.store.order);
  const VoxelLobes lobes = buildVoxelLobes(scene, context.radiance, *lobeBasis, sweep.voxelSize_m);
  const StoreDescription d = storeDescriptionOf(
      scene, *lobeBasis,
      {{"scene", scene.file}, {"written_by", "plenoscene study"}, {"voxel_size_m", sweep.voxelSize_m}});
  const std::filesystem::path scratch(context.scratchDirectory);
  const std::string lobesOnly = (scratch / "sheets_lobes_only.vdb").string();
  writeLightField(lobesOnly, lobes, d);
  const double lobeBytes = double(std::filesystem::file_size(lobesOnly));
  // Pixels of half the median facet edge (a quarter of the default voxel), at most 250 000
  // per view (40 000 with --quick).
  double area = 0;
  for (std::size_t f = 0; f < scene.facets.size(); ++f) area += scene.facets.valid[f] ? scene.facets.area_m2[f] : 0;
  const double most = context.options.quick ? 4e4 : 2.5e5;
  sweep.pixel_m = std::max(0.25 * defaultVoxelSize(scene.facets), std::sqrt(area / most));
  const OrthographicCamera nadir = viewOf(scene.facets, 0, 0, sweep.pixel_m);
  const OrthographicCamera oblique = viewOf(scene.facets, 30, 120, sweep.pixel_m);
  const std::vector<double> tolerances =
      context.options.quick ? std::vector<double>{2e-3, 2e-2} : std::vector<double>{5e-4, 2e-3, 1e-2, 5e-2};
  Progress progress("study: sheets", tolerances.size(), context.options.showProgress);
  for (const double tolerance : tolerances) {
    SheetRow row;
    row.tolerance = tolerance;
    const auto start = std::chrono::steady_clock::now();
    const SurfaceSheets sheets = buildSurfaceSheets(scene, context.radiance, basis, sweep.voxelSize_m, tolerance);
    row.buildSeconds = secondsSince(start);
    row.sheets = sheets.size();
    row.sheetsPerVoxel = double(sheets.size()) / double(std::max<std::size_t>(1, lobes.voxels.size()));
    sweep.triangles = sheets.triangles.size();
    const std::string path = (scratch / fmt::format("sheets_{:g}.vdb", tolerance)).string();
    writeLightField(path, lobes, d, &sheets);
    row.surfaceBytes = double(std::filesystem::file_size(path)) - lobeBytes;
    const LightFieldStore store = LightFieldStore::open(path);
    const StoredSurface surface(store, path);
    const RebuiltAtmosphere atmosphere = atmosphereOfStore(store, path);
    const SensorQuery query = SensorQuery::ofEveryChannel(store, *atmosphere.atmosphere, &surface);
    row.nadir = measureView(context, query, nadir);
    row.oblique = measureView(context, query, oblique);
    sweep.rows.push_back(row);
    std::filesystem::remove(path);
    progress.add(1);
  }
  std::filesystem::remove(lobesOnly);
  return sweep;
}

StudySection SheetSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Radiance sheets (light-field store surface)";
  StudyTable table({"sheet tolerance", "sheets", "per voxel", "surface (MB)", "build (s)", "nadir within 1 %",
                    "nadir within 5 %", "nadir 99th percentile", "30° within 1 %", "30° within 5 %",
                    "30° 99th percentile"});
  const auto share = [](double x) { return T::number(100 * x, "{:.2f} %"); };
  const auto tail = [](double x) {
    return x >= PixelAgreement::kUnmatched ? T::text("unmatched") : T::number(100 * x, "{:.2g} %");
  };
  for (const SheetRow& r : rows) {
    table.addRow({T::number(r.tolerance, "{:g}"), T::number(double(r.sheets), "{:.0f}"),
                  T::number(r.sheetsPerVoxel, "{:.2f}"), T::number(r.surfaceBytes / 1e6, "{:.2f}"),
                  T::number(r.buildSeconds, "{:.3f}"), share(r.nadir.within1), share(r.nadir.within5),
                  tail(r.nadir.p99), share(r.oblique.within1), share(r.oblique.within5), tail(r.oblique.p99)});
  }
  section.csvFiles.emplace_back("sheets.csv", table);
  LogLogPlot plot{"sheets_bytes.png",
                  "Radiance sheets against the sheet tolerance",
                  "surface bytes in lightfield.vdb",
                  "99th percentile of |store / mesh − 1| (dimensionless)",
                  {}};
  PlotSeries nadirSeries{"nadir view", {}}, obliqueSeries{"30° view", {}};
  for (const SheetRow& r : rows) {
    if (r.nadir.p99 < PixelAgreement::kUnmatched) nadirSeries.points.emplace_back(r.surfaceBytes, r.nadir.p99);
    if (r.oblique.p99 < PixelAgreement::kUnmatched) obliqueSeries.points.emplace_back(r.surfaceBytes, r.oblique.p99);
  }
  plot.series = {nadirSeries, obliqueSeries};
  section.plots.push_back(plot);
  section.markdown = fmt::format(
      "The store's triangles and radiance sheets ({} triangles; voxels of {:g} m, the scene's; diffuse lobes of SH "
      "degree {}) against the sheet tolerance, which bounds how far a facet's lit fraction and diffuse light may be "
      "from its sheet's, relative to its E_in (the default is accuracy.tolerance). A query at the surface through "
      "the triangles against formula (13) of the facet the mesh has there, every pixel of an orthographic view "
      "with {:.3g} m pixels, all {} (a pixel is within a bound when every channel is). Surface bytes: the store "
      "with the surface less the store without it.\n\n{}",
      triangles, voxelSize_m, order, pixel_m, channels, table.markdown());
  return section;
}

}  // namespace plenoscene
