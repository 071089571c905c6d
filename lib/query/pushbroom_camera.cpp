#include "query/pushbroom_camera.h"

#include "query/camera_models.h"

#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

// Rodrigues' rotation of v about the unit axis k by the angle whose cosine and sine are
// given (right-handed). With cos = 1 and sin = 0 it returns v exactly.
Vec3d rotated(const Vec3d& v, const Vec3d& k, double cosA, double sinA) {
  return v * cosA + (k % v) * sinA + k * ((k ^ v) * (1 - cosA));
}

}  // namespace

PushbroomCamera::PushbroomCamera(const PushbroomSettings& s) : s_(s) {
  const Vec3d track(s.endX_m - s.startX_m, s.endY_m - s.startY_m, 0);
  if (!(track.length() > 0)) throw InputError("pushbroom camera: the track's start and end coincide");
  if (!(s.altitude_m > s.groundZ_m)) throw InputError("pushbroom camera: the platform must fly above ground_z_m");
  if (!(s.swath_m > 0)) throw InputError("pushbroom camera: the swath must be > 0");
  if (s.pixels < 1 || s.lines < 1) throw InputError("pushbroom camera: it needs at least one pixel and one line");
  const double quarterTurn = kPi / 2;
  if (!(std::abs(s.roll_rad) < quarterTurn))
    throw InputError("pushbroom camera: roll_deg must be in (-90, 90) degrees");
  if (!(std::abs(s.pitch_rad) < quarterTurn))
    throw InputError("pushbroom camera: pitch_deg must be in (-90, 90) degrees");
  along_ = track.normalized();
  right_ = along_ % Vec3d(0, 0, 1);
  cosRoll_ = std::cos(s.roll_rad), sinRoll_ = std::sin(s.roll_rad);
  cosPitch_ = std::cos(s.pitch_rad), sinPitch_ = std::sin(s.pitch_rad);
  // z of the pointed fan is linear in the across-track offset: its edges bound it.
  for (const double edge : {-0.5 * s.swath_m, 0.5 * s.swath_m}) {
    const Vec3d look = pointed(Vec3d(0, 0, s.altitude_m), edge).normalized();
    if (!(look.z < 0)) {
      throw InputError(fmt::format(
          "pushbroom camera: with roll_deg = {:.6g} and pitch_deg = {:.6g} the swath's {} edge looks {:.3g}° above "
          "the horizon; every pixel must look below it (less roll or pitch, or a narrower swath_m)",
          degreesFromRadians(s.roll_rad), degreesFromRadians(s.pitch_rad), edge < 0 ? "left" : "right",
          degreesFromRadians(std::asin(std::min(1.0, look.z)))));
    }
  }
}

Vec3d PushbroomCamera::pointed(const Vec3d& platform, double across_m) const {
  const Vec3d nadirFan = Vec3d(platform.x, platform.y, s_.groundZ_m) + right_ * across_m - platform;
  // Pitch about right_ turns Down toward along_ (right_ × Down = along_); roll about
  // −along_ turns Down toward right_ ((−along_) × Down = right_).
  return rotated(rotated(nadirFan, right_, cosPitch_, sinPitch_), -along_, cosRoll_, sinRoll_);
}

SensorRay PushbroomCamera::ray(std::size_t index) const { return rayThrough(index, 0, 0); }

SensorRay PushbroomCamera::rayThrough(std::size_t index, double du, double dv) const {
  const double column = static_cast<double>(index % width()) + 0.5 + du;
  const double line = static_cast<double>(index / width()) + 0.5 + dv;
  const double f = line / s_.lines;
  const Vec3d platform(s_.startX_m + f * (s_.endX_m - s_.startX_m), s_.startY_m + f * (s_.endY_m - s_.startY_m),
                       s_.altitude_m);
  const double across = (column - 0.5 * s_.pixels) * s_.swath_m / s_.pixels;
  return {platform, pointed(platform, across).normalized()};
}

Vec3d PushbroomCamera::onGround(const SensorRay& ray) const {
  return ray.origin_m + ray.direction * ((s_.groundZ_m - ray.origin_m.z) / ray.direction.z);
}

nlohmann::json PushbroomCamera::describe() const {
  nlohmann::json corners = nlohmann::json::array();
  for (const std::size_t index : {std::size_t{0}, width() - 1, size() - 1, size() - width()}) {
    const Vec3d g = onGround(ray(index));
    corners.push_back({g.x, g.y});
  }
  return {{"model", "pushbroom"},
          {"track_start_local_m", {s_.startX_m, s_.startY_m}},
          {"track_end_local_m", {s_.endX_m, s_.endY_m}},
          {"altitude_local_m", s_.altitude_m},
          {"ground_z_local_m", s_.groundZ_m},
          {"swath_m", s_.swath_m},
          {"across_track_fov_deg",
           degreesFromRadians(2 * std::atan(0.5 * s_.swath_m / (s_.altitude_m - s_.groundZ_m)))},
          {"roll_deg", degreesFromRadians(s_.roll_rad)},
          {"pitch_deg", degreesFromRadians(s_.pitch_rad)},
          {"corner_pixels_on_ground_local_m", corners},  // pixels (0, 0), (w−1, 0), (w−1, h−1), (0, h−1)
          {"georeference", "none: rows follow the track and columns the detector line, not a north-up grid"},
          {"pixels", s_.pixels},
          {"lines", s_.lines}};
}

namespace {

// A pushbroom's pointing angle: optional (0: nadir), strictly inside (−90, 90) degrees.
double offNadirAngle(const JsonReader& r, const std::string& key) {
  const double angle = r.number(key, 0);
  if (!(std::abs(angle) < 90)) r.fail(key, "an angle in degrees strictly between -90 and 90");
  return angle;
}

}  // namespace

CameraFile readPushbroomCamera(const JsonReader& r, const LightFieldStore& store) {
  const Vec3d origin = store.description().origin_m;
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
  return {builtAt(r, [&] { return std::make_unique<PushbroomCamera>(s); }), std::nullopt};
}

}  // namespace plenoscene
