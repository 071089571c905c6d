#include "query/camera_reader.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "query/camera_models.h"
#include "query/footprint_sampling.h"

namespace plenoscene {

CameraFile cameraFromJson(const nlohmann::json& document, const std::string& file, const LightFieldStore& store) {
  if (!document.is_object()) throw InputError(file + ": expected a JSON object describing a camera");
  const JsonReader r(document, file);
  int samples = 0;  // 0: auto
  if (r.isNumber("footprint_samples")) {
    samples = static_cast<int>(r.integer("footprint_samples", 1, 16));
  } else if (r.string("footprint_samples", "auto") != "auto") {
    r.fail("footprint_samples", "sub-rays per pixel side, 1 to 16, or \"auto\"");
  }
  CameraFile camera = cameraModels().get(r, "model")(r, store);
  camera.footprintSamples = samples > 0 ? samples : autoFootprintSamples(*camera.camera, store);
  return camera;
}

CameraFile readCameraFile(const std::string& path, const LightFieldStore& store) {
  return cameraFromJson(JsonReader::parseFile(path), path, store);
}

}  // namespace plenoscene
