#include "reflectance/embedded_materials.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "io/embedded_files.h"
#include "reflectance/material_reader.h"

#include <fmt/format.h>

namespace plenoscene {
namespace {

bool namesFile(const std::string& key) { return key == "file"; }

}  // namespace

nlohmann::json embedMaterials(const nlohmann::json& materials, const std::string& sceneFile) {
  nlohmann::json files = nlohmann::json::object();
  nlohmann::json model = materials;
  embedFiles(model, "/materials", sceneFile, namesFile, files);
  return {{"materials", model}, {"files", files}};
}

std::vector<Material> rebuildMaterials(const nlohmann::json& embedded, const SpectralGrid& grid,
                                       const std::string& source) {
  try {
    if (!embedded.is_object() || !embedded.contains("materials")) {
      throw InputError("expected an object with \"materials\"");
    }
    const MemoryFiles files = embeddedFiles(embedded);
    return readMaterials(JsonReader(embedded.at("materials"), "embedded materials", "/materials"), grid, files);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: the materials it carries do not read back: {}", source, e.what()));
  }
}

}  // namespace plenoscene
