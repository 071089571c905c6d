#include "simulate/simulation.h"

#include "atmosphere/embedded_atmosphere.h"
#include "core/json_reader.h"
#include "core/wall_clock.h"
#include "irradiance/direct_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "io/atomic_file.h"
#include "simulate/facet_preview.h"
#include "simulate/ply_writer.h"
#include "core/process_usage.h"
#include "core/units.h"
#include "radiance/outgoing_radiance.h"
#include "lightfield/lightfield_file.h"
#include "store/lobe_error.h"
#include "store/voxel_lobe_builder.h"
#include "simulate/effects_planner.h"
#include "simulate/report.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

namespace plenoscene {
namespace {

using Clock = std::chrono::steady_clock;

// Runs a stage that times itself and adds its processor time and the memory left after it.
template <class Work>
void measured(StageStats& stats, Work&& work) {
  const double cpu0 = processCpuSeconds();
  work();
  stats.cpuSeconds = processCpuSeconds() - cpu0;
  stats.residentMiB = residentMemory_MiB();
}

// Share of sun-via-background in E_bkg per facet and channel (the paper's Fig. 7); 0 where E_bkg = 0.
SpectralField sunShareOf(const BackgroundResult& bkg) {
  SpectralField share("bkg_sun_share", "1", bkg.E_bkg.grid, bkg.E_bkg.facetCount);
  for (std::size_t i = 0; i < share.values.size(); ++i) {
    share.values[i] = bkg.E_bkg.values[i] > 0 ? bkg.E_bkg_sun.values[i] / bkg.E_bkg.values[i] : 0.f;
  }
  return share;
}

SpectralField sumOf(const std::string& name, const SpectralField& a, const SpectralField& b) {
  SpectralField sum(name, a.unit, a.grid, a.facetCount);
  for (std::size_t i = 0; i < sum.values.size(); ++i) sum.values[i] = a.values[i] + b.values[i];
  return sum;
}

// Pictures of some fields seen from one camera.
struct PreviewSet {
  PreviewCamera camera;
  std::vector<const SpectralField*> fields;
};

std::vector<std::string> writePreviews(const Scene& scene, const RayTracer& tracer, const std::vector<PreviewSet>& sets,
                                       const std::string& folder) {
  std::filesystem::create_directories(folder);
  // Fields of one name (e.g. L_o toward every view direction) share one colour scale.
  std::map<std::string, ColourScale> scales;
  for (const PreviewSet& set : sets) {
    for (const SpectralField* field : set.fields) {
      const ColourScale s = colourScaleOf(*field, scene.previews.channels, scene.facets);
      auto [it, inserted] = scales.emplace(field->name, s);
      if (!inserted) it->second = {std::min(it->second.lo, s.lo), std::max(it->second.hi, s.hi)};
    }
  }
  struct Picture {
    std::size_t image;
    const SpectralField* field;
    std::size_t channel;
    std::string name;
  };
  std::vector<FacetImage> images;
  std::vector<Picture> pictures;
  for (const PreviewSet& set : sets) {
    images.push_back(castFacetImage(scene, tracer, set.camera, scene.previews.size_px));
    for (const SpectralField* field : set.fields) {
      for (std::size_t c : scene.previews.channels) {
        pictures.push_back({images.size() - 1, field, c,
                            fmt::format("{}_{}{}_{}.png", field->name, scene.grid.label(c), field->qualifier,
                                        set.camera.name)});
      }
    }
  }
  // PNG compression dominates: pictures are encoded in parallel.
  tbb::parallel_for(std::size_t{0}, pictures.size(), [&](std::size_t i) {
    const Picture& p = pictures[i];
    const FacetImage& image = images[p.image];
    const std::string title = fmt::format("{}{} at {} — {} — {}", p.field->name, p.field->qualifier,
                                          scene.grid.label(p.channel), image.camera.title, scene.name);
    writeFacetPreview(folder + "/" + p.name, image, *p.field, p.channel, scales.at(p.field->name), title);
  });
  std::vector<std::string> written;
  for (const Picture& p : pictures) written.push_back("previews/" + p.name);
  return written;
}

// Lobes per voxel, their reconstruction error, and lightfield.vdb.
template <class Timed>
nlohmann::json writeStore(const Scene& scene, const OutgoingRadiance& radiance, const std::string& path, Timed& timed) {
  // What rebuilds the sun and the atmosphere from the store alone (a query needs them).
  const nlohmann::json document = JsonReader::parseFile(scene.file);
  const nlohmann::json atmosphereModel = embedAtmosphere(document.at("sun"), document.at("atmosphere"), scene.file);
  const std::unique_ptr<LobeBasis> basis = makeLobeBasis(scene.store.basis, scene.store.order);
  const double voxelSize = scene.store.voxelSize_m > 0 ? scene.store.voxelSize_m : defaultVoxelSize(scene.facets);
  VoxelLobes lobes;
  timed("store lobes", [&] { lobes = buildVoxelLobes(scene, radiance, *basis, voxelSize); });
  LobeError error;
  timed("store lobe error", [&] {
    error = measureLobeError(scene, radiance, *basis, lobes, std::max<std::size_t>(1, lobes.voxels.size() / 500), 64);
  });
  StoreDescription d;
  d.grid = scene.grid;
  d.basis = basis->name();
  d.order = basis->order();
  d.origin_m = scene.mesh.origin_m;
  d.crs = scene.crs;
  d.sunZenith_deg = degreesFromRadians(scene.sun.zenith_rad);
  d.sunAzimuth_deg = degreesFromRadians(scene.sun.azimuth_rad);
  d.atmosphere = scene.atmosphere->description();
  d.atmosphereModel = atmosphereModel;
  d.settings = {{"scene", scene.file},
                {"sky", {{"rule", nameOf(scene.sky.zenithRule)}, {"zenith_samples", scene.sky.zenithSamples},
                         {"azimuth_samples", scene.sky.azimuthSamples}}},
                {"background_rays", scene.background.raysPerFacet},
                {"voxel_size_m", voxelSize}};
  d.halfFloats = scene.store.halfFloats;
  timed("write lightfield.vdb", [&] { writeLightField(path, lobes, d); });
  const double fileBytes = static_cast<double>(std::filesystem::file_size(path));
  const std::size_t V = std::max<std::size_t>(1, lobes.voxels.size());
  return {{"file", "lightfield.vdb"},
          {"basis", d.basis},
          {"order", d.order},
          {"coefficients_per_lobe", basis->size()},
          {"voxel_size_m", voxelSize},
          {"active_voxels", lobes.voxels.size()},
          {"file_bytes", fileBytes},
          {"file_bytes_per_voxel", fileBytes / V},
          {"value_bytes_per_voxel", (lobes.channels + 1) * basis->size() * (d.halfFloats ? 2 : 4) + 4},
          {"reconstruction_error", {{"against", "direct evaluation of formula (13) at 64 golden-spiral directions"},
                                    {"rms_relative", error.rms},
                                    {"largest_relative", error.largest},
                                    {"voxels_checked", error.voxelsChecked}}}};
}

}  // namespace

IrradianceResult computeIrradiance(const Scene& scene, const RayTracer& tracer, bool showProgress) {
  IrradianceResult result;
  const auto planningStart = Clock::now();
  StageStats planning;
  std::unique_ptr<const EffectsPlanner> plan;
  measured(planning, [&] { plan = std::make_unique<const EffectsPlanner>(scene); });
  const EffectsPlanner& planner = *plan;
  planning.name = "effects planner";
  planning.method = fmt::format("occluder bounds ({:.1f} MiB), {} of {} facets with no geometry above their plane",
                                planner.bytes() / 1048576.0, planner.openFacets(),
                                scene.facets.size() - scene.facets.degenerateCount);
  planning.seconds = secondsSince(planningStart);
  result.stages.push_back(planning);
  result.stages.emplace_back();
  measured(result.stages.back(), [&] {
    result.E_dir = computeDirectIrradiance(scene, tracer, result.stages.back(), planner.shadowRayFacets());
  });
  result.stages.emplace_back();
  result.quadrature = SkyQuadrature::make(scene.sky);
  measured(result.stages.back(), [&] {
    result.E_sky = computeSkyIrradiance(scene, tracer, result.quadrature, result.stages.back(), showProgress,
                                        &result.skyVisibility, &planner.skyRays());
  });
  const BackgroundDecision background = planner.planBackground(result.E_dir, result.E_sky);
  result.background = background.compute ? computeBackgroundIrradiance(scene, tracer, result.E_dir, result.E_sky,
                                                                       showProgress, &planner.gatheringRays())
                                         : noBackground(scene);
  result.stages.insert(result.stages.end(), result.background.stages.begin(), result.background.stages.end());
  result.E_in = sumOf("E_in", sumOf("E_in", result.E_dir, result.E_sky), result.background.E_bkg);  // (1)
  result.effects = planner.report(result.E_dir, result.E_in, background, result.background);
  return result;
}

nlohmann::json runSimulate(const std::string& scenePath, const std::string& outputDirectory,
                           const SimulateOptions& options) {
  const auto start = Clock::now();
  std::vector<StageStats> stages;
  const auto timed = [&](const std::string& name, auto&& work) {
    const auto t0 = Clock::now();
    StageStats s;
    measured(s, work);
    s.name = name;
    s.seconds = secondsSince(t0);
    stages.push_back(s);
  };
  Scene scene;
  timed("read scene", [&] { scene = loadScene(scenePath); });
  std::unique_ptr<RayTracer> tracer;
  timed("build Embree scene", [&] { tracer = std::make_unique<RayTracer>(scene.mesh, scene.facets); });
  IrradianceResult irradiance = computeIrradiance(scene, *tracer, options.showProgress);
  stages.insert(stages.end(), irradiance.stages.begin(), irradiance.stages.end());

  std::filesystem::create_directories(outputDirectory);
  const BackgroundResult& bkg = irradiance.background;
  std::vector<const SpectralField*> fields{&irradiance.E_dir, &irradiance.E_sky};
  std::vector<const SpectralField*> pictured{&irradiance.E_dir, &irradiance.E_sky};
  const SpectralField sunShare = sunShareOf(bkg);
  if (scene.background.estimator != BackgroundSettings::Estimator::None) {
    fields.insert(fields.end(), {&bkg.E_bkg, &bkg.E_bkg_sun, &bkg.E_bkg_sky, &sunShare});
    pictured.insert(pictured.end(), {&bkg.E_bkg});
    if (scene.background.estimator == BackgroundSettings::Estimator::Gathering) fields.push_back(&bkg.E_bkg_stderr);
  }
  fields.push_back(&irradiance.E_in);
  pictured.push_back(&irradiance.E_in);
  // Formula (13) toward the scene's view directions.
  const OutgoingRadiance radiance(scene, irradiance.quadrature, irradiance.skyVisibility, irradiance.E_dir,
                                  irradiance.E_sky, bkg);
  std::vector<SpectralField> L_o;
  timed("outgoing radiance", [&] { L_o = outgoingRadianceFields(scene, radiance, scene.viewDirections_rad); });
  for (const SpectralField& f : L_o) fields.push_back(&f);

  std::vector<std::string> outputs{"facets.ply"};
  timed("write facets.ply", [&] { writeFacetsPly(outputDirectory + "/facets.ply", scene, fields); });
  if (options.writePreviews && scene.previews.enabled) {
    timed("write previews", [&] {
      std::vector<PreviewSet> sets{{PreviewCamera::top(), pictured}, {PreviewCamera::side(), pictured}};
      for (std::size_t d = 0; d < L_o.size(); ++d) {  // the paper's Fig. 8: each seen from its own direction
        const auto& [zenith, azimuth] = scene.viewDirections_rad[d];
        sets.push_back({PreviewCamera::along(zenith, azimuth, "view"), {&L_o[d]}});
      }
      const auto written = writePreviews(scene, *tracer, sets, outputDirectory + "/previews");
      outputs.insert(outputs.end(), written.begin(), written.end());
    });
  }
  tracer.reset();  // the store traces no ray: its peak memory need not hold the Embree scene too
  nlohmann::json storeReport;
  if (scene.store.enabled) {
    storeReport = writeStore(scene, radiance, outputDirectory + "/lightfield.vdb", timed);
    outputs.push_back("lightfield.vdb");
  }
  outputs.push_back("report.json");
  nlohmann::json report = makeReport(scene, fields, stages, outputs, secondsSince(start));
  addBackgroundToReport(report, scene, bkg);
  report["effects"] = irradiance.effects;
  if (!storeReport.is_null()) report["store"] = storeReport;
  report["outgoing_radiance"] = {
      {"formula", "(13): sun, sky through the visible quadrature nodes, background through the transport rows"},
      {"view_directions", L_o.size()},
      {"incident_distribution_bytes_per_facet", radiance.incidentBytesPerFacet()}};
  writeTextFileAtomically(outputDirectory + "/report.json", report.dump(2) + "\n");
  return report;
}

}  // namespace plenoscene
