#include "simulate/report.h"

#include "trace/ray_tracer.h"

#include "core/build_revision.h"
#include "core/process_usage.h"
#include "core/units.h"
#include "io/io_library_versions.h"
#include "lightfield/lightfield_file.h"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/version.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace plenoscene {
namespace {

nlohmann::json summaryOf(const SpectralField& field, const FacetTable& facets) {
  const std::size_t channels = field.channels();
  std::vector<double> lo(channels, INFINITY), hi(channels, -INFINITY), areaWeighted(channels, 0.0);
  double area = 0;
  for (std::size_t f = 0; f < field.facetCount; ++f) {  // facet by facet: rows are contiguous
    if (!facets.valid[f]) continue;
    const float* row = field.row(f);
    for (std::size_t c = 0; c < channels; ++c) {
      lo[c] = std::min(lo[c], double(row[c]));
      hi[c] = std::max(hi[c], double(row[c]));
      areaWeighted[c] += double(row[c]) * facets.area_m2[f];
    }
    area += facets.area_m2[f];
  }
  nlohmann::json perChannel = nlohmann::json::object();
  for (std::size_t c = 0; c < channels; ++c) {
    perChannel[field.grid.label(c)] = {{"min", lo[c]},
                                       {"max", hi[c]},
                                       {"area_weighted_mean", area > 0 ? areaWeighted[c] / area : 0}};
  }
  return {{"unit", field.unit}, {"channels", perChannel}};
}

}  // namespace

void addBackgroundToReport(nlohmann::json& report, const Scene& scene, const BackgroundResult& background) {
  const BackgroundSettings& b = scene.background;
  if (b.estimator == BackgroundSettings::Estimator::None) return;
  const bool exact = b.estimator == BackgroundSettings::Estimator::Exact;
  // Share of sun-via-background in E_bkg over the scene, per channel (the paper's Fig. 7).
  const std::size_t channels = scene.grid.size();
  std::vector<double> sun(channels, 0.0), total(channels, 0.0);
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    for (std::size_t c = 0; c < channels; ++c) {
      sun[c] += double(background.E_bkg_sun.at(f, c)) * scene.facets.area_m2[f];
      total[c] += double(background.E_bkg.at(f, c)) * scene.facets.area_m2[f];
    }
  }
  nlohmann::json share = nlohmann::json::object();
  for (std::size_t c = 0; c < channels; ++c) share[scene.grid.label(c)] = total[c] > 0 ? sun[c] / total[c] : 0.0;
  report["background"] = {{"estimator", exact ? "exact" : "gathering"},
                          {"rays_per_facet", exact ? 0 : b.raysPerFacet},
                          {"near_field_ratio", b.nearFieldRatio},
                          {"bounces_mode", b.bounces > 0 ? "fixed" : "auto"},
                          {"bounces_done", background.bounces},
                          {"tolerance", b.tolerance},
                          {"last_bounce_largest_share", background.lastBounceShare},
                          {"residual_bound_W_m-2_nm-1", background.residualBound},
                          {"further_bounces_bound_relative",
                           std::isfinite(background.furtherBouncesBound.relative)
                               ? nlohmann::json(background.furtherBouncesBound.relative)
                               : nlohmann::json(nullptr)},
                          {"sky_via_background", background.skyViaBackground},
                          {"sun_share_of_E_bkg_area_weighted", share},
                          {"transport_entries", background.matrixEntries},
                          {"transport_MiB", background.matrixBytes / 1048576.0}};
}

nlohmann::json libraryVersions() {
  nlohmann::json v = {{"embree", RayTracer::embreeVersion()},
                      {"tbb", TBB_VERSION_STRING},
                      {"OpenVDB", openvdbVersion()},
                      {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
                      {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                                    NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)}};
  for (const auto& [library, version] : ioLibraryVersions()) v[library] = version;
  return v;
}

nlohmann::json skySettingsReport(const Scene& scene) {
  const SkySampling& sky = scene.sky;
  switch (sky.method) {
    case SkyMethod::ProductRule:
      return {{"rule", nameOf(sky.zenithRule)},
              {"zenith_rule", nameOf(sky.zenithRule)},
              {"zenith_samples", sky.zenithSamples},
              {"azimuth_rule", "periodic (equally spaced)"},
              {"azimuth_samples", sky.azimuthSamples}};
    case SkyMethod::Lattice: return {{"rule", "fibonacci"}, {"samples", sky.latticeDirections}};
    case SkyMethod::ErrorControlled: break;
  }
  return {{"rule", "adaptive"},
          {"tolerance", sky.tolerance > 0 ? sky.tolerance : scene.accuracy.componentShare()},
          {"start_strata", {sky.zenithStrata, 4 * sky.zenithStrata}},
          {"max_depth", sky.maxDepth},
          {"visibility_directions", sky.latticeDirections},
          {"seed", sky.seed}};
}

nlohmann::json makeReport(const Scene& scene, const std::vector<const SpectralField*>& fields,
                          const std::vector<StageStats>& stages, const std::vector<std::string>& outputs,
                          double wallSeconds) {
  nlohmann::json r;
  // Format 2: "effects" is the effects planner's list (docs/scene-format.md §8c), no longer an object.
  r["plenoscene"] = {{"version", PLENOSCENE_VERSION}, {"git_revision", buildRevision()}, {"report_format", 2}};
  r["libraries"] = libraryVersions();
  nlohmann::json wavelengths = nlohmann::json::array(), fwhm = nlohmann::json::array();
  for (const SpectralChannel& c : scene.grid.channels()) {
    wavelengths.push_back(c.centre_nm);
    fwhm.push_back(c.fwhm_nm);
  }
  const Vec3d& o = scene.mesh.origin_m;
  r["scene"] = {{"file", scene.file},
                {"name", scene.name},
                {"description", scene.description},
                {"frame", "x East, y North, z Up, metres; outputs are relative to origin_m"},
                {"origin_m", {o.x, o.y, o.z}},
                {"crs", scene.crs},
                {"north", scene.crs.empty() ? "the world frame's +y" : "grid north of the crs (+y)"},
                {"facets", scene.facets.size()},
                {"degenerate_facets", scene.facets.degenerateCount},
                {"vertices", scene.mesh.vertices_m.size()},
                {"materials", scene.materials.size()},
                {"wavelengths_nm", wavelengths},
                {"fwhm_nm", fwhm}};
  r["sun"] = {{"zenith_deg", degreesFromRadians(scene.sun.zenith_rad)},
              {"azimuth_deg", degreesFromRadians(scene.sun.azimuth_rad)},
              {"azimuth_convention", "from East (+x), counter-clockwise toward North (+y)"}};
  if (scene.sun.hasLocation) r["sun"]["meridian_convergence_deg"] = scene.sun.meridianConvergence_deg;
  r["atmosphere"] = scene.atmosphere->description();
  r["settings"] = {{"sky", skySettingsReport(scene)}};
  nlohmann::json stageList = nlohmann::json::array();
  std::uint64_t rays = 0;
  double traceSeconds = 0;
  for (const StageStats& s : stages) {
    nlohmann::json j = {{"name", s.name}, {"seconds", s.seconds}};
    if (s.cpuSeconds > 0) j["cpu_seconds"] = s.cpuSeconds;
    if (s.residentMiB > 0) j["resident_MiB_after"] = s.residentMiB;
    if (!s.method.empty()) j["method"] = s.method;
    if (s.errorEstimate >= 0) j["error"] = {{"estimate", s.errorEstimate}, {"meaning", s.errorMeaning}};
    if (s.rays || s.raysSkipped) {
      j["rays"] = s.rays;
      j["rays_skipped"] = s.raysSkipped;
      j["rays_per_second"] = s.seconds > 0 ? static_cast<double>(s.rays) / s.seconds : 0.0;
      rays += s.rays;
      traceSeconds += s.seconds;
    }
    stageList.push_back(j);
  }
  r["stages"] = stageList;
  r["rays"] = {{"total", rays}, {"per_second", traceSeconds > 0 ? static_cast<double>(rays) / traceSeconds : 0.0}};
  nlohmann::json results = nlohmann::json::object();
  for (const SpectralField* f : fields) {  // a field over the sensor bands (named channels) apart from its spectrum
    const bool overBands = f->channels() > 0 && !f->grid[0].name.empty();
    results[f->name + f->qualifier + (overBands ? "_bands" : "")] = summaryOf(*f, scene.facets);
  }
  r["results"] = results;
  r["outputs"] = outputs;
  r["wall_seconds"] = wallSeconds;
  r["threads"] = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  r["peak_memory_MiB"] = peakResidentMemory_MiB();
  return r;
}

nlohmann::json sensorBandsReport(const SensorBandSettings& b) {
  nlohmann::json bands = nlohmann::json::array();
  for (std::size_t i = 0; i < b.bands.bands.size(); ++i) {
    const SensorBand& band = b.bands.bands[i];
    bands.push_back({{"name", band.name},
                     {"centroid_nm", band.centroid_nm()},
                     {"response_from_nm", band.lowest_nm()},
                     {"response_to_nm", band.highest_nm()},
                     {"largest_relative_error", b.largestError[i]}});
  }
  return {{"file", b.bands.file},
          {"quantity", "response-weighted mean of each spectral field: sum_c w_bc X(lambda_c), X linear between "
                       "the simulated wavelengths"},
          {"wavelengths", b.wavelengthsChosen ? "chosen for the bands" : "as given"},
          {"tolerance", b.tolerance},
          {"error_against",
           fmt::format("the band integrals of E0 tau_d and of E0 tau_d times each material's directional albedo at the "
                       "sun's zenith, at {} wavelengths (each band's response rows and whole nanometres)",
                       b.reference.size())},
          {"bands", bands}};
}

}  // namespace plenoscene
