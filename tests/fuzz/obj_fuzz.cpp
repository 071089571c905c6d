// Fuzz target: the OBJ reader (tinyobjloader behind plenoscene's vertex-line check). Any input
// must give finite vertices or an InputError; anything else is a finding.
#include "core/error.h"
#include "scene/obj_loader.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/plenoscene_fuzz_" + std::to_string(::getpid()) + ".obj";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const plenoscene::TriangleMesh mesh = plenoscene::loadObj(path, 0);
    for (const auto& v : mesh.vertices) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
    }
    for (const auto& t : mesh.triangles) {
      for (std::uint32_t i : t) {
        if (i >= mesh.vertices.size()) std::abort();
      }
    }
  } catch (const plenoscene::InputError&) {
  }
  return 0;
}
