// Reads a camera file (docs/query.md): a JSON object with "model" "pinhole",
// "orthographic" or "pushbroom" and its keys, in world coordinates (metres, x East,
// y North, z Up; the store's origin_m is subtracted here) and degrees. Strict: unknown
// keys and values out of range are InputErrors naming the file and key. The store bounds
// the sensor: a sensor below the store's lowest surface is an error. Every model takes
// "footprint_samples": sub-rays per pixel side, 1–16, or "auto" (the default:
// autoFootprintSamples, footprint_sampling.h).
#pragma once

#include "io/spectral_image.h"
#include "lightfield/lightfield_store.h"
#include "query/ray_set.h"

#include <memory>
#include <optional>
#include <string>

namespace plenoscene {

struct CameraFile {
  std::unique_ptr<RaySet> camera;
  std::optional<GeoReference> geo;  // orthographic views only
  int footprintSamples = 1;         // sub-rays per pixel side (footprint_sampling.h)
};

CameraFile readCameraFile(const std::string& path, const LightFieldStore& store);
CameraFile cameraFromJson(const nlohmann::json& document, const std::string& file, const LightFieldStore& store);

}  // namespace plenoscene
