#include "io/embedded_files.h"

#include "core/error.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

namespace plenoscene {

void embedFiles(nlohmann::json& node, const std::string& pointer, const std::string& sceneFile,
                bool (*namesFile)(const std::string& key), nlohmann::json& files) {
  if (!node.is_object()) return;
  const DiskFiles disk(sceneFile);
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
      embedFiles(value, pointer + "/" + key, sceneFile, namesFile, files);
    }
  }
}

MemoryFiles embeddedFiles(const nlohmann::json& carrier) {
  std::map<std::string, std::string> texts;
  if (carrier.contains("files")) {
    for (const auto& [name, text] : carrier.at("files").items()) {
      if (!text.is_string()) throw InputError("malformed embedded file " + name);
      texts[name] = text.get<std::string>();
    }
  }
  return MemoryFiles(std::move(texts));
}

}  // namespace plenoscene
