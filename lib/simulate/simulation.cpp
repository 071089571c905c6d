#include "simulate/simulation.h"

#include "core/units.h"
#include "core/wall_clock.h"
#include "io/atomic_file.h"
#include "io/run_output_folder.h"
#include "lightfield/lightfield_file.h"
#include "simulate/accuracy_report.h"
#include "simulate/facet_preview.h"
#include "simulate/pipeline.h"
#include "simulate/ply_writer.h"
#include "simulate/report.h"
#include "simulate/stage.h"
#include "store/store_description.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

namespace plenoscene {
namespace {

using Clock = std::chrono::steady_clock;

// Share of sun-via-background in E_bkg per facet and channel (the paper's Fig. 7); 0 where E_bkg = 0.
SpectralField sunShareOf(const BackgroundResult& bkg) {
  SpectralField share("bkg_sun_share", "1", bkg.E_bkg.grid, bkg.E_bkg.facetCount);
  for (std::size_t i = 0; i < share.values.size(); ++i) {
    share.values[i] = bkg.E_bkg.values[i] > 0 ? bkg.E_bkg_sun.values[i] / bkg.E_bkg.values[i] : 0.f;
  }
  return share;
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
  std::map<std::string, std::vector<const SpectralField*>> byName;
  for (const PreviewSet& set : sets) {
    for (const SpectralField* field : set.fields) {
      auto& named = byName[field->name];
      if (std::find(named.begin(), named.end(), field) == named.end()) named.push_back(field);
    }
  }
  std::string wavelengths;
  for (std::size_t c : scene.previews.channels) wavelengths += (wavelengths.empty() ? "" : ", ") + scene.grid.label(c);
  std::map<std::string, PictureScale> scales;
  for (const auto& [name, fields] : byName) {
    const std::string views = fields.size() > 1 ? fmt::format(" and {} view directions", fields.size()) : "";
    scales[name] = {colourScaleOf(fields, scene.previews.channels, scene.facets), wavelengths + views, {}};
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
        pictures.push_back(
            {images.size() - 1, field, c,
             fmt::format("{}_{}{}_{}.png", field->name, scene.grid.label(c), field->qualifier, set.camera.name)});
      }
    }
  }
  // PNG compression dominates: pictures are encoded in parallel.
  tbb::parallel_for(std::size_t{0}, pictures.size(), [&](std::size_t i) {
    const Picture& p = pictures[i];
    const FacetImage& image = images[p.image];
    const std::string title = fmt::format("{}{} at {} — {} — {}", p.field->name, p.field->qualifier,
                                          scene.grid.label(p.channel), image.camera.title, scene.name);
    PictureScale scale = scales.at(p.field->name);
    scale.own = pictureRangeOf(*p.field, p.channel, scene.facets);
    writeFacetPreview(folder + "/" + p.name, image, *p.field, p.channel, scale, title);
  });
  std::vector<std::string> written;
  for (const Picture& p : pictures) written.push_back("previews/" + p.name);
  return written;
}

// lightfield.vdb from the run's lobes, and the report's "store" entry.
template <class Timed>
nlohmann::json writeStore(const RunState& run, const std::string& path, Timed& timed) {
  const Scene& scene = run.scene;
  const LobeBasis& basis = *run.basis;
  const VoxelLobes& lobes = run.lobes;
  StoreDescription d = storeDescriptionOf(scene, basis,
                                          {{"scene", scene.file},
                                           {"sky", skySettingsReport(scene)},
                                           {"background_rays", scene.background.raysPerFacet},
                                           {"voxel_size_m", lobes.voxelSize_m}});
  withSpectralBasis(d, run.spectral, scene.store.spectralTolerance);
  timed("write lightfield.vdb", [&] { writeLightField(path, lobes, d, &run.sheets); });
  const double fileBytes = static_cast<double>(std::filesystem::file_size(path));
  const std::size_t V = std::max<std::size_t>(1, lobes.voxels.size());
  return {{"file", "lightfield.vdb"},
          {"basis", d.basis},
          {"order", d.order},
          {"coefficients_per_lobe", basis.size()},
          {"voxel_size_m", lobes.voxelSize_m},
          {"active_voxels", lobes.voxels.size()},
          {"file_bytes", fileBytes},
          {"file_bytes_per_voxel", fileBytes / V},
          {"value_bytes_per_voxel",
           ((d.spectral.rank > 0 ? d.spectral.rank : lobes.channels) + 1) * basis.size() * (d.halfFloats ? 2 : 4) + 4},
          {"spectral_basis", spectralBasisReport(d)},
          {"reconstruction_error",
           {{"against", "direct evaluation of formula (13) at 64 golden-spiral directions"},
            {"rms_relative", run.lobeError.rms},
            {"largest_relative", run.lobeError.largest},
            {"voxels_checked", run.lobeError.voxelsChecked}}}};
}

// What a run makes before its files: the facets' fields, and their band integrals when the
// scene has sensor bands.
std::vector<Product> fieldProducts(const Scene& scene) {
  std::vector<Product> products{Product::IncidentIrradiance, Product::ViewRadiance};
  if (scene.sensorBands) products.push_back(Product::BandFields);
  return products;
}

// The steps of `simulate` after reading the scene, for the run's progress line: the
// pipeline's stages and the files written, in ray equivalents (Stage::expectedWork).
std::vector<RunProgress::Step> simulateSteps(const Pipeline& pipeline, const RunState& run,
                                             const SimulateOptions& options) {
  const Scene& scene = run.scene;
  std::vector<Product> wanted = fieldProducts(scene);
  if (scene.store.enabled) {
    wanted.insert(wanted.end(), {Product::Lobes, Product::LobeError, Product::Sheets, Product::SpectralBasis});
  }
  std::vector<RunProgress::Step> steps = pipeline.plannedSteps(wanted, run);
  const double facets = double(scene.facets.size()), channels = double(scene.grid.size());
  steps.push_back({"write facets.ply", facets * channels});
  if (options.writePreviews && scene.previews.enabled) {
    const double pictures = double((2 + scene.viewDirections_rad.size()) * 5 * scene.previews.channels.size());
    steps.push_back({"write previews", pictures * 0.6 * scene.previews.size_px * scene.previews.size_px});
  }
  if (scene.store.enabled) steps.push_back({"write lightfield.vdb", facets * 8 * channels});
  return steps;
}

// The run's progress line, with the caller's listener, for as long as this lives: the run
// holds no pointer to it afterwards, whichever way the stages end.
class ProgressAttachment {
 public:
  ProgressAttachment(RunState& run, RunProgress& progress, const SimulateOptions& options) : run_(run) {
    if (options.listener) progress.listen(options.listener);
    run.runProgress = &progress;
  }
  ~ProgressAttachment() { run_.runProgress = nullptr; }
  ProgressAttachment(const ProgressAttachment&) = delete;
  ProgressAttachment& operator=(const ProgressAttachment&) = delete;

 private:
  RunState& run_;
};

}  // namespace

IrradianceResult computeIrradiance(const Scene& scene, const RayTracer& tracer, bool showProgress) {
  RunState run(scene, showProgress);
  run.useTracer(tracer);
  Pipeline::standard().run(run, {Product::IncidentIrradiance});
  IrradianceResult result;
  result.E_dir = std::move(run.E_dir);
  result.E_sky = std::move(run.E_sky);
  result.E_sky_err = std::move(run.E_sky_err);
  result.quadrature = std::move(run.quadrature);
  result.skyVisibility = std::move(run.skyVisibility);
  result.background = std::move(run.background);
  result.E_in = std::move(run.E_in);
  result.stages = std::move(run.stages);
  result.effects = std::move(run.effects);
  return result;
}

nlohmann::json runSimulate(const std::string& scenePath, const std::string& outputDirectory,
                           const SimulateOptions& options) {
  const auto start = Clock::now();
  Scene scene;
  const StageStats reading = measuredStep("read scene", [&] { scene = loadScene(scenePath); });
  RunState run(scene, options.showProgress);
  return simulateInto(run, reading, outputDirectory, options, secondsSince(start));
}

nlohmann::json simulateInto(RunState& run, const StageStats& reading, const std::string& outputDirectory,
                            const SimulateOptions& options, double secondsBefore) {
  const auto start = Clock::now();
  const Scene& scene = run.scene;
  // Locked for the run; nothing appears in it before the end.
  RunOutputFolder output(outputDirectory, {"facets.ply", "previews/", "lightfield.vdb", "report.json"}, "report.json");
  run.stages.push_back(reading);
  const Pipeline pipeline = Pipeline::standard();
  RunProgress progress(simulateSteps(pipeline, run, options), options.showProgress);
  const ProgressAttachment attached(run, progress, options);
  const auto timed = [&](const std::string& name, auto&& work) {
    progress.begin(name);
    run.stages.push_back(measuredStep(name, work));
    progress.end();
  };
  pipeline.run(run, fieldProducts(scene));
  progress.clearLine();
  for (const std::string& warning : run.warnings) fmt::print(stderr, "warning: {}\n", warning);

  const std::vector<const SpectralField*> fields = outputFields(run);
  const SpectralField sunShare = sunShareOf(run.background);
  std::vector<const SpectralField*> written = fields;  // with the sun's share after E_bkg_sky
  const auto sky = std::find(written.begin(), written.end(), &run.background.E_bkg_sky);
  if (sky != written.end()) written.insert(sky + 1, &sunShare);
  std::vector<std::string> outputs{"facets.ply"};
  timed("write facets.ply", [&] { writeFacetsPly(output.staged("facets.ply"), scene, written); });
  if (options.writePreviews && scene.previews.enabled) {
    timed("write previews", [&] {
      std::vector<const SpectralField*> pictured{&run.E_dir, &run.E_sky};
      if (scene.background.estimator != BackgroundSettings::Estimator::None) pictured.push_back(&run.background.E_bkg);
      pictured.push_back(&run.E_in);
      std::vector<PreviewSet> sets{{PreviewCamera::top(), pictured}, {PreviewCamera::side(), pictured}};
      for (std::size_t d = 0; d < run.L_o.size(); ++d) {  // the paper's Fig. 8: each seen from its own direction
        const auto& [zenith, azimuth] = scene.viewDirections_rad[d];
        sets.push_back({PreviewCamera::along(zenith, azimuth, "view"), {&run.L_o[d]}});
      }
      const auto pictures = writePreviews(scene, *run.tracer, sets, output.staged("previews"));
      outputs.insert(outputs.end(), pictures.begin(), pictures.end());
    });
  }
  run.releaseTracer();  // the store traces no ray: its peak memory need not hold the Embree scene too
  nlohmann::json storeReport;
  if (scene.store.enabled) {
    pipeline.run(run, {Product::Lobes, Product::LobeError, Product::Sheets, Product::SpectralBasis});
    storeReport = writeStore(run, output.staged("lightfield.vdb"), timed);
    outputs.push_back("lightfield.vdb");
  }
  outputs.push_back("report.json");
  nlohmann::json report = runReport(run, written, outputs, secondsBefore + secondsSince(start));
  if (!storeReport.is_null()) report["store"] = storeReport;
  writeTextFileAtomically(output.staged("report.json"), report.dump(2) + "\n");
  output.publish();
  return report;
}

nlohmann::json simulateFields(RunState& run, const StageStats& reading, const SimulateOptions& options,
                              double secondsBefore) {
  const auto start = Clock::now();
  run.stages.push_back(reading);
  const Pipeline pipeline = Pipeline::standard();
  const std::vector<Product> wanted = fieldProducts(run.scene);
  RunProgress progress(pipeline.plannedSteps(wanted, run), options.showProgress);
  const ProgressAttachment attached(run, progress, options);
  pipeline.run(run, wanted);
  progress.clearLine();
  for (const std::string& warning : run.warnings) fmt::print(stderr, "warning: {}\n", warning);
  run.releaseTracer();  // the fields are made; the Embree scene is no longer needed
  return runReport(run, outputFields(run), {}, secondsBefore + secondsSince(start));
}

std::vector<const SpectralField*> outputFields(const RunState& run) {
  const Scene& scene = run.scene;
  const BackgroundResult& bkg = run.background;
  std::vector<const SpectralField*> fields{&run.E_dir, &run.E_sky};
  if (run.E_dir_err.facetCount == scene.facets.size()) fields.push_back(&run.E_dir_err);
  if (run.E_sky_err.facetCount == scene.facets.size()) fields.push_back(&run.E_sky_err);
  if (scene.background.estimator != BackgroundSettings::Estimator::None) {
    fields.insert(fields.end(), {&bkg.E_bkg, &bkg.E_bkg_sun, &bkg.E_bkg_sky});
    if (scene.background.estimator == BackgroundSettings::Estimator::Gathering) fields.push_back(&bkg.E_bkg_stderr);
  }
  fields.push_back(&run.E_in);
  for (const SpectralField& f : run.L_o) fields.push_back(&f);
  for (const SpectralField& f : run.bandFields) fields.push_back(&f);
  return fields;
}

nlohmann::json runReport(const RunState& run, const std::vector<const SpectralField*>& fields,
                         const std::vector<std::string>& outputs, double wallSeconds) {
  nlohmann::json report = makeReport(run.scene, fields, run.stages, outputs, wallSeconds);
  addBackgroundToReport(report, run.scene, run.background);
  report["effects"] = run.effects;
  report["accuracy"] = accuracyReport(run);
  report["warnings"] = run.warnings;
  if (run.scene.sensorBands) report["sensor_bands"] = sensorBandsReport(*run.scene.sensorBands);
  report["outgoing_radiance"] = {
      {"formula", "(13): sun, sky through the visible quadrature nodes, background through the transport rows"},
      {"view_directions", run.L_o.size()},
      {"incident_distribution_bytes_per_facet", run.radiance ? run.radiance->incidentBytesPerFacet() : 0}};
  return report;
}

}  // namespace plenoscene
