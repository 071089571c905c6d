// The camera models of a camera file by name ("model", docs/query.md "Cameras"). Each
// camera's file holds its reader (world coordinates in, the store's local frame out); a
// new model is that file and one line in cameraModels() (camera_models.cpp).
#pragma once

#include "core/error.h"
#include "core/json_reader.h"
#include "core/registry.h"
#include "query/camera_reader.h"

#include <string>

namespace plenoscene {

// Reads the camera object's keys (not "model") and finishes the object.
using CameraReader = CameraFile (*)(const JsonReader& camera, const LightFieldStore& store);

// "pinhole", "orthographic", "pushbroom".
const Registry<CameraReader>& cameraModels();

// For the readers: the world point at `key` in the store's local frame.
Vec3d localPoint(const JsonReader& camera, const std::string& key, const LightFieldStore& store);

// For the readers: fails at `key` unless the local height z_local is above the store's
// lowest voxel layer (the store's surfaces are seen from above it only).
void requireAboveGround(const JsonReader& camera, const std::string& key, double z_local, const LightFieldStore& store);

// For the readers: runs `build`; an InputError from a model's own checks is prefixed with
// the camera object's pointer.
template <class Build>
auto builtAt(const JsonReader& camera, Build&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw InputError(camera.whereSelf() + ": " + e.what());
  }
}

}  // namespace plenoscene
