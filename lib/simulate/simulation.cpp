#include "simulate/simulation.h"

#include "irradiance/direct_irradiance.h"
#include "irradiance/sky_irradiance.h"
#include "output/atomic_file.h"
#include "output/facet_preview.h"
#include "output/ply_writer.h"
#include "simulate/report.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <filesystem>

namespace plenoscene {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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

std::vector<std::string> writePreviews(const Scene& scene, const RayTracer& tracer,
                                       const std::vector<const SpectralField*>& fields, const std::string& folder) {
  std::filesystem::create_directories(folder);
  struct Picture {
    const FacetImage* image;
    const SpectralField* field;
    std::size_t channel;
    ColourScale scale;
    std::string name;
  };
  const std::vector<FacetImage> images{castFacetImage(scene, tracer, PreviewView::Top, scene.previews.size_px),
                                       castFacetImage(scene, tracer, PreviewView::Side, scene.previews.size_px)};
  std::vector<Picture> pictures;
  for (const FacetImage& image : images) {
    for (const SpectralField* field : fields) {
      const ColourScale scale = colourScaleOf(*field, scene.previews.channels, scene.facets);
      for (std::size_t c : scene.previews.channels) {
        pictures.push_back({&image, field, c, scale,
                            fmt::format("{}_{}_{}.png", field->name, scene.grid.label(c), nameOf(image.view))});
      }
    }
  }
  // PNG compression dominates: pictures are encoded in parallel.
  tbb::parallel_for(std::size_t{0}, pictures.size(), [&](std::size_t i) {
    const Picture& p = pictures[i];
    const std::string title = fmt::format("{} at {} — {} view — {}", p.field->name, scene.grid.label(p.channel),
                                          nameOf(p.image->view), scene.name);
    writeFacetPreview(folder + "/" + p.name, *p.image, *p.field, p.channel, p.scale, title);
  });
  std::vector<std::string> written;
  for (const Picture& p : pictures) written.push_back("previews/" + p.name);
  return written;
}

}  // namespace

IrradianceResult computeIrradiance(const Scene& scene, const RayTracer& tracer, bool showProgress) {
  IrradianceResult result;
  result.stages.emplace_back();
  result.E_dir = computeDirectIrradiance(scene, tracer, result.stages.back());
  result.stages.emplace_back();
  result.E_sky = computeSkyIrradiance(scene, tracer, SkyQuadrature::make(scene.sky), result.stages.back(),
                                      showProgress);
  result.background = computeBackgroundIrradiance(scene, tracer, result.E_dir, result.E_sky, showProgress);
  result.stages.insert(result.stages.end(), result.background.stages.begin(), result.background.stages.end());
  result.E_in = sumOf("E_in", sumOf("E_in", result.E_dir, result.E_sky), result.background.E_bkg);  // (1)
  return result;
}

nlohmann::json runSimulate(const std::string& scenePath, const std::string& outputDirectory,
                           const SimulateOptions& options) {
  const auto start = Clock::now();
  std::vector<StageStats> stages;
  const auto timed = [&](const std::string& name, auto&& work) {
    const auto t0 = Clock::now();
    work();
    StageStats s;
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
  std::vector<std::string> outputs{"facets.ply"};
  timed("write facets.ply", [&] { writeFacetsPly(outputDirectory + "/facets.ply", scene, fields); });
  if (options.writePreviews && scene.previews.enabled) {
    timed("write previews", [&] {
      const auto written = writePreviews(scene, *tracer, pictured, outputDirectory + "/previews");
      outputs.insert(outputs.end(), written.begin(), written.end());
    });
  }
  outputs.push_back("report.json");
  nlohmann::json report = makeReport(scene, fields, stages, outputs, secondsSince(start));
  addBackgroundToReport(report, scene, bkg);
  writeTextFileAtomically(outputDirectory + "/report.json", report.dump(2) + "\n");
  return report;
}

}  // namespace plenoscene
