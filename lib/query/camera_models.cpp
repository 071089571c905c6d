#include "query/camera_models.h"

#include "atmosphere/sensor_above_surface.h"
#include "query/orthographic_camera.h"
#include "query/pinhole_camera.h"
#include "query/pushbroom_camera.h"

#include <fmt/format.h>

namespace plenoscene {

const Registry<CameraReader>& cameraModels() {
  static const Registry<CameraReader> models = [] {
    Registry<CameraReader> r("camera models", "camera file: /model");
    r.add("pinhole", "perspective: position, look-at point, vertical field of view", readPinholeCamera);
    r.add("orthographic", "parallel rays through a north-up ground grid, geo-referenced", readOrthographicCamera);
    r.add("pushbroom", "a detector line along a straight track, with roll and pitch", readPushbroomCamera);
    return r;
  }();
  return models;
}

Vec3d localPoint(const JsonReader& r, const std::string& key, const LightFieldStore& store) {
  const std::vector<double> p = r.numbers(key, 3);
  return Vec3d(p[0], p[1], p[2]) - store.description().origin_m;
}

void requireAboveGround(const JsonReader& r, const std::string& key, double z_local, const LightFieldStore& store) {
  const double lowest = store.lowerCorner_m().z;
  const double z0 = store.description().origin_m.z;
  requireSensorAboveSurface(r.where(key), z_local + z0, lowest + z0, "the store's lowest surface");
}

}  // namespace plenoscene
