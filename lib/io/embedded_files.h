// Inputs made self-contained: every file an input object names is read and carried as text
// under a name of its own, so that the same model can be rebuilt later without the
// scene's folder (the light-field store keeps the atmosphere and the materials this way).
// The rebuilt model reads those texts from memory through the ordinary readers
// (MemoryFiles, io/file_source.h): the same parsing, so the same model bit for bit.
#pragma once

#include "io/file_source.h"

#include <nlohmann/json.hpp>

#include <string>

namespace plenoscene {

// Replaces the value of every string key below `node` that `namesFile(key)` accepts by a
// new name under `files` ({"<name>": "<text>"}), reading the file it named (relative to
// `sceneFile`'s folder). `pointer` is node's JSON pointer in the scene file, for messages.
void embedFiles(nlohmann::json& node, const std::string& pointer, const std::string& sceneFile,
                bool (*namesFile)(const std::string& key), nlohmann::json& files);

// The texts of an embedded "files" object (absent: none); InputError for a non-string text.
MemoryFiles embeddedFiles(const nlohmann::json& carrier);

}  // namespace plenoscene
