// A pushbroom line scanner: a platform flies a straight track at a fixed altitude and
// records one line of pixels per position, `lines` positions evenly spaced from the
// track's start to its end (row 0 at the start). Each line is a fan from a straight
// detector array: pointed at nadir, its pixel centres tile the swath on the plane
// z = ground_z, (column + ½ − pixels/2)·swath/pixels to the right of the track
// (right = along-track × Up, East when flying North), column 0 on the left. The swath
// thus fixes the across-track field of view, 2·atan(swath / 2(altitude − ground_z)).
// The line of sight may be pointed off nadir: the whole fan is tilted forward by the
// pitch about the across-track axis, then to the right by the roll about the track axis
// (both world-fixed axes through the platform). The centre ray then meets the plane
// z = ground_z at H·tan(roll) right of the track and H·tan(pitch)/cos(roll) ahead of the
// platform, H = altitude − ground_z; pixel footprints grow off nadir.
#pragma once

#include "query/camera_reader.h"
#include "query/ray_set.h"

namespace plenoscene {

class JsonReader;

struct PushbroomSettings {
  double startX_m = 0, startY_m = 0, endX_m = 0, endY_m = 0;  // track, local frame
  double altitude_m = 0;                                      // local z of the platform
  double groundZ_m = 0;                                       // local z of the swath's plane
  double swath_m = 0;                                         // on the plane z = ground_z, at nadir
  int pixels = 0;                                             // across-track
  int lines = 0;                                              // along-track
  double roll_rad = 0;   // the line of sight's tilt to the right of the track; |roll| < 90°
  double pitch_rad = 0;  // its tilt forward along the track; |pitch| < 90°
};

class PushbroomCamera final : public RaySet {
 public:
  // Throws InputError for a track of zero length, a platform not above ground_z, a
  // non-positive swath, no pixels or lines, |roll| or |pitch| not below 90°, or a
  // pointing that puts an edge of the swath's fan at or above the horizon.
  explicit PushbroomCamera(const PushbroomSettings& settings);
  std::size_t width() const override { return static_cast<std::size_t>(s_.pixels); }
  std::size_t height() const override { return static_cast<std::size_t>(s_.lines); }
  SensorRay ray(std::size_t index) const override;
  SensorRay rayThrough(std::size_t index, double du, double dv) const override;
  double pixelFootprint_m() const override { return s_.swath_m / s_.pixels; }
  nlohmann::json describe() const override;

  // Where a ray meets the plane z = ground_z, local frame.
  Vec3d onGround(const SensorRay& ray) const;

 private:
  // The nadir fan's vector from the platform to the point `across_m` right of the track
  // on the plane z = ground_z, turned by the pitch, then the roll.
  Vec3d pointed(const Vec3d& platform, double across_m) const;

  PushbroomSettings s_;
  Vec3d along_, right_;
  double cosRoll_ = 1, sinRoll_ = 0, cosPitch_ = 1, sinPitch_ = 0;
};

// The camera file's "pushbroom" keys (docs/query.md; camera_models.h).
CameraFile readPushbroomCamera(const JsonReader& camera, const LightFieldStore& store);

}  // namespace plenoscene
