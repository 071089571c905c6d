// The scene file reader: JSON → Scene. The format is documented in docs/scene-format.md.
#include "atmosphere/atmosphere_reader.h"
#include "atmosphere/embedded_atmosphere.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "core/memory_budget.h"
#include "core/quadrature_rules.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"
#include "io/coordinate_reference.h"
#include "reflectance/embedded_materials.h"
#include "reflectance/material_reader.h"
#include "scene/background_estimators.h"
#include "scene/band_wavelengths.h"
#include "scene/geo_origin.h"
#include "scene/geometry_types.h"
#include "scene/scene.h"

#include <Imath/ImathMatrix.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

namespace plenoscene {

SkySampling SkySampling::fromTotal(QuadratureRule rule, long samples) {
  const double target = std::sqrt(samples / 4.0);
  long best = 1;
  for (long d = 1; d <= samples; ++d) {
    if (samples % d == 0 && std::abs(double(d) - target) < std::abs(double(best) - target)) best = d;
  }
  if (rule == QuadratureRule::Trapezoid && best < 2) best = 2;
  return productRule(rule, static_cast<int>(best), static_cast<int>(samples / best));
}

SkySampling SkySampling::productRule(QuadratureRule rule, int zenithSamples, int azimuthSamples) {
  SkySampling sky;
  sky.method = SkyMethod::ProductRule;
  sky.zenithRule = rule;
  sky.zenithSamples = zenithSamples;
  sky.azimuthSamples = azimuthSamples;
  return sky;
}

double AccuracySettings::componentShare() const { return tolerance / std::sqrt(double(kComponents)); }

namespace {

SpectralGrid readWavelengths(const JsonReader& w) {
  SpectralGrid grid;
  int forms = int(w.has("list_nm")) + int(w.has("range_nm")) + int(w.has("bands"));
  if (forms != 1) {
    throw InputError(w.whereSelf() + ": give exactly one of \"list_nm\", \"range_nm\", \"bands\"");
  }
  if (w.has("list_nm")) {
    const std::vector<double> list = w.numbers("list_nm");
    try {
      grid = SpectralGrid::fromList(list);
    } catch (const InputError& e) {
      throw InputError(w.where("list_nm") + ": " + e.what());
    }
  } else if (w.has("range_nm")) {
    const std::vector<double> r = w.numbers("range_nm", 3);
    try {
      grid = SpectralGrid::fromRange(r[0], r[1], r[2]);
    } catch (const InputError& e) {
      throw InputError(w.where("range_nm") + ": " + e.what());
    }
  } else {
    std::vector<SpectralChannel> channels;
    for (const JsonReader& band : w.objects("bands")) {
      channels.push_back({band.numberInRange("centre_nm", 1, 1e6), band.numberInRange("fwhm_nm", 0, 1e5)});
      band.finish();
    }
    try {
      grid = SpectralGrid(std::move(channels));
    } catch (const InputError& e) {
      throw InputError(w.where("bands") + ": " + e.what());
    }
  }
  w.finish();
  return grid;
}

// A tolerance in (0, 0.5] at `key`, or `fallback` when absent.
double readTolerance(const JsonReader& o, const std::string& key, double fallback) {
  if (!o.has(key)) return fallback;
  const double t = o.number(key);
  if (!(t > 0 && t <= 0.5)) o.fail(key, "a tolerance in (0, 0.5]");
  return t;
}

// Keys that only some sky rules take: an error naming the key and its rules.
void rejectKeys(const JsonReader& s, const std::vector<std::string>& keys, const std::string& rules) {
  for (const std::string& key : keys) {
    if (s.has(key)) throw InputError(s.where(key) + ": a key of the " + rules + " only, not of this rule");
  }
}

SkySampling readProductRule(const JsonReader& s, SkySampling sky) {
  if (s.has("samples")) {
    if (s.has("zenith_samples") || s.has("azimuth_samples")) {
      throw InputError(s.where("samples") + ": give either samples or zenith_samples and azimuth_samples");
    }
    return SkySampling::fromTotal(sky.zenithRule, s.integer("samples", 2, 1'000'000));
  }
  sky.zenithSamples = static_cast<int>(s.integer("zenith_samples", 1, 100'000, sky.zenithSamples));
  sky.azimuthSamples = static_cast<int>(s.integer("azimuth_samples", 1, 100'000, sky.azimuthSamples));
  if (sky.zenithRule == QuadratureRule::Trapezoid && sky.zenithSamples < 2) {
    s.fail("zenith_samples", "at least 2 for the trapezoid rule");
  }
  return sky;
}

SkySampling readErrorControl(const JsonReader& s, SkySampling sky) {
  sky.latticeDirections = static_cast<int>(s.integer("visibility_directions", 1, 100'000, sky.latticeDirections));
  sky.zenithStrata = static_cast<int>(s.integer("start_strata", 1, 64, sky.zenithStrata));
  sky.maxDepth = static_cast<int>(s.integer("max_depth", 0, 12, sky.maxDepth));
  sky.tolerance = readTolerance(s, "tolerance", 0);
  sky.seed = static_cast<std::uint64_t>(s.integer("seed", 0, std::numeric_limits<long>::max(), 1));
  return sky;
}

SkySampling readSkySampling(const JsonReader& s) {
  SkySampling sky;
  const SkyRule rule = skyRules().get(s, "rule", "adaptive");
  sky.method = rule.method;
  sky.zenithRule = rule.zenith;
  const std::vector<std::string> productKeys{"zenith_samples", "azimuth_samples"};
  const std::vector<std::string> adaptiveKeys{"visibility_directions", "start_strata", "max_depth", "tolerance",
                                              "seed"};
  switch (sky.method) {
    case SkyMethod::ProductRule:
      rejectKeys(s, adaptiveKeys, "rule \"adaptive\"");
      sky = readProductRule(s, sky);
      break;
    case SkyMethod::Lattice:
      rejectKeys(s, adaptiveKeys, "rule \"adaptive\"");
      rejectKeys(s, productKeys, "product rules");
      sky.latticeDirections = static_cast<int>(s.integer("samples", 1, 1'000'000, sky.latticeDirections));
      break;
    case SkyMethod::ErrorControlled:
      rejectKeys(s, productKeys, "product rules");
      rejectKeys(s, {"samples"},
                 "product rules and rule \"fibonacci\" (rule \"adaptive\" takes start_strata and max_depth)");
      sky = readErrorControl(s, sky);
      break;
  }
  s.finish();
  return sky;
}

BackgroundSettings readBackgroundSettings(const JsonReader& b, double defaultTolerance) {
  BackgroundSettings settings;
  settings.tolerance = defaultTolerance;
  settings.estimator = backgroundEstimators().get(b, "estimator", "gathering");
  // "rays" fixes K; without it, error control starts at 64 and stops at "max_rays".
  if (b.has("rays") && b.has("max_rays")) {
    b.fail("max_rays", "no \"max_rays\" beside \"rays\" (\"rays\" fixes K; \"max_rays\" bounds error control)");
  }
  settings.errorControlledRays = !b.has("rays");
  settings.raysPerFacet = static_cast<int>(b.integer("rays", 1, 1'000'000, settings.raysPerFacet));
  settings.maxRaysPerFacet =
      static_cast<int>(b.integer("max_rays", settings.raysPerFacet, 1'000'000, settings.maxRaysPerFacet));
  settings.nearFieldRatio = b.numberInRange("near_field_ratio", 0, 1e6, settings.nearFieldRatio);
  if (b.has("bounces")) {
    const bool isAuto = b.isString("bounces") && b.string("bounces") == "auto";
    settings.bounces = isAuto ? 0 : static_cast<int>(b.integer("bounces", 1, 1000));
  }
  settings.maxBounces = static_cast<int>(b.integer("max_bounces", 1, 1000, settings.maxBounces));
  settings.tolerance = b.numberInRange("tolerance", 1e-12, 1, settings.tolerance);
  settings.skyViaBackground = b.boolean("sky_via_background", settings.skyViaBackground);
  settings.seed = static_cast<std::uint64_t>(b.integer("seed", 0, std::numeric_limits<long>::max(), 1));
  b.finish();
  return settings;
}

Imath::M44d placement(const JsonReader& g, const std::string& translationKey) {
  Imath::M44d m;  // row-vector convention: p' = p · m, applied scale → rotate x, y, z → translate
  const double scale = g.numberInRange("scale", 1e-12, 1e12, 1.0);
  m.scale(Imath::V3d(scale));
  if (g.has("rotate_deg")) {
    const std::vector<double> r = g.numbers("rotate_deg", 3);
    for (int axis = 0; axis < 3; ++axis) {
      Imath::M44d rotation;
      Imath::V3d angles(0, 0, 0);
      angles[axis] = radiansFromDegrees(r[axis]);
      rotation.setEulerAngles(angles);
      m = m * rotation;
    }
  }
  if (g.has(translationKey)) {
    const std::vector<double> t = g.numbers(translationKey, 3);
    Imath::M44d translation;
    translation.setTranslation(Imath::V3d(t[0], t[1], t[2]));
    m = m * translation;
  }
  return m;
}

TriangleMesh readGeometryItem(const JsonReader& g, const std::map<std::string, std::uint32_t>& materialIds,
                              const std::string& baseDirectory) {
  const std::string type = g.string("type");
  const std::string materialName = g.string("material");
  const auto found = materialIds.find(materialName);
  if (found == materialIds.end()) g.fail("material", "the name of a material defined under /materials");
  const std::uint32_t material = found->second;
  const GeometryType& geometry = geometryTypes().get(type, g.where("type"));
  TriangleMesh mesh = geometry.read(g, material, baseDirectory);
  const Imath::M44d m = placement(g, geometry.translationKey);
  for (Vec3d& v : mesh.vertices) v = v * m;
  g.finish();
  return mesh;
}

std::vector<std::size_t> previewChannels(const JsonReader& p, const SpectralGrid& grid) {
  std::vector<std::size_t> channels;
  if (p.has("wavelengths_nm")) {
    for (double w : p.numbers("wavelengths_nm")) {
      const auto channel = grid.find(w);
      if (!channel) p.fail("wavelengths_nm", fmt::format("wavelengths of the scene's grid ({} nm is not one)", w));
      channels.push_back(*channel);
    }
    return channels;
  }
  // Default: every channel of a small grid; for a larger one, those nearest 450, 550, 650 nm.
  if (grid.size() <= 6) {
    for (std::size_t c = 0; c < grid.size(); ++c) channels.push_back(c);
    return channels;
  }
  for (double target : {450.0, 550.0, 650.0}) {
    std::size_t nearest = 0;
    for (std::size_t c = 1; c < grid.size(); ++c) {
      if (std::abs(grid[c].centre_nm - target) < std::abs(grid[nearest].centre_nm - target)) nearest = c;
    }
    if (channels.empty() || channels.back() != nearest) channels.push_back(nearest);
  }
  return channels;
}

// (zenith, azimuth) pairs in degrees; the paper's three directions by default.
std::vector<std::pair<double, double>> readViewDirections(const JsonReader& o) {
  std::vector<std::pair<double, double>> views;
  if (!o.has("view_directions_deg")) {
    for (const auto& [zenith, azimuth] : {std::pair{0.0, 0.0}, {30.0, 120.0}, {60.0, 240.0}}) {
      views.emplace_back(radiansFromDegrees(zenith), radiansFromDegrees(azimuth));
    }
    return views;
  }
  const nlohmann::json& list = o.raw("view_directions_deg");
  if (!list.is_array()) o.fail("view_directions_deg", "an array of [zenith, azimuth] pairs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& pair = list[i];
    const bool ok = pair.is_array() && pair.size() == 2 && pair[0].is_number() && pair[1].is_number() &&
                    pair[0].get<double>() >= 0 && pair[0].get<double>() < 90 && std::isfinite(pair[1].get<double>());
    if (!ok) {
      throw InputError(fmt::format("{}/{}: expected [zenith, azimuth] in degrees with zenith in [0, 90), got {}",
                                   o.where("view_directions_deg"), i, pair.dump()));
    }
    views.emplace_back(radiansFromDegrees(pair[0].get<double>()), radiansFromDegrees(pair[1].get<double>()));
  }
  return views;
}

StoreSettings readStore(const JsonReader& s) {
  StoreSettings store;
  store.enabled = s.boolean("enabled", store.enabled);
  store.basis = s.string("basis", store.basis);
  if (store.basis != "sh" && store.basis != "healpix") s.fail("basis", "\"sh\" or \"healpix\"");
  store.order = static_cast<int>(s.integer("order", 0, 64, store.order));
  if (store.basis == "healpix" && (store.order < 1 || (store.order & (store.order - 1)) != 0)) {
    s.fail("order", "a power of two (HEALPix N_side) for the healpix basis");
  }
  if (store.basis == "sh" && store.order > 16) s.fail("order", "an SH degree in [0, 16]");
  store.voxelSize_m = s.numberInRange("voxel_size_m", 1e-6, 1e6, 0);
  store.halfFloats = s.boolean("half_floats", store.halfFloats);
  store.sheetOrder = static_cast<int>(s.integer("sheet_order", 0, 16, store.sheetOrder));
  store.spectralTolerance = s.numberInRange("spectral_tolerance", 0, 0.05, store.spectralTolerance);
  s.finish();
  return store;
}

void readOutput(const JsonReader& root, Scene& scene) {
  const nlohmann::json empty = nlohmann::json::object();
  const JsonReader o = root.has("output") ? root.object("output") : JsonReader(empty, root.file(), "/output");
  const JsonReader p = o.has("previews") ? o.object("previews") : JsonReader(empty, root.file(), "/output/previews");
  scene.previews.enabled = p.boolean("enabled", true);
  scene.previews.size_px = static_cast<int>(p.integer("size_px", 64, 8192, scene.previews.size_px));
  scene.previews.channels = previewChannels(p, scene.grid);
  p.finish();
  scene.viewDirections_rad = readViewDirections(o);
  if (o.has("store")) scene.store = readStore(o.object("store"));
  o.finish();
}

// study.probes: a world point per probe key (lib/study/probes.h names the keys).
StudySettings readStudy(const JsonReader& s) {
  StudySettings study;
  if (s.has("probes")) {
    const JsonReader p = s.object("probes");
    for (const char* key : {"open_ground_m", "below_occluder_m", "occluder_bottom_m", "occluder_top_m"}) {
      if (!p.has(key)) continue;
      const std::vector<double> point = p.numbers(key, 3);
      const std::string name(key);
      study.probePoints_m.emplace_back(name.substr(0, name.size() - 2), Vec3d(point[0], point[1], point[2]));
    }
    p.finish();
  }
  s.finish();
  return study;
}

// Local coordinates are floats: within 1e6 m of the origin they keep 6 cm, far enough for
// any scene one machine can simulate; farther out (or a vertex at 1e30 that moved the
// automatic origin) facets collapse or become infinite.
void requireLocalExtent(const TriangleMesh& world, const Vec3d& origin,
                        const std::vector<std::size_t>& firstVertexOfItem, const std::vector<JsonReader>& items) {
  constexpr double kLargestLocalCoordinate_m = 1e6;
  std::size_t farthest = 0;
  double largest = 0;
  for (std::size_t v = 0; v < world.vertices.size(); ++v) {
    const Vec3d local = world.vertices[v] - origin;
    const double m = std::max({std::abs(local.x), std::abs(local.y), std::abs(local.z)});
    if (!(m <= largest)) largest = m, farthest = v;
  }
  if (largest <= kLargestLocalCoordinate_m) return;
  const std::size_t item =
      std::upper_bound(firstVertexOfItem.begin(), firstVertexOfItem.end(), farthest) - firstVertexOfItem.begin() - 1;
  const Vec3d& p = world.vertices[farthest];
  throw InputError(fmt::format(
      "{}: a vertex at ({:g}, {:g}, {:g}) m lies {:g} m from the local origin ({:g}, {:g}, {:g}) m; expected every "
      "vertex within {:g} m of it (local coordinates are floats; docs/scene-format.md §10)",
      items[item].whereSelf(), p.x, p.y, p.z, largest, origin.x, origin.y, origin.z, kLargestLocalCoordinate_m));
}

// Formula (13) keeps one visibility bit per facet and sky direction, and the rule its
// directions (local, world: 48 B) and weights (8 B).
void requireSkyMemory(const SkySampling& sky, std::size_t facets, const std::string& where) {
  const double directions = sky.method == SkyMethod::ProductRule
                                ? static_cast<double>(sky.zenithSamples) * sky.azimuthSamples
                                : static_cast<double>(sky.latticeDirections);
  requireMemory(directions * (static_cast<double>(facets) / 8 + 56), where,
                fmt::format("{:g} sky directions for {} facets", directions, facets));
}

// A sun placed from date, time and place in a projected CRS: its azimuth is turned from true
// to grid north (the world frame's +y) by the meridian convergence at the place, which the
// sun object then carries (and the store's embedded atmosphere with it). A convergence the
// scene states itself is kept.
nlohmann::json sunInGridFrame(const nlohmann::json& sun, const std::string& crs, const std::string& where) {
  if (crs.empty() || !sun.is_object() || !sun.contains("date_time_utc") || sun.contains("meridian_convergence_deg") ||
      !sun.contains("latitude_deg") || !sun.contains("longitude_deg") || !sun["latitude_deg"].is_number() ||
      !sun["longitude_deg"].is_number()) {
    return sun;
  }
  nlohmann::json placed = sun;
  try {
    placed["meridian_convergence_deg"] =
        meridianConvergence_deg(crs, sun["latitude_deg"].get<double>(), sun["longitude_deg"].get<double>());
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
  return placed;
}

// The reference spectra of band_wavelengths.h on a grid: the sun's beam at the ground
// (E0 τd at the sun's zenith, at most 85°: cos θs is the same factor at every wavelength),
// alone and reflected by each material (its directional albedo toward the sun).
ReferenceSpectra referenceSpectra(const JsonReader& root, const Sun& sun, const std::string& baseDirectory) {
  return [&root, sun, baseDirectory](const SpectralGrid& grid) {
    const double zenith = std::min(sun.zenith_rad, radiansFromDegrees(85));
    const auto atmosphere = readAtmosphere(root.object("atmosphere"), grid, sun);
    const std::vector<double> tau = atmosphere->directTransmittance(zenith);
    const std::vector<double>& E0 = atmosphere->extraterrestrialIrradiance();
    std::vector<std::vector<double>> spectra(1, std::vector<double>(grid.size()));
    for (std::size_t c = 0; c < grid.size(); ++c) spectra[0][c] = E0[c] * tau[c];
    const Vec3d toSun(std::sin(zenith), 0, std::cos(zenith));
    for (const Material& m : readMaterials(root.object("materials"), grid, DiskFiles::inFolder(baseDirectory))) {
      std::vector<double> reflected(grid.size());
      for (std::size_t c = 0; c < grid.size(); ++c)
        reflected[c] = spectra[0][c] * m.reflectance->directionalAlbedo(toSun, c);
      spectra.push_back(std::move(reflected));
    }
    return spectra;
  };
}

// `sensor_bands`: the file (sorted by centroid) and the tolerance; the weights follow once
// the grid is known (wavelengthsFor).
SensorBandSettings readSensorBandSettings(const JsonReader& root, const std::string& baseDirectory) {
  const JsonReader b = root.object("sensor_bands");
  SensorBandSettings settings;
  const std::filesystem::path given(b.string("file"));
  const std::string file = given.is_absolute() ? given.string() : (std::filesystem::path(baseDirectory) / given).string();
  settings.bands = sortedByCentroid(readSensorBands(file));
  settings.tolerance = readTolerance(b, "tolerance", settings.tolerance);
  b.finish();
  try {
    settings.channels = bandChannels(settings.bands);
  } catch (const InputError& e) {
    throw InputError(b.where("file") + ": " + e.what());
  }
  settings.wavelengthsChosen = !root.has("wavelengths");
  return settings;
}

// The grid for the bands: chosen (no `wavelengths` key) or given, with each band's weights
// and the error it reaches.
SpectralGrid wavelengthsFor(const JsonReader& root, SensorBandSettings& settings, const Sun& sun,
                            const std::string& baseDirectory) {
  ChosenWavelengths chosen;
  if (!settings.wavelengthsChosen) chosen.grid = readWavelengths(root.object("wavelengths"));
  try {
    const ReferenceSpectra spectra = referenceSpectra(root, sun, baseDirectory);
    if (settings.wavelengthsChosen) {
      chosen = wavelengthsForBands(settings.bands, spectra, settings.tolerance);
    } else {
      chosen.error = bandIntegrationError(settings.bands, chosen.grid, spectra);
    }
    settings.weights = bandWeights(settings.bands, chosen.grid);
    settings.largestError = std::move(chosen.error.perBand);
    settings.reference = std::move(chosen.error.reference);
    return chosen.grid;
  } catch (const InputError& e) {
    throw InputError(root.where("sensor_bands") + ": " + e.what());
  }
}

}  // namespace

Scene sceneFromJson(const nlohmann::json& document, const std::string& file, const std::string& baseDirectory) {
  const JsonReader root(document, file);
  Scene scene;
  scene.file = file;
  const std::filesystem::path path(file);
  const std::string stem = path.stem().string();
  scene.name = root.string("name", stem == "scene" ? path.parent_path().filename().string() : stem);
  scene.description = root.string("description", "");
  const bool sensorBands = root.has("sensor_bands");
  if (!sensorBands) scene.grid = readWavelengths(root.object("wavelengths"));
  std::optional<Vec3d> givenOrigin;
  if (root.has("georeference")) {
    const JsonReader geo = root.object("georeference");
    scene.crs = geo.string("crs", "");
    if (geo.has("origin_m")) {
      const std::vector<double> o = geo.numbers("origin_m", 3);
      givenOrigin = Vec3d(o[0], o[1], o[2]);
    }
    geo.finish();
  }
  root.object("sun");  // an object, or an error naming the key; read through the copy below
  const nlohmann::json sunObject = sunInGridFrame(document.at("sun"), scene.crs, root.where("georeference"));
  scene.sun = readSun(JsonReader(sunObject, file, "/sun"));

  if (sensorBands) {  // the wavelengths may be chosen for the bands, with the sun's beam
    scene.sensorBands = readSensorBandSettings(root, baseDirectory);
    scene.grid = wavelengthsFor(root, *scene.sensorBands, scene.sun, baseDirectory);
  }
  scene.materials = readMaterials(root.object("materials"), scene.grid, DiskFiles::inFolder(baseDirectory));
  scene.materialsModel = std::make_shared<const nlohmann::json>(
      embedMaterials(document.at("materials"), (std::filesystem::path(baseDirectory) / "input").string()));

  scene.atmosphere = readAtmosphere(root.object("atmosphere"), scene.grid, scene.sun);
  scene.atmosphereModel =
      std::make_shared<const nlohmann::json>(embedAtmosphere(sunObject, document.at("atmosphere"), file));

  const nlohmann::json empty = nlohmann::json::object();
  if (root.has("effects")) scene.effects = readEffectsSettings(root.object("effects"));
  scene.background.tolerance = scene.effects.tolerance;
  if (root.has("accuracy")) {
    const JsonReader accuracy = root.object("accuracy");
    scene.accuracy.tolerance = readTolerance(accuracy, "tolerance", scene.accuracy.tolerance);
    const std::string edges =
        accuracy.string("shadow_edges", scene.accuracy.areaAveragedShadowEdges ? "area" : "centroid");
    if (edges != "area" && edges != "centroid") accuracy.fail("shadow_edges", "\"area\" or \"centroid\"");
    scene.accuracy.areaAveragedShadowEdges = edges == "area";
    scene.sky =
        readSkySampling(accuracy.has("sky") ? accuracy.object("sky") : JsonReader(empty, file, "/accuracy/sky"));
    if (accuracy.has("background")) {
      scene.background = readBackgroundSettings(accuracy.object("background"), scene.effects.tolerance);
    }
    accuracy.finish();
  }
  checkEffectsAgainstBackground(scene.effects, scene.background, file);
  readOutput(root, scene);
  if (root.has("study")) scene.study = readStudy(root.object("study"));

  std::map<std::string, std::uint32_t> materialIds;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    materialIds[scene.materials[i].name] = static_cast<std::uint32_t>(i);
  }
  TriangleMesh world;
  const std::vector<JsonReader> items = root.objects("geometry");
  if (items.empty()) throw InputError(root.where("geometry") + ": the scene has no geometry");
  std::vector<std::size_t> firstVertexOfItem;
  for (const JsonReader& item : items) {
    firstVertexOfItem.push_back(world.vertices.size());
    world.append(readGeometryItem(item, materialIds, baseDirectory));
  }

  const Vec3d origin = givenOrigin ? *givenOrigin : chooseLocalOrigin(world);
  requireLocalExtent(world, origin, firstVertexOfItem, items);
  requireSkyMemory(scene.sky, world.triangleCount(), root.where("accuracy") + "/sky");
  scene.mesh = LocalMesh::build(world, origin);
  scene.facets = FacetTable::build(world, origin);
  if (std::none_of(scene.facets.valid.begin(), scene.facets.valid.end(), [](std::uint8_t v) { return v != 0; })) {
    throw InputError(
        fmt::format("{}: none of the {} triangles of the geometry has a non-zero area; expected at "
                    "least one surface",
                    root.where("geometry"), scene.facets.size()));
  }
  root.finish();
  return scene;
}

Scene loadScene(const std::string& path) {
  const nlohmann::json document = JsonReader::parseFile(path);
  return sceneFromJson(document, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace plenoscene
