#include "atmosphere/embedded_atmosphere.h"

#include "atmosphere/atmosphere_reader.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "io/embedded_files.h"

#include <fmt/format.h>

namespace plenoscene {
namespace {

bool namesFile(const std::string& key) { return key == "file" || key == "libradtran"; }

}  // namespace

nlohmann::json embedAtmosphere(const nlohmann::json& sun, const nlohmann::json& atmosphere,
                               const std::string& sceneFile) {
  nlohmann::json files = nlohmann::json::object();
  nlohmann::json model = atmosphere;
  embedFiles(model, "/atmosphere", sceneFile, namesFile, files);
  return {{"sun", sun}, {"atmosphere", model}, {"files", files}};
}

RebuiltAtmosphere rebuildAtmosphere(const nlohmann::json& embedded, const SpectralGrid& grid,
                                    const std::string& source) {
  try {
    if (!embedded.is_object() || !embedded.contains("sun") || !embedded.contains("atmosphere")) {
      throw InputError("expected an object with \"sun\" and \"atmosphere\"");
    }
    const MemoryFiles files = embeddedFiles(embedded);
    const std::string file = "embedded atmosphere";  // names the model in messages
    RebuiltAtmosphere rebuilt;
    rebuilt.sun = readSun(JsonReader(embedded.at("sun"), file, "/sun"));
    rebuilt.atmosphere =
        readAtmosphere(JsonReader(embedded.at("atmosphere"), file, "/atmosphere"), grid, rebuilt.sun, files);
    return rebuilt;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: the atmosphere it carries does not read back: {}", source, e.what()));
  }
}

}  // namespace plenoscene
