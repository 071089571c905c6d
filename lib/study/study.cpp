#include "study/study.h"

#include "io/atomic_file.h"
#include "io/plot.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace plenoscene {
namespace {

using Clock = std::chrono::steady_clock;

void say(const StudyOptions& options, const std::string& line) {
  if (options.showProgress) fmt::print(stderr, "study: {}\n", line);
}

StudyTable probeTable(const Scene& scene, const std::vector<Probe>& probes) {
  using T = StudyTable;
  StudyTable table({"probe", "key", "facet", "centroid (m)", "normal", "material", "chosen by"});
  for (const Probe& p : probes) {
    const Vec3f& c = scene.facets.centroid_m[p.facet];
    const Vec3f& n = scene.facets.normal[p.facet];
    table.addRow({T::text(p.label), T::text(p.key), T::number(double(p.facet), "{:.0f}"),
                  T::text(fmt::format("({:.3f}, {:.3f}, {:.3f})", c.x, c.y, c.z)),
                  T::text(fmt::format("({:.4f}, {:.4f}, {:.4f})", n.x, n.y, n.z)),
                  T::text(scene.materials[scene.facets.material[p.facet]].name), T::text(p.chosenBy)});
  }
  return table;
}

// Writes one section's CSV files and plots; returns its markdown with the plots linked.
std::string writeSection(const StudySection& section, const std::filesystem::path& folder,
                         std::vector<std::string>& files) {
  std::string md = "## " + section.title + "\n\n" + section.markdown + "\n";
  for (const auto& [name, table] : section.csvFiles) {
    writeTextFileAtomically((folder / name).string(), table.csv());
    files.push_back(name);
  }
  for (const LogLogPlot& plot : section.plots) {
    PlotPanel panel{"", {plot.xLabel, AxisScale::Log}, {plot.yLabel, AxisScale::Log}, plot.series, {}};
    writeFigure((folder / plot.file).string(), Figure{plot.title, 960, 600, {{panel}}});
    files.push_back(plot.file);
    md += fmt::format("![{}]({})\n\n", plot.title, plot.file);
  }
  md += "CSV: ";
  for (std::size_t i = 0; i < section.csvFiles.size(); ++i)
    md += (i ? ", " : "") + fmt::format("`{}`", section.csvFiles[i].first);
  return md + "\n\n";
}

}  // namespace

StudySession::StudySession(const std::string& scenePath, const StudyOptions& options,
                           const std::string& scratchDirectory)
    : scene_(loadScene(scenePath)), tracer_(std::make_unique<RayTracer>(scene_.mesh, scene_.facets)) {
  std::vector<Probe> probes = chooseProbes(scene_);
  say(options, fmt::format("{} ({} facets), probes: {}", scene_.name, scene_.facets.size(), [&] {
        std::string s;
        for (const Probe& p : probes) s += fmt::format("{}{} = facet {}", s.empty() ? "" : ", ", p.key, p.facet);
        return s;
      }()));
  say(options, "the scene's own irradiance (formulas 1-12)");
  baseline_ = std::make_unique<IrradianceResult>(computeIrradiance(scene_, *tracer_, options.showProgress));
  radiance_ = std::make_unique<OutgoingRadiance>(scene_, baseline_->quadrature, baseline_->skyVisibility,
                                                 baseline_->E_dir, baseline_->E_sky, baseline_->background);
  context_.reset(new StudyContext{scene_, *tracer_, probes, scene_.grid.size() / 2, options, *baseline_, *radiance_,
                                  scratchDirectory});
}

StudySession::~StudySession() = default;

StudyResult runStudy(const std::string& scenePath, const std::string& outputDirectory, const StudyOptions& options) {
  const auto start = Clock::now();
  const std::filesystem::path folder(outputDirectory);
  const std::filesystem::path scratch = folder / ".study-scratch";
  std::filesystem::create_directories(scratch);
  // Temporary stores go, whether the sweeps finish or throw.
  const std::unique_ptr<const std::filesystem::path, void (*)(const std::filesystem::path*)> removeScratch(
      &scratch, [](const std::filesystem::path* p) {
        std::error_code ignored;
        std::filesystem::remove_all(*p, ignored);
      });
  const StudySession session(scenePath, options, scratch.string());
  const StudyContext& context = session.context();
  const Scene& scene = context.scene;
  const IrradianceResult& baseline = context.baseline;
  StudyResult result;
  result.probes = context.probes;

  std::vector<StudySection> sections;
  // Runs one sweep when the options name it, into `slot`, and keeps its section.
  const auto run = [&](const char* name, const char* label, auto& slot, const auto& sweep) {
    if (!options.runs(name)) return;
    say(options, label);
    slot = sweep();
    sections.push_back(slot.section());
  };
  run("sky", "sky quadrature sweep", result.sky, [&] { return runSkyQuadratureSweep(context); });
  run("tolerance", "tolerance sweep", result.tolerance, [&] { return runToleranceSweep(context); });
  if (options.runs("background") || options.runs("bounces") || options.runs("sky_via_background")) {
    say(options, "background reference");
    const BackgroundReference reference = buildBackgroundReference(context);
    const OneBounce referenceBounce = bounceOnce(scene, reference.matrix, baseline.E_dir, &baseline.E_sky);
    run("background", "background estimator sweep", result.background,
        [&] { return runBackgroundEstimatorSweep(context, reference, referenceBounce); });
    if (options.runs("bounces") || options.runs("sky_via_background")) {
      const BackgroundReference sceneGathering = buildSceneGathering(context);
      run("bounces", "bounce sweep", result.bounces, [&] { return runBounceSweep(context, sceneGathering); });
      run("sky_via_background", "sky-via-background sweep", result.skyViaBackground,
          [&] { return runSkyViaBackgroundSweep(context, reference, referenceBounce, sceneGathering); });
    }
  }
  if (options.runs("lobes") || options.runs("voxel_size")) {
    const QuerySamples queries = sampleQueries(context, options.quick ? 300 : 3000, 2);
    run("lobes", "lobe sweep", result.lobes, [&] { return runLobeSweep(context, queries); });
    run("voxel_size", "voxel-size sweep", result.voxelSize, [&] { return runVoxelSizeSweep(context, queries); });
  }
  run("sheets", "sheet sweep", result.sheets, [&] { return runSheetSweep(context); });

  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::string md = fmt::format(
      "# Accuracy study: {}\n\n"
      "`plenoscene study {}`{}{}: {} facets, {} channels; values and errors at {} (irradiance E in W m-2 nm-1, "
      "radiance L in W m-2 sr-1 nm-1, errors relative). Every error is against a reference computed in the same run "
      "(each section names it). Whole study: {:.1f} s.\n\n"
      "Timings are wall times on a machine with {} hardware threads that was shared with other jobs: compare "
      "times within one run, and read them as ratios, not as absolute speeds.\n\n"
      "## Probe facets\n\n{}\n",
      scene.name, scenePath, options.quick ? " --quick" : "",
      options.sweeps.empty() ? "" : fmt::format(" --sweeps {}", fmt::join(options.sweeps, ",")), scene.facets.size(),
      scene.grid.size(), scene.grid.label(context.channel), result.seconds, std::thread::hardware_concurrency(),
      probeTable(scene, result.probes).markdown());
  for (const StudySection& section : sections) md += writeSection(section, folder, result.files);
  writeTextFileAtomically((folder / "study.md").string(), md);
  result.files.push_back("study.md");
  return result;
}

}  // namespace plenoscene
