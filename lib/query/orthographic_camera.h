// An orthographic view projected on the ground: parallel rays along one view direction
// (the world zenith and azimuth of the direction from the surface toward the sensor, as
// the store's lobes and `simulate`'s view directions), through a north-up grid of pixel
// centres on the horizontal plane z = ground_z over a footprint rectangle, one pixel per
// ground sample distance. The pixel grid is geo-referenced (GDAL geo-transform). The
// sensor sits up each ray from the surface point at a fixed distance (0: at the surface,
// L = Lo) or at a fixed altitude.
#pragma once

#include "io/spectral_image.h"
#include "query/camera_reader.h"
#include "query/ray_set.h"

namespace plenoscene {

class JsonReader;

struct OrthographicSettings {
  double viewZenith_rad = 0, viewAzimuth_rad = 0;           // toward the sensor; zenith < 89°
  double west_m = 0, south_m = 0, east_m = 0, north_m = 0;  // footprint, local frame
  double groundZ_m = 0;                                     // local z of the footprint's plane
  double groundSampleDistance_m = 1;
  enum class Sensor { AtDistance, AtAltitude } sensor = Sensor::AtDistance;
  double sensorDistance_m = 0;  // along the view direction from each surface point
  double sensorAltitude_m = 0;  // local z of the sensor plane
};

class OrthographicCamera final : public RaySet {
 public:
  // `marchFrom_m`: a distance up the view direction from the footprint's plane beyond
  // every surface of the store (rays start there). Throws InputError for an empty
  // footprint, a non-positive sample distance or a view zenith ≥ 89°.
  OrthographicCamera(const OrthographicSettings& settings, double marchFrom_m);
  std::size_t width() const override { return width_; }
  std::size_t height() const override { return height_; }
  SensorRay ray(std::size_t index) const override;
  SensorRay rayThrough(std::size_t index, double du, double dv) const override;
  double pixelFootprint_m() const override { return s_.groundSampleDistance_m; }
  Vec3d sensorFor(const SensorRay& ray, const Vec3d& surface_m) const override;
  nlohmann::json describe() const override;

  // The pixel grid in world coordinates: local + origin_m.
  GeoReference geoReference(const Vec3d& origin_m, const std::string& crs) const;
  Vec3d towardSensor() const { return toSensor_; }

 private:
  OrthographicSettings s_;
  std::size_t width_ = 0, height_ = 0;
  Vec3d toSensor_;
  double marchFrom_m_;
};

// The camera file's "orthographic" keys (docs/query.md; camera_models.h).
CameraFile readOrthographicCamera(const JsonReader& camera, const LightFieldStore& store);

}  // namespace plenoscene
