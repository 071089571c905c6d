// A pixel larger than the surface detail sees the mean of what it covers, not the value at
// its centre ray: footprint sampling traces n × n rays through a regular grid of points of
// each pixel (their centres, (i + ½)/n − ½ in pixel units along both axes) and averages
// their radiance. The sub-rays are a ray set of their own (every stage of the query runs
// on them unchanged: surfaces, Lo, path terms per sub-ray); the image keeps per pixel the
// mean over the sub-rays that saw something (a surface or the sky), and counts the pixel as
// seeing a surface when any of its sub-rays does.
#pragma once

#include "lightfield/lightfield_store.h"
#include "query/ray_set.h"

#include <cstddef>

namespace plenoscene {

// The most sub-rays per pixel side that "auto" chooses.
inline constexpr int kAutoFootprintSamplesMax = 8;

// n × n sub-rays per pixel of `pixels`, numbered row by row over the n-times-finer grid.
class FootprintRays final : public RaySet {
 public:
  FootprintRays(const RaySet& pixels, int samplesPerSide) : pixels_(pixels), n_(samplesPerSide) {}
  std::size_t width() const override { return pixels_.width() * std::size_t(n_); }
  std::size_t height() const override { return pixels_.height() * std::size_t(n_); }
  SensorRay ray(std::size_t index) const override;
  Vec3d sensorFor(const SensorRay& ray, const Vec3d& surface_m) const override {
    return pixels_.sensorFor(ray, surface_m);
  }
  nlohmann::json describe() const override;

  // The pixel a sub-ray belongs to.
  std::size_t pixelOf(std::size_t index) const;

 private:
  const RaySet& pixels_;
  int n_;
};

// The store's surface detail, m: the median longest edge of its triangles (with a surface), else
// half its voxel size (the default voxel is twice the median facet edge).
double surfaceDetail_m(const LightFieldStore& store);

// "auto": ⌈pixel footprint / surface detail⌉ samples per side, 1 to kAutoFootprintSamplesMax;
// 1 for a view whose pixel size varies over the image (pinhole).
int autoFootprintSamples(const RaySet& camera, const LightFieldStore& store);

}  // namespace plenoscene
