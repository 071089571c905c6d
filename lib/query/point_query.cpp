#include "query/point_query.h"

#include "atmosphere/sensor_above_surface.h"
#include "core/error.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/csv_table.h"
#include "query/band_radiance.h"
#include "query/image_query.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

namespace plenoscene {

std::vector<SensorPoint> readSensorPoints(const std::string& path, const LightFieldStore& store) {
  const CsvTable table = readCsvTable(path);
  const std::vector<std::string> toTarget{"x_m", "y_m", "z_m", "tx_m", "ty_m", "tz_m"};
  const std::vector<std::string> alongView{"x_m", "y_m", "z_m", "view_zenith_deg", "view_azimuth_deg"};
  const bool targets = table.header == toTarget;
  if (!targets && table.header != alongView) {
    std::string got;
    for (const std::string& name : table.header) got += (got.empty() ? "" : ",") + name;
    throw InputError(
        fmt::format("{}:{}: expected the header row \"x_m,y_m,z_m,tx_m,ty_m,tz_m\" (targets) or "
                    "\"x_m,y_m,z_m,view_zenith_deg,view_azimuth_deg\" (view directions), got \"{}\"",
                    path, table.headerLine, got));
  }
  const Vec3d origin = store.description().origin_m;
  const double lowest = store.lowerCorner_m().z;
  std::vector<SensorPoint> points;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& v = table.rows[r];
    const int line = table.lineOfRow[r];
    SensorPoint p;
    p.line = line;
    p.sensor_m = Vec3d(v[0], v[1], v[2]) - origin;
    requireSensorAboveSurface(fmt::format("{}:{}: column z_m", path, line), v[2], lowest + origin.z,
                              "the store's lowest surface");
    if (targets) {
      const Vec3d toward = Vec3d(v[3], v[4], v[5]) - origin - p.sensor_m;
      if (!(toward.length() > 0)) {
        throw InputError(
            fmt::format("{}:{}: columns tx_m, ty_m, tz_m: the target is the sensor's position", path, line));
      }
      p.direction = toward.normalized();
    } else {
      if (!(v[3] >= 0 && v[3] <= 180)) {
        throw InputError(
            fmt::format("{}:{}: column view_zenith_deg: expected an angle in [0, 180], got {}", path, line, v[3]));
      }
      if (!(std::abs(v[4]) <= 360)) {
        throw InputError(
            fmt::format("{}:{}: column view_azimuth_deg: expected an angle in [-360, 360], got {}", path, line, v[4]));
      }
      p.direction = -directionFromAngles(radiansFromDegrees(v[3]), radiansFromDegrees(v[4]));
    }
    points.push_back(p);
  }
  return points;
}

void writePointResults(const std::string& path, const SensorQuery& query, const std::vector<SensorPoint>& points,
                       const RayRadiance& result, const nlohmann::json& metadata, const SensorBands* given) {
  const SpectralGrid& grid = query.store->description().grid;
  const std::size_t C = query.channels.size();
  const SensorBands bands = given ? sortedByCentroid(*given) : SensorBands{};
  const std::vector<float> perBand =
      given ? bandIntegrated(result.L_sensor, points.size(), queryBandWeights(bands, query)) : std::vector<float>{};
  const std::size_t B = bands.bands.size();
  std::string text = "# plenoscene query: at-sensor radiance L_sensor = Lo * tau_u + L_path (formula 14)\n";
  text += "# radiance in W m-2 sr-1 nm-1; tau_u dimensionless; distance_m from the sensor to the surface point\n";
  text +=
      "# surface_seen = 1: the line of sight met a surface voxel (Lo = 0 if seen from behind); "
      "sky_seen = 1: it went up and met none (L_sensor = sky radiance); both 0: L_sensor = 0 (mask). "
      "Without a surface, distance, voxel, Lo, tau_u and L_path are 0.\n";
  text += "# " + metadata.dump() + "\n";
  text += "line,surface_seen,sky_seen,distance_m,voxel_i,voxel_j,voxel_k";
  for (std::size_t c : query.channels) {
    const std::string l = grid.label(c);
    text += fmt::format(",L_sensor_{0}_W_m2_sr_nm,Lo_{0}_W_m2_sr_nm,tau_u_{0},L_path_{0}_W_m2_sr_nm", l);
  }
  for (const SensorBand& band : bands.bands) text += fmt::format(",L_sensor_{}_W_m2_sr_nm", band.name);
  text += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Seen s = result.seen[i];
    const bool surface = s == Seen::Surface || s == Seen::SurfaceFromBehind;
    const auto& v = result.voxel[i];
    text += fmt::format("{},{},{},{},{},{},{}", points[i].line, int(surface), int(s == Seen::Sky),
                        surface ? result.distance_m[i] : 0.0, v[0], v[1], v[2]);
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t k = i * C + c;
      text += fmt::format(",{},{},{},{}", result.L_sensor[k], result.Lo[k], result.tau_u[k], result.L_path[k]);
    }
    for (std::size_t b = 0; b < B; ++b) text += fmt::format(",{}", perBand[i * B + b]);
    text += "\n";
  }
  writeTextFileAtomically(path, text);
}

QueryTimes runPointQuery(const SensorQuery& query, const std::string& input, const std::string& output,
                         const SensorBands* bands) {
  if (bands) queryBandWeights(*bands, query);  // the bands' errors before the work
  const std::vector<SensorPoint> points = readSensorPoints(input, *query.store);
  const PointRays rays(points);
  RayRadiance result;
  const QueryTimes times = computeAtSensorRadiance(query, rays, true, result);
  writePointResults(output, query, points, result, queryMetadata(query, rays, times), bands);
  return times;
}

}  // namespace plenoscene
