// A pushbroom line scanner: a platform flies a straight track at a fixed altitude and
// records one line of pixels per position, `lines` positions evenly spaced from the
// track's start to its end (row 0 at the start). Each line is a pinhole-like fan looking
// straight down, spread across-track so that its pixels tile the swath on the plane
// z = ground_z: pixel centres (column + ½ − pixels/2)·swath/pixels to the right of the
// track (right = along-track × Up, East when flying North), column 0 on the left.
#pragma once

#include "sensor/ray_set.h"

namespace plenoscene {

struct PushbroomSettings {
  double startX_m = 0, startY_m = 0, endX_m = 0, endY_m = 0;  // track, local frame
  double altitude_m = 0;                                      // local z of the platform
  double groundZ_m = 0;                                       // local z of the swath's plane
  double swath_m = 0;
  int pixels = 0;  // across-track
  int lines = 0;   // along-track
};

class PushbroomCamera final : public RaySet {
 public:
  // Throws InputError for a track of zero length, a platform not above ground_z, a
  // non-positive swath, or no pixels or lines.
  explicit PushbroomCamera(const PushbroomSettings& settings);
  std::size_t width() const override { return static_cast<std::size_t>(s_.pixels); }
  std::size_t height() const override { return static_cast<std::size_t>(s_.lines); }
  SensorRay ray(std::size_t index) const override;
  nlohmann::json describe() const override;

 private:
  PushbroomSettings s_;
  Vec3d along_, right_;
};

}  // namespace plenoscene
