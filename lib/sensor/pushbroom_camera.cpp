#include "sensor/pushbroom_camera.h"

#include "core/error.h"

namespace plenoscene {

PushbroomCamera::PushbroomCamera(const PushbroomSettings& s) : s_(s) {
  const Vec3d track(s.endX_m - s.startX_m, s.endY_m - s.startY_m, 0);
  if (!(track.length() > 0)) throw InputError("pushbroom camera: the track's start and end coincide");
  if (!(s.altitude_m > s.groundZ_m)) throw InputError("pushbroom camera: the platform must fly above ground_z_m");
  if (!(s.swath_m > 0)) throw InputError("pushbroom camera: the swath must be > 0");
  if (s.pixels < 1 || s.lines < 1) throw InputError("pushbroom camera: it needs at least one pixel and one line");
  along_ = track.normalized();
  right_ = along_ % Vec3d(0, 0, 1);
}

SensorRay PushbroomCamera::ray(std::size_t index) const {
  const double column = static_cast<double>(index % width()) + 0.5, line = static_cast<double>(index / width()) + 0.5;
  const double f = line / s_.lines;
  const Vec3d platform(s_.startX_m + f * (s_.endX_m - s_.startX_m), s_.startY_m + f * (s_.endY_m - s_.startY_m),
                       s_.altitude_m);
  const double across = (column - 0.5 * s_.pixels) * s_.swath_m / s_.pixels;
  const Vec3d onGround = Vec3d(platform.x, platform.y, s_.groundZ_m) + right_ * across;
  return {platform, (onGround - platform).normalized()};
}

nlohmann::json PushbroomCamera::describe() const {
  return {{"model", "pushbroom"},
          {"track_start_local_m", {s_.startX_m, s_.startY_m}},
          {"track_end_local_m", {s_.endX_m, s_.endY_m}},
          {"altitude_local_m", s_.altitude_m},
          {"ground_z_local_m", s_.groundZ_m},
          {"swath_m", s_.swath_m},
          {"pixels", s_.pixels},
          {"lines", s_.lines}};
}

}  // namespace plenoscene
