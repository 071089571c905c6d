#include "query/orthographic_camera.h"

#include "query/camera_models.h"

#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>

namespace plenoscene {

OrthographicCamera::OrthographicCamera(const OrthographicSettings& s, double marchFrom_m)
    : s_(s), marchFrom_m_(marchFrom_m) {
  if (!(s.groundSampleDistance_m > 0)) throw InputError("orthographic camera: the ground sample distance must be > 0");
  if (!(s.east_m > s.west_m && s.north_m > s.south_m)) {
    throw InputError("orthographic camera: the footprint needs east > west and north > south");
  }
  if (!(s.viewZenith_rad >= 0 && s.viewZenith_rad < radiansFromDegrees(89))) {
    throw InputError("orthographic camera: the view zenith must be in [0, 89) degrees");
  }
  const double columns = std::ceil((s.east_m - s.west_m) / s.groundSampleDistance_m - 1e-9);
  const double rows = std::ceil((s.north_m - s.south_m) / s.groundSampleDistance_m - 1e-9);
  if (columns * rows > 1e9)
    throw InputError(fmt::format("orthographic camera: {} × {} pixels is too many", columns, rows));
  width_ = static_cast<std::size_t>(columns);
  height_ = static_cast<std::size_t>(rows);
  toSensor_ = directionFromAngles(s.viewZenith_rad, s.viewAzimuth_rad);
}

SensorRay OrthographicCamera::ray(std::size_t index) const { return rayThrough(index, 0, 0); }

SensorRay OrthographicCamera::rayThrough(std::size_t index, double du, double dv) const {
  const double column = static_cast<double>(index % width_) + 0.5 + du;
  const double row = static_cast<double>(index / width_) + 0.5 + dv;
  const Vec3d ground(s_.west_m + column * s_.groundSampleDistance_m, s_.north_m - row * s_.groundSampleDistance_m,
                     s_.groundZ_m);
  return {ground + toSensor_ * marchFrom_m_, -toSensor_};
}

Vec3d OrthographicCamera::sensorFor(const SensorRay&, const Vec3d& surface) const {
  if (s_.sensor == OrthographicSettings::Sensor::AtDistance) return surface + toSensor_ * s_.sensorDistance_m;
  return surface + toSensor_ * ((s_.sensorAltitude_m - surface.z) / toSensor_.z);
}

GeoReference OrthographicCamera::geoReference(const Vec3d& origin_m, const std::string& crs) const {
  return {s_.west_m + origin_m.x, s_.north_m + origin_m.y, s_.groundSampleDistance_m, s_.groundSampleDistance_m, crs};
}

nlohmann::json OrthographicCamera::describe() const {
  nlohmann::json d{{"model", "orthographic"},
                   {"view_zenith_deg", degreesFromRadians(s_.viewZenith_rad)},
                   {"view_azimuth_deg", degreesFromRadians(s_.viewAzimuth_rad)},
                   {"footprint_local_m", {s_.west_m, s_.south_m, s_.east_m, s_.north_m}},
                   {"ground_z_local_m", s_.groundZ_m},
                   {"ground_sample_distance_m", s_.groundSampleDistance_m},
                   {"width", width_},
                   {"height", height_}};
  if (s_.sensor == OrthographicSettings::Sensor::AtDistance) {
    d["sensor_distance_m"] = s_.sensorDistance_m;
  } else {
    d["sensor_altitude_local_m"] = s_.sensorAltitude_m;
  }
  return d;
}

CameraFile readOrthographicCamera(const JsonReader& r, const LightFieldStore& store) {
  const Vec3d origin = store.description().origin_m;
  OrthographicSettings s;
  s.viewZenith_rad = radiansFromDegrees(r.numberInRange("view_zenith_deg", 0, 88.999, 0));
  s.viewAzimuth_rad = radiansFromDegrees(r.numberInRange("view_azimuth_deg", -360, 360, 0));
  const std::vector<double> f = r.numbers("footprint_m", 4);  // west, south, east, north (world)
  s.west_m = f[0] - origin.x, s.south_m = f[1] - origin.y, s.east_m = f[2] - origin.x, s.north_m = f[3] - origin.y;
  s.groundZ_m = r.number("ground_z_m", 0) - origin.z;
  s.groundSampleDistance_m = r.numberInRange("ground_sample_distance_m", 1e-6, 1e6);
  if (r.has("sensor_distance_m") == r.has("sensor_altitude_m")) {
    r.fail("sensor_distance_m", "exactly one of sensor_distance_m (0: at the surface) or sensor_altitude_m");
  }
  if (r.has("sensor_distance_m")) {
    s.sensor = OrthographicSettings::Sensor::AtDistance;
    s.sensorDistance_m = r.numberInRange("sensor_distance_m", 0, 1e9);
  } else {
    s.sensor = OrthographicSettings::Sensor::AtAltitude;
    s.sensorAltitude_m = r.number("sensor_altitude_m") - origin.z;
    const double top = store.upperCorner_m().z;
    if (s.sensorAltitude_m < top) {
      r.fail("sensor_altitude_m",
             fmt::format("an altitude above the store's highest surface (z ≥ {:.6g} m)", top + origin.z));
    }
  }
  r.finish();
  // Rays start up the view direction beyond every surface of the store.
  const double cosZenith = std::cos(s.viewZenith_rad);
  const double marchFrom = std::max(0.0, (store.upperCorner_m().z - s.groundZ_m) / cosZenith) + store.voxelSize_m();
  auto camera = builtAt(r, [&] { return std::make_unique<OrthographicCamera>(s, marchFrom); });
  CameraFile file;
  file.geo = camera->geoReference(store.description().origin_m, store.description().crs);
  file.camera = std::move(camera);
  return file;
}

}  // namespace plenoscene
