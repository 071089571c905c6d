// An at-sensor image (formula 14) of a camera from the light-field store: one pixel per
// ray of the camera, L_sensor per channel, surfaceSeen = 1 where the ray met a surface
// voxel (front or back), and for orthographic views the geo-reference of the pixel grid.
// Sky pixels hold the sky radiance; pixels that see nothing hold the mask value 0.
#pragma once

#include "io/spectral_image.h"
#include "query/at_sensor_radiance.h"

#include <optional>

namespace plenoscene {

// The image's metadata carries "surface_pixel_spacing_m" (below) and, when the image is
// answered from the voxel lobes alone and its pixels are more than 4 times finer than the
// store's voxels, a "warnings" entry saying so: the image then resolves no more than the
// voxels (docs/query.md). The store's triangles resolve what the mesh does.
// With footprintSamples n > 1, each pixel is the mean of n × n sub-rays (footprint_sampling.h).
SpectralImage renderSensorImage(const SensorQuery& query, const RaySet& camera, const std::optional<GeoReference>& geo,
                                QueryTimes* times = nullptr, int footprintSamples = 1);

// The median distance between the surface points of horizontally neighbouring pixels that
// both saw a surface, m: the image's sampling on the scene whatever the camera; 0 when no
// two neighbours did.
double surfacePixelSpacing_m(const RaySet& camera, const RayRadiance& radiance);

// The query's provenance for the outputs' metadata: units, conventions, the path-term
// tabulation and its measured error.
nlohmann::json queryMetadata(const SensorQuery& query, const RaySet& rays, const QueryTimes& times);

}  // namespace plenoscene
