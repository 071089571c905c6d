#include "query/pinhole_camera.h"

#include "query/camera_models.h"

#include "core/error.h"
#include "core/units.h"

#include <cmath>

namespace plenoscene {

PinholeCamera::PinholeCamera(const PinholeSettings& s) : s_(s) {
  const Vec3d view = s.lookAt_m - s.position_m;
  if (!(view.length() > 0)) throw InputError("pinhole camera: look_at_m is the position itself");
  forward_ = view.normalized();
  const Vec3d across = forward_ % s.up;
  if (!(across.length() > 1e-9 * s.up.length()))
    throw InputError("pinhole camera: up_m is parallel to the view direction");
  right_ = across.normalized();
  up_ = right_ % forward_;
  if (!(s.verticalFov_rad > 0 && s.verticalFov_rad < kPi))
    throw InputError("pinhole camera: the field of view must be in (0, 180) degrees");
  if (s.width < 1 || s.height < 1) throw InputError("pinhole camera: the image needs at least one pixel");
  halfHeight_ = std::tan(s.verticalFov_rad / 2);
}

SensorRay PinholeCamera::ray(std::size_t index) const { return rayThrough(index, 0, 0); }

SensorRay PinholeCamera::rayThrough(std::size_t index, double du, double dv) const {
  const double column = static_cast<double>(index % width()) + 0.5 + du;
  const double row = static_cast<double>(index / width()) + 0.5 + dv;
  const double pixel = 2 * halfHeight_ / s_.height;  // square pixels
  const double x = (column - 0.5 * s_.width) * pixel, y = (0.5 * s_.height - row) * pixel;
  return {s_.position_m, (forward_ + right_ * x + up_ * y).normalized()};
}

nlohmann::json PinholeCamera::describe() const {
  return {{"model", "pinhole"},
          {"position_local_m", {s_.position_m.x, s_.position_m.y, s_.position_m.z}},
          {"look_at_local_m", {s_.lookAt_m.x, s_.lookAt_m.y, s_.lookAt_m.z}},
          {"up", {up_.x, up_.y, up_.z}},
          {"vertical_fov_deg", degreesFromRadians(s_.verticalFov_rad)},
          {"width", s_.width},
          {"height", s_.height}};
}

CameraFile readPinholeCamera(const JsonReader& r, const LightFieldStore& store) {
  PinholeSettings s;
  s.position_m = localPoint(r, "position_m", store);
  s.lookAt_m = localPoint(r, "look_at_m", store);
  if (r.has("up")) {
    const std::vector<double> up = r.numbers("up", 3);
    s.up = Vec3d(up[0], up[1], up[2]);
  }
  s.verticalFov_rad = radiansFromDegrees(r.numberInRange("vertical_fov_deg", 1e-3, 179));
  s.width = static_cast<int>(r.integer("width_px", 1, 100'000));
  s.height = static_cast<int>(r.integer("height_px", 1, 100'000));
  requireAboveGround(r, "position_m", s.position_m.z, store);
  r.finish();
  return {builtAt(r, [&] { return std::make_unique<PinholeCamera>(s); }), std::nullopt};
}

}  // namespace plenoscene
