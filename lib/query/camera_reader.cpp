#include "query/camera_reader.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "core/units.h"
#include "io/spectral_image.h"
#include "query/orthographic_camera.h"
#include "query/pinhole_camera.h"
#include "query/pushbroom_camera.h"

#include <fmt/format.h>

#include <cmath>

namespace plenoscene {
namespace {

Vec3d localPoint(const JsonReader& r, const std::string& key, const Vec3d& origin) {
  const std::vector<double> p = r.numbers(key, 3);
  return Vec3d(p[0], p[1], p[2]) - origin;
}

// The store's surfaces are seen from above its lowest voxel layer only.
void requireAboveGround(const JsonReader& r, const std::string& key, double z_local, const LightFieldStore& store) {
  const double lowest = store.lowerCorner_m().z;
  if (z_local < lowest) {
    const double z0 = store.description().origin_m.z;
    r.fail(key, fmt::format("a sensor above the store's lowest surface (world z ≥ {:.6g} m), not at z = {:.6g} m",
                            lowest + z0, z_local + z0));
  }
}

// Errors from a model's own checks name the camera object.
template <class Build>
auto built(const JsonReader& r, Build&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw InputError(r.whereSelf() + ": " + e.what());
  }
}

CameraFile pinhole(const JsonReader& r, const LightFieldStore& store, const Vec3d& origin) {
  PinholeSettings s;
  s.position_m = localPoint(r, "position_m", origin);
  s.lookAt_m = localPoint(r, "look_at_m", origin);
  if (r.has("up")) {
    const std::vector<double> up = r.numbers("up", 3);
    s.up = Vec3d(up[0], up[1], up[2]);
  }
  s.verticalFov_rad = radiansFromDegrees(r.numberInRange("vertical_fov_deg", 1e-3, 179));
  s.width = static_cast<int>(r.integer("width_px", 1, 100'000));
  s.height = static_cast<int>(r.integer("height_px", 1, 100'000));
  requireAboveGround(r, "position_m", s.position_m.z, store);
  r.finish();
  return {built(r, [&] { return std::make_unique<PinholeCamera>(s); }), std::nullopt};
}

CameraFile orthographic(const JsonReader& r, const LightFieldStore& store, const Vec3d& origin) {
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
      r.fail("sensor_altitude_m", fmt::format("an altitude above the store's highest surface (z ≥ {:.6g} m)", top + origin.z));
    }
  }
  r.finish();
  // Rays start up the view direction beyond every surface of the store.
  const double cosZenith = std::cos(s.viewZenith_rad);
  const double marchFrom = std::max(0.0, (store.upperCorner_m().z - s.groundZ_m) / cosZenith) + store.voxelSize_m();
  auto camera = built(r, [&] { return std::make_unique<OrthographicCamera>(s, marchFrom); });
  CameraFile file;
  file.geo = camera->geoReference(store.description().origin_m, store.description().crs);
  file.camera = std::move(camera);
  return file;
}

// A pushbroom's pointing angle: optional (0: nadir), strictly inside (−90, 90) degrees.
double offNadirAngle(const JsonReader& r, const std::string& key) {
  const double angle = r.number(key, 0);
  if (!(std::abs(angle) < 90)) r.fail(key, "an angle in degrees strictly between -90 and 90");
  return angle;
}

CameraFile pushbroom(const JsonReader& r, const LightFieldStore& store, const Vec3d& origin) {
  PushbroomSettings s;
  const std::vector<double> a = r.numbers("track_start_m", 2), b = r.numbers("track_end_m", 2);
  s.startX_m = a[0] - origin.x, s.startY_m = a[1] - origin.y, s.endX_m = b[0] - origin.x, s.endY_m = b[1] - origin.y;
  s.altitude_m = r.number("altitude_m") - origin.z;
  s.groundZ_m = r.number("ground_z_m", 0) - origin.z;
  s.swath_m = r.numberInRange("swath_m", 1e-6, 1e7);
  s.pixels = static_cast<int>(r.integer("pixels", 1, 100'000));
  s.lines = static_cast<int>(r.integer("lines", 1, 1'000'000));
  s.roll_rad = radiansFromDegrees(offNadirAngle(r, "roll_deg"));
  s.pitch_rad = radiansFromDegrees(offNadirAngle(r, "pitch_deg"));
  requireAboveGround(r, "altitude_m", s.altitude_m, store);
  r.finish();
  return {built(r, [&] { return std::make_unique<PushbroomCamera>(s); }), std::nullopt};
}

}  // namespace

CameraFile cameraFromJson(const nlohmann::json& document, const std::string& file, const LightFieldStore& store) {
  if (!document.is_object()) throw InputError(file + ": expected a JSON object describing a camera");
  const JsonReader r(document, file);
  const Vec3d origin = store.description().origin_m;
  const std::string model = r.string("model");
  if (model == "pinhole") return pinhole(r, store, origin);
  if (model == "orthographic") return orthographic(r, store, origin);
  if (model == "pushbroom") return pushbroom(r, store, origin);
  r.fail("model", "\"pinhole\", \"orthographic\" or \"pushbroom\"");
}

CameraFile readCameraFile(const std::string& path, const LightFieldStore& store) {
  return cameraFromJson(JsonReader::parseFile(path), path, store);
}

}  // namespace plenoscene
