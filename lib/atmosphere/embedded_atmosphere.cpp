#include "atmosphere/embedded_atmosphere.h"

#include "atmosphere/atmosphere_reader.h"
#include "io/csv_table.h"
#include "core/error.h"
#include "core/json_reader.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plenoscene {
namespace {

bool namesFile(const std::string& key) { return key == "file" || key == "libradtran"; }

std::string textOf(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open {}", where, path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces every file key below `node` by a name under "files", reading the file.
void embedFiles(nlohmann::json& node, const std::string& pointer, const std::string& sceneFile, nlohmann::json& files) {
  if (!node.is_object()) return;
  for (auto& [key, value] : node.items()) {
    if (namesFile(key) && value.is_string()) {
      const std::string path = resolveScenePath(sceneFile, value.get<std::string>());
      const std::string name = fmt::format("{}_{}", files.size(), std::filesystem::path(path).filename().string());
      files[name] = textOf(path, fmt::format("{}: {}/{}", sceneFile, pointer, key));
      value = name;
    } else {
      embedFiles(value, pointer + "/" + key, sceneFile, files);
    }
  }
}

// A private folder for the embedded files while the readers read them, removed after.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "plenoscene-atmosphere-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder for the atmosphere");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

nlohmann::json embedAtmosphere(const nlohmann::json& sun, const nlohmann::json& atmosphere,
                               const std::string& sceneFile) {
  nlohmann::json files = nlohmann::json::object();
  nlohmann::json model = atmosphere;
  embedFiles(model, "/atmosphere", sceneFile, files);
  return {{"sun", sun}, {"atmosphere", model}, {"files", files}};
}

RebuiltAtmosphere rebuildAtmosphere(const nlohmann::json& embedded, const SpectralGrid& grid,
                                    const std::string& source) {
  try {
    if (!embedded.is_object() || !embedded.contains("sun") || !embedded.contains("atmosphere")) {
      throw InputError("expected an object with \"sun\" and \"atmosphere\"");
    }
    const ScratchFolder folder;
    if (embedded.contains("files")) {
      for (const auto& [name, text] : embedded.at("files").items()) {
        if (name.find('/') != std::string::npos || !text.is_string()) throw InputError("malformed embedded file " + name);
        std::ofstream(folder.path() / name, std::ios::binary) << text.get<std::string>();
      }
    }
    const std::string file = (folder.path() / "scene.json").string();
    RebuiltAtmosphere rebuilt;
    rebuilt.sun = readSun(JsonReader(embedded.at("sun"), file, "/sun"));
    rebuilt.atmosphere = readAtmosphere(JsonReader(embedded.at("atmosphere"), file, "/atmosphere"), grid, rebuilt.sun);
    return rebuilt;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: the atmosphere it carries does not read back: {}", source, e.what()));
  }
}

}  // namespace plenoscene
