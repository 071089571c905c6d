#include "query/camera_reader.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "query/camera_models.h"

namespace plenoscene {

CameraFile cameraFromJson(const nlohmann::json& document, const std::string& file, const LightFieldStore& store) {
  if (!document.is_object()) throw InputError(file + ": expected a JSON object describing a camera");
  const JsonReader r(document, file);
  return cameraModels().get(r, "model")(r, store);
}

CameraFile readCameraFile(const std::string& path, const LightFieldStore& store) {
  return cameraFromJson(JsonReader::parseFile(path), path, store);
}

}  // namespace plenoscene
