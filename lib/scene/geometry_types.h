// The geometry types of the scene file's "geometry" items (docs/scene-format.md §9): each
// reads its shape keys and builds the item's mesh around its own origin; the scene reader
// then places it (scale, rotate_deg, and the type's translation key). A new type is a
// reader in its own file and one line in geometryTypes() (geometry_types.cpp).
#pragma once

#include "core/json_reader.h"
#include "core/registry.h"
#include "scene/triangle_mesh.h"

#include <cstdint>
#include <string>

namespace plenoscene {

struct GeometryType {
  // The mesh of `item`, every triangle of `material`; files relative to `baseDirectory`.
  TriangleMesh (*read)(const JsonReader& item, std::uint32_t material, const std::string& baseDirectory);
  const char* translationKey;  // the placement key of the translation: "centre_m", "translate_m"
};

// "rectangle", "sphere", "obj" (the item's "type").
const Registry<GeometryType>& geometryTypes();

// Runs `build`; an InputError it throws that does not already start with the item's file is
// prefixed with the JSON pointer of `key`, the key that carries the offending value.
template <class Build>
auto builtAt(const JsonReader& item, const std::string& key, Build&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.rfind(item.file(), 0) == 0) throw;
    throw InputError(item.where(key) + ": " + message);
  }
}

}  // namespace plenoscene
