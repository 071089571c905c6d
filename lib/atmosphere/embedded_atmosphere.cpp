#include "atmosphere/embedded_atmosphere.h"

#include "atmosphere/atmosphere_reader.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "io/file_source.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

namespace plenoscene {
namespace {

bool namesFile(const std::string& key) { return key == "file" || key == "libradtran"; }

// Replaces every file key below `node` by a name under "files", reading the file.
void embedFiles(nlohmann::json& node, const std::string& pointer, const DiskFiles& disk, const std::string& sceneFile,
                nlohmann::json& files) {
  if (!node.is_object()) return;
  for (auto& [key, value] : node.items()) {
    if (namesFile(key) && value.is_string()) {
      const std::string path = disk.resolve(value.get<std::string>());
      const std::string name = fmt::format("{}_{}", files.size(), std::filesystem::path(path).filename().string());
      try {
        files[name] = disk.text(path, key == "libradtran" ? "uvspec output" : "CSV");
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}/{}: {}", sceneFile, pointer, key, e.what()));
      }
      value = name;
    } else {
      embedFiles(value, pointer + "/" + key, disk, sceneFile, files);
    }
  }
}

}  // namespace

nlohmann::json embedAtmosphere(const nlohmann::json& sun, const nlohmann::json& atmosphere,
                               const std::string& sceneFile) {
  nlohmann::json files = nlohmann::json::object();
  nlohmann::json model = atmosphere;
  embedFiles(model, "/atmosphere", DiskFiles(sceneFile), sceneFile, files);
  return {{"sun", sun}, {"atmosphere", model}, {"files", files}};
}

RebuiltAtmosphere rebuildAtmosphere(const nlohmann::json& embedded, const SpectralGrid& grid,
                                    const std::string& source) {
  try {
    if (!embedded.is_object() || !embedded.contains("sun") || !embedded.contains("atmosphere")) {
      throw InputError("expected an object with \"sun\" and \"atmosphere\"");
    }
    std::map<std::string, std::string> texts;
    if (embedded.contains("files")) {
      for (const auto& [name, text] : embedded.at("files").items()) {
        if (!text.is_string()) throw InputError("malformed embedded file " + name);
        texts[name] = text.get<std::string>();
      }
    }
    const MemoryFiles files(std::move(texts));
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
