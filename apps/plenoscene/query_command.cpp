// `plenoscene query STORE.vdb`: at-sensor radiance (formula 14) from a light-field store
// alone (docs/query.md) — for a CSV of sensor points (--points in.csv -o out.csv) or for
// a camera (--camera camera.json) written as spectral OpenEXR, ENVI, GeoTIFF and a PNG
// preview.
#include "commands.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/image_writers.h"
#include "query/band_radiance.h"
#include "query/camera_reader.h"
#include "query/image_query.h"
#include "query/point_query.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>

namespace plenoscene::cli {
namespace {

void printTimes(const std::string& what, const QueryTimes& t, double total_s) {
  const PathTableQuality& q = t.pathTable;
  fmt::print(
      stderr,
      "query: {} in {:.3f} s (marching {:.3f} s, lobes {:.3f} s, path table {:.3f} s with {} atmosphere calls on "
      "{}×{}×{}×{} nodes, "
      "path terms {:.3f} s, sky share {:.3f} s); {} rays, {} on a surface, {} on the sky; path-term table error "
      "{:.2g} (tau_u), {:.2g} (L_path) relative; sky-share error {:.2g} of the ground's sky\n",
      what, total_s, t.marching_s, t.lobes_s, t.pathTable_s, q.atmosphereCalls, q.nodes[0], q.nodes[1], q.nodes[2],
      q.nodes[3], t.pathTerms_s, t.skyShare_s, t.rays, t.surfaceRays, t.skyRays, q.largestTauError,
      q.largestPathRadianceError, t.skyShare.largestError);
}

}  // namespace

std::function<void()> addQueryCommand(CLI::App& app) {
  struct Arguments {
    std::string store, points, output, camera, bands;
    std::map<std::string, std::string> images;  // image writer name -> path
    std::vector<double> wavelengths;
    double pathTolerance = 1e-4;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command =
      app.add_subcommand("query",
                         "At-sensor radiance (formula 14) from a light-field store, for sensor points or a camera");
  command->add_option("store", args->store, "Light-field store written by `plenoscene simulate` (lightfield.vdb)")
      ->required();
  auto* points = command->add_option("--points", args->points,
                                     "CSV of sensor positions with targets or view directions (docs/query.md)");
  command->add_option("-o,--output", args->output, "CSV of results for --points")->needs(points);
  auto* camera = command->add_option("--camera", args->camera, "Camera file (JSON, docs/query.md)")->excludes(points);
  for (const auto& writer : imageWriters().entries()) {
    command->add_option("--" + writer.name, args->images[writer.name], writer.doc)->needs(camera);
  }
  command->add_option("--wavelengths", args->wavelengths, "Stored wavelengths to query, nm (default: all)")
      ->delimiter(',');
  command->add_option("--bands", args->bands,
                      "Sensor bands (CSV band,wavelength_nm,response): L_sensor integrated over each band's response, "
                      "as the image's channels and as extra CSV columns (docs/query.md)");
  command
      ->add_option("--path-tolerance", args->pathTolerance,
                   "Largest relative error of the tabulated tau_u and L_path at the table's check paths")
      ->check(CLI::Range(1e-7, 1.0))
      ->capture_default_str();
  addQuietFlag(command, args->quiet);
  return [command, args] {
    if (!command->parsed()) return;
    const auto start = std::chrono::steady_clock::now();
    if (args->points.empty() && args->camera.empty()) throw InputError("query: give --points or --camera");
    if (!args->points.empty() && args->output.empty()) throw InputError("query: --points needs -o OUT.csv");
    bool anyImage = false;
    for (const auto& [name, path] : args->images) anyImage = anyImage || !path.empty();
    if (!args->camera.empty() && !anyImage) {
      std::string options;
      for (const std::string& name : imageWriters().names()) options += (options.empty() ? "--" : ", --") + name;
      throw InputError("query: --camera needs at least one of " + options);
    }
    // Only the wavelengths asked for, and no voxel lobes where the surface answers.
    const LightFieldStore store = LightFieldStore::open(args->store, {args->wavelengths, false});
    const RebuiltAtmosphere rebuilt = atmosphereOfStore(store, args->store);
    std::unique_ptr<const StoredSurface> surface;
    if (store.sheets()) surface = std::make_unique<const StoredSurface>(store, args->store);
    SensorQuery query;
    query.store = &store;
    query.atmosphere = rebuilt.atmosphere.get();
    query.surface = surface.get();
    query.showProgress = !args->quiet;
    query.pathTolerance = args->pathTolerance;
    if (args->wavelengths.empty()) {
      for (std::size_t c = 0; c < store.description().grid.size(); ++c) query.channels.push_back(c);
    } else {
      for (double w : args->wavelengths) query.channels.push_back(store.channelOf(w));
    }
    const auto seconds = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const std::optional<SensorBands> bands =
        args->bands.empty() ? std::nullopt : std::optional<SensorBands>(readSensorBands(args->bands));
    if (!args->points.empty()) {
      const QueryTimes times = runPointQuery(query, args->points, args->output, bands ? &*bands : nullptr);
      if (!args->quiet) printTimes(fmt::format("{} points → {}", times.rays, args->output), times, seconds());
      return;
    }
    const CameraFile view = readCameraFile(args->camera, store);
    if (bands) queryBandWeights(*bands, query);  // the bands' errors before the work
    if (!args->quiet) {
      const int n = view.footprintSamples;
      const double rays = static_cast<double>(view.camera->size()) * n * n;
      fmt::print(stderr,
                 "query: {} × {} image, {} sub-rays per pixel, {:.3g} rays, about {:.0f} MiB to hold (at most {:.0f} "
                 "MiB available)\n",
                 view.camera->width(), view.camera->height(), n * n, rays,
                 queryBytesPerRay(query.channels.size(), false) * rays / 1048576.0,
                 static_cast<double>(availableMemoryBytes()) / 1048576.0);
    }
    QueryTimes times;
    SpectralImage image = renderSensorImage(query, *view.camera, view.geo, &times, view.footprintSamples);
    if (bands) image = bandImage(image, *bands);
    image.metadata["store"] = args->store;
    for (const auto& warning : image.metadata.value("warnings", nlohmann::json::array())) {
      fmt::print(stderr, "warning: query: {}\n", warning.get<std::string>());
    }
    for (const auto& writer : imageWriters().entries()) {
      const std::string& path = args->images.at(writer.name);
      if (!path.empty()) writer.value(path, image);
    }
    if (!args->quiet) printTimes(fmt::format("{} × {} image", image.width, image.height), times, seconds());
  };
}

}  // namespace plenoscene::cli
