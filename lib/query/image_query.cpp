#include "query/image_query.h"

namespace plenoscene {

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
          {"no_surface", "sky radiance toward the ray where it goes up, else mask value 0"},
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

SpectralImage renderSensorImage(const SensorQuery& query, const RaySet& camera, const std::optional<GeoReference>& geo,
                                QueryTimes* times) {
  RayRadiance result;
  const QueryTimes t = computeAtSensorRadiance(query, camera, false, result);
  if (times) *times = t;
  SpectralImage image;
  image.width = static_cast<int>(camera.width());
  image.height = static_cast<int>(camera.height());
  std::vector<SpectralChannel> channels;
  for (std::size_t c : query.channels) channels.push_back(query.store->description().grid[c]);
  image.grid = SpectralGrid(channels);
  image.radiance = std::move(result.L_sensor);
  image.surfaceSeen.resize(result.seen.size());
  for (std::size_t i = 0; i < result.seen.size(); ++i) {
    image.surfaceSeen[i] = result.seen[i] == Seen::Surface || result.seen[i] == Seen::SurfaceFromBehind;
  }
  image.geo = geo;
  image.metadata = queryMetadata(query, camera, t);
  return image;
}

}  // namespace plenoscene
