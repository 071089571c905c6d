// What a query looks along: a set of rays, each from where marching starts toward the
// scene, and the rule that places the sensor for the path terms of formula (14). Cameras
// (pinhole_camera.h, orthographic_camera.h, pushbroom_camera.h) and point lists
// (point_query.h) are ray sets. Coordinates are the store's local frame (world minus
// origin_m), metres; directions are unit world vectors. Shared read-only by every thread.
#pragma once

#include "core/direction.h"

#include <nlohmann/json.hpp>

#include <cstddef>

namespace plenoscene {

struct SensorRay {
  Vec3d origin_m;   // where the ray starts: the sensor itself, except for orthographic views
  Vec3d direction;  // unit, from the sensor into the scene
};

class RaySet {
 public:
  virtual ~RaySet() = default;
  // Rays are numbered row by row: index = row · width() + column.
  virtual std::size_t width() const = 0;
  virtual std::size_t height() const = 0;
  std::size_t size() const { return width() * height(); }
  virtual SensorRay ray(std::size_t index) const = 0;
  // The ray through the point (du, dv) of pixel `index`, in pixel units from its centre
  // (du along its row, dv down its column, each in [−½, ½]), for footprint sampling
  // (footprint_sampling.h). A point set's rays have no area: their one ray.
  virtual SensorRay rayThrough(std::size_t index, double du, double dv) const {
    (void)du, (void)dv;
    return ray(index);
  }
  // A pixel's size on the ground where the view fixes it (orthographic: the ground sample
  // distance; pushbroom: across-track), metres; 0 where it varies over the image (pinhole).
  virtual double pixelFootprint_m() const { return 0; }
  // The sensor's position for a surface point met on `ray` (the ray's origin unless the
  // view places it otherwise, as an orthographic view at a fixed distance or altitude).
  virtual Vec3d sensorFor(const SensorRay& ray, const Vec3d& surface_m) const {
    (void)surface_m;
    return ray.origin_m;
  }
  virtual nlohmann::json describe() const = 0;  // for the outputs' metadata
};

}  // namespace plenoscene
