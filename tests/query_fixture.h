// A small scene simulated in-process and written as a light-field store with its
// atmosphere and materials embedded and its surface sheets, opened again as `plenoscene
// query` opens it, for the sensor tests: a 6 m × 6 m RPV grass plate with a grey sphere
// above it, the built-in clear sky, sun at zenith 30°, azimuth 45°. query() answers from
// the voxel lobes, surfaceQuery() from the store's triangles and sheets. Not a test file
// itself (the glob picks up *_test.cpp only).
#pragma once

#include "atmosphere/embedded_atmosphere.h"
#include "irradiance/direct_irradiance.h"
#include "lightfield/lightfield_file.h"
#include "query/at_sensor_radiance.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"
#include "reflectance/embedded_materials.h"
#include "simulated_scene.h"
#include "store/lobe_error.h"
#include "store/sheet_builder.h"
#include "store/spectral_basis_fit.h"
#include "store/store_description.h"
#include "store/voxel_lobe_builder.h"

#include <memory>

namespace plenoscene::test {

inline json queryScene() {
  json d = baseScene();
  d["materials"]["grass"] = {{"model", "rpv"}, {"rho0", 0.06}, {"k", 0.78}, {"theta", -0.1}};
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 45}};
  d["atmosphere"] = {{"model", "clear_sky"}};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 32}, {"bounces", 1}};
  json ground = rectangle(6, 6, 2 * 24 * 24);
  ground["material"] = "grass";
  d["geometry"] = {ground, sphere(1, 400, {0.3, -0.2, 2.5})};
  return d;
}

struct QueryFixture {
  static constexpr double kVoxelSize_m = 0.25;
  json document;
  std::unique_ptr<Simulated> simulated;
  TempDirectory folder;
  std::string path;
  VoxelLobes written;
  SurfaceSheets writtenSheets;
  LobeError lobeError;
  std::unique_ptr<LightFieldStore> store;
  std::unique_ptr<StoredSurface> surface;
  RebuiltAtmosphere atmosphere;

  explicit QueryFixture(json d = queryScene(), const std::string& basis = "sh", int order = 4,
                        double voxelSize_m = kVoxelSize_m)
      : document(std::move(d)), simulated(simulate(document)) {
    const Scene& scene = simulated->scene;
    const auto lobeBasis = makeLobeBasis(basis, order);
    written = buildVoxelLobes(scene, *simulated->radiance, *lobeBasis, voxelSize_m);
    writtenSheets = buildSurfaceSheets(scene, *simulated->radiance, SphericalHarmonicsBasis(4), voxelSize_m,
                                       scene.accuracy.tolerance);
    lobeError = measureLobeError(scene, *simulated->radiance, *lobeBasis, written, 1, 64);
    StoreDescription description;
    description.grid = scene.grid;
    description.basis = lobeBasis->name();
    description.order = lobeBasis->order();
    description.origin_m = scene.mesh.origin_m;
    description.atmosphere = scene.atmosphere->description();
    description.atmosphereModel = embedAtmosphere(document["sun"], document["atmosphere"], "test.json");
    description.settings = {{"scene", "test.json"}};
    description.materialsModel = embedMaterials(document["materials"], "test.json");
    description.sunBeam = sunBeamIrradiance(scene);
    description.sunZenith_deg = degreesFromRadians(scene.sun.zenith_rad);
    description.sunAzimuth_deg = degreesFromRadians(scene.sun.azimuth_rad);
    // As simulate does: many channels go through the spectral basis when it halves them.
    withSpectralBasis(description, storeSpectralBasis(written, writtenSheets, scene.store.spectralTolerance),
                      scene.store.spectralTolerance);
    path = (folder.path() / "lightfield.vdb").string();
    writeLightField(path, written, description, &writtenSheets);
    store = std::make_unique<LightFieldStore>(LightFieldStore::open(path));
    surface = std::make_unique<StoredSurface>(*store, path);
    atmosphere = atmosphereOfStore(*store, path);
  }

  SensorQuery query() const {
    SensorQuery q;
    q.store = store.get();
    q.atmosphere = atmosphere.atmosphere.get();
    for (std::size_t c = 0; c < store->description().grid.size(); ++c) q.channels.push_back(c);
    return q;
  }

  SensorQuery surfaceQuery() const {
    SensorQuery q = query();
    q.surface = surface.get();
    return q;
  }
};

// The default QueryFixture, built once for the whole test binary: simulating the scene is
// the slow part of the sensor tests.
inline const QueryFixture& sharedQueryFixture() {
  static const QueryFixture fixture;
  return fixture;
}

// A ray set given as a list, sensor at each ray's origin.
class RayList final : public RaySet {
 public:
  explicit RayList(std::vector<SensorRay> rays) : rays_(std::move(rays)) {}
  std::size_t width() const override { return rays_.size(); }
  std::size_t height() const override { return 1; }
  SensorRay ray(std::size_t i) const override { return rays_[i]; }
  nlohmann::json describe() const override { return {{"model", "test rays"}}; }

 private:
  std::vector<SensorRay> rays_;
};

}  // namespace plenoscene::test
