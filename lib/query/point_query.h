// The points query (docs/query.md): a CSV of sensor positions, each with a target point or
// a view direction, in, a CSV of at-sensor radiance (formula 14) and its parts out.
//
// Input (lib/io/csv_table.h: '#' comments, one header row, numbers), world
// coordinates in metres (the store's origin_m is subtracted here), one of two headers:
//   x_m,y_m,z_m,tx_m,ty_m,tz_m                  the sensor looks at the target point
//   x_m,y_m,z_m,view_zenith_deg,view_azimuth_deg  the view direction: world zenith and
//       azimuth (from East, counter-clockwise toward North) of the direction from the
//       surface toward the sensor, as the store's lobes and `simulate`'s view directions;
//       the sensor looks along the opposite direction (zenith 0: straight down).
// The sensor sees the first surface voxel along its line of sight (which may lie before
// or beyond a target point).
#pragma once

#include "query/at_sensor_radiance.h"
#include "scene/sensor_bands.h"

#include <optional>
#include <string>
#include <vector>

namespace plenoscene {

struct SensorPoint {
  Vec3d sensor_m;   // local frame
  Vec3d direction;  // unit, from the sensor along its line of sight
  int line = 0;     // in the input file, for messages
};

// Throws InputError naming the file, line and column for a wrong header, a value that is
// not a number, a target at the sensor, an angle out of range, or a sensor below the
// store's lowest surface.
std::vector<SensorPoint> readSensorPoints(const std::string& path, const LightFieldStore& store);

// The points as a ray set of one row.
class PointRays final : public RaySet {
 public:
  explicit PointRays(const std::vector<SensorPoint>& points) : points_(points) {}
  std::size_t width() const override { return points_.size(); }
  std::size_t height() const override { return points_.empty() ? 0 : 1; }
  SensorRay ray(std::size_t i) const override { return {points_[i].sensor_m, points_[i].direction}; }
  nlohmann::json describe() const override { return {{"model", "points"}, {"count", points_.size()}}; }

 private:
  const std::vector<SensorPoint>& points_;
};

// Writes the results atomically: one row per input row, columns
//   line, surface_seen, sky_seen, distance_m, voxel_i, voxel_j, voxel_k,
//   then per channel L_sensor_<label>_W_m2_sr_nm, Lo_<label>_W_m2_sr_nm, tau_u_<label>,
//   L_path_<label>_W_m2_sr_nm,
//   then, with sensor bands, per band (by centroid) L_sensor_<band>_W_m2_sr_nm
//   (band_radiance.h),
// preceded by '#' lines with the query's provenance.
void writePointResults(const std::string& path, const SensorQuery& query, const std::vector<SensorPoint>& points,
                       const RayRadiance& result, const nlohmann::json& metadata, const SensorBands* bands = nullptr);

// Reads, computes and writes; returns the times. Throws InputError before computing when a
// band reaches outside the query's wavelengths.
QueryTimes runPointQuery(const SensorQuery& query, const std::string& input, const std::string& output,
                         const SensorBands* bands = nullptr);

}  // namespace plenoscene
