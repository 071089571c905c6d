// A pinhole (perspective) camera: position, look-at point, up vector, vertical field of
// view and pixel counts. Square pixels; row 0 at the top; the image's right is
// forward × up. Each pixel's ray leaves the position through the pixel's centre on the
// image plane.
#pragma once

#include "query/camera_reader.h"
#include "query/ray_set.h"

namespace plenoscene {

class JsonReader;

struct PinholeSettings {
  Vec3d position_m;  // local frame
  Vec3d lookAt_m;    // local frame
  Vec3d up = Vec3d(0, 0, 1);
  double verticalFov_rad = 0.7;
  int width = 0, height = 0;
};

class PinholeCamera final : public RaySet {
 public:
  // Throws InputError for a look-at point at the position, an up vector along the view,
  // a field of view outside (0, 180)°, or no pixels.
  explicit PinholeCamera(const PinholeSettings& settings);
  std::size_t width() const override { return static_cast<std::size_t>(s_.width); }
  std::size_t height() const override { return static_cast<std::size_t>(s_.height); }
  SensorRay ray(std::size_t index) const override;
  SensorRay rayThrough(std::size_t index, double du, double dv) const override;
  nlohmann::json describe() const override;

 private:
  PinholeSettings s_;
  Vec3d forward_, right_, up_;
  double halfHeight_;  // tan(fov/2): the image plane at unit distance spans ±halfHeight_ vertically
};

// The camera file's "pinhole" keys (docs/query.md; camera_models.h).
CameraFile readPinholeCamera(const JsonReader& camera, const LightFieldStore& store);

}  // namespace plenoscene
