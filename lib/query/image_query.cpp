#include "query/image_query.h"

#include "query/footprint_sampling.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace plenoscene {
namespace {

constexpr double kFinerThanVoxelsWarning = 4;  // pixels this many times finer than the voxels

bool sawSurface(Seen s) { return s == Seen::Surface || s == Seen::SurfaceFromBehind; }

}  // namespace

double surfacePixelSpacing_m(const RaySet& camera, const RayRadiance& radiance) {
  const std::size_t width = camera.width(), height = camera.height();
  const auto pointOf = [&](std::size_t i) {
    const SensorRay ray = camera.ray(i);
    return ray.origin_m + ray.direction * radiance.distance_m[i];
  };
  // Every row, at most 64 rows spread over the image: a median needs no more.
  std::vector<double> spacings;
  const std::size_t rowStep = std::max<std::size_t>(1, height / 64);
  for (std::size_t row = 0; row < height; row += rowStep) {
    for (std::size_t column = 0; column + 1 < width; ++column) {
      const std::size_t i = row * width + column;
      if (sawSurface(radiance.seen[i]) && sawSurface(radiance.seen[i + 1])) {
        spacings.push_back((pointOf(i + 1) - pointOf(i)).length());
      }
    }
  }
  if (spacings.empty()) return 0;
  const auto middle = spacings.begin() + static_cast<std::ptrdiff_t>(spacings.size() / 2);
  std::nth_element(spacings.begin(), middle, spacings.end());
  return *middle;
}

nlohmann::json queryMetadata(const SensorQuery& query, const RaySet& rays, const QueryTimes& t) {
  const StoreDescription& d = query.store->description();
  const PathTableQuality& q = t.pathTable;
  return {{"quantity", "at-sensor radiance L = Lo * tau_u + L_path (formula 14)"},
          {"unit", "W m-2 sr-1 nm-1"},
          {"rays", rays.describe()},
          {"frame", "local = world - origin_m; x East, y North, z Up, metres"},
          {"origin_m", {d.origin_m.x, d.origin_m.y, d.origin_m.z}},
          {"crs", d.crs},
          {"atmosphere", query.atmosphere ? query.atmosphere->description() : d.atmosphere},
          {"surface", query.surface ? "the store's triangles; Lo from formula (13) of their radiance sheets"
                                    : "the first surface voxel; Lo from its lobe"},
          {"no_surface",
           "sky radiance toward the ray where it goes up (the ground's, times its share scattered into the ray above "
           "the sensor), else mask value 0"},
          {"sky_share",
           {{"method", t.skyShare.direct ? "a direct call per sky ray"
                                         : "table per sensor altitude over zenith and azimuth (Catmull-Rom), "
                                           "Richardson estimate and checks against direct calls"},
            {"nodes", {t.skyShare.altitudeNodes, t.skyShare.zenithNodes, t.skyShare.azimuthNodes}},
            {"atmosphere_calls", t.skyShare.atmosphereCalls},
            {"check_rays", t.skyShare.checkedRays},
            {"largest_error_relative_to_ground_sky", t.skyShare.largestError},
            {"tolerance", t.skyShare.tolerance}}},
          {"path_terms",
           {{"method", "Chebyshev table over direction, ln length and height, checked against direct calls"},
            {"atmosphere_calls", q.atmosphereCalls},
            {"check_paths", q.checkedPaths},
            {"largest_relative_error_tau_u", q.largestTauError},
            {"largest_relative_error_L_path", q.largestPathRadianceError},
            {"tolerance", q.tolerance}}},
          {"rays_total", t.rays},
          {"rays_surface", t.surfaceRays},
          {"rays_sky", t.skyRays}};
}

namespace {

// Each pixel's mean over its sub-rays that saw something (a surface or the sky); a surface
// pixel when any of them met a surface.
void averageFootprints(const FootprintRays& subRays, const RayRadiance& sub, std::size_t pixels, std::size_t C,
                       std::vector<float>& radiance, std::vector<std::uint8_t>& surfaceSeen) {
  radiance.assign(pixels * C, 0.f);
  surfaceSeen.assign(pixels, 0);
  std::vector<double> sum(pixels * C, 0.0);
  std::vector<std::uint32_t> count(pixels, 0);
  for (std::size_t i = 0; i < sub.seen.size(); ++i) {
    if (sub.seen[i] == Seen::Nothing) continue;
    const std::size_t p = subRays.pixelOf(i);
    ++count[p];
    surfaceSeen[p] |= sawSurface(sub.seen[i]) ? 1 : 0;
    for (std::size_t c = 0; c < C; ++c) sum[p * C + c] += sub.L_sensor[i * C + c];
  }
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < C && count[p]; ++c) radiance[p * C + c] = float(sum[p * C + c] / count[p]);
  }
}

}  // namespace

SpectralImage renderSensorImage(const SensorQuery& query, const RaySet& camera, const std::optional<GeoReference>& geo,
                                QueryTimes* times, int footprintSamples) {
  const int n = std::max(1, footprintSamples);
  const FootprintRays subRays(camera, n);
  const RaySet& traced = n > 1 ? static_cast<const RaySet&>(subRays) : camera;
  RayRadiance result;
  const QueryTimes t = computeAtSensorRadiance(query, traced, false, result);
  if (times) *times = t;
  SpectralImage image;
  image.width = static_cast<int>(camera.width());
  image.height = static_cast<int>(camera.height());
  std::vector<SpectralChannel> channels;
  for (std::size_t c : query.channels) channels.push_back(query.store->description().grid[c]);
  image.grid = SpectralGrid(channels);
  if (n > 1) {
    averageFootprints(subRays, result, camera.size(), query.channels.size(), image.radiance, image.surfaceSeen);
  } else {
    image.radiance = std::move(result.L_sensor);
    image.surfaceSeen.resize(result.seen.size());
    for (std::size_t i = 0; i < result.seen.size(); ++i) image.surfaceSeen[i] = sawSurface(result.seen[i]);
  }
  image.geo = geo;
  image.metadata = queryMetadata(query, camera, t);
  image.metadata["footprint_samples"] = n * n;
  const double spacing = surfacePixelSpacing_m(traced, result) * n, voxel = query.store->voxelSize_m();
  image.metadata["surface_pixel_spacing_m"] = spacing;
  if (t.skyShare.largestError > t.skyShare.tolerance) {
    image.metadata["warnings"].push_back(fmt::format(
        "the sky seen from the sensor is tabulated to {:.2g} of the ground's sky, above its tolerance {:.2g}, within "
        "{} atmosphere calls",
        t.skyShare.largestError, t.skyShare.tolerance, t.skyShare.atmosphereCalls));
  }
  if (!query.surface && spacing > 0 && spacing * kFinerThanVoxelsWarning < voxel) {
    image.metadata["warnings"].push_back(fmt::format(
        "the pixels are {:.3g} m apart on the surface, {:.0f} times finer than the store's {:.3g} m voxels: the image "
        "resolves no more than the voxels (a store of smaller voxels, output.store.voxel_size_m, resolves more)",
        spacing, voxel / spacing, voxel));
  }
  return image;
}

}  // namespace plenoscene
