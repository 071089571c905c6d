#include "scene/obj_loader.h"

#include "core/error.h"
#include "scene/geometry_types.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plenoscene {
namespace {

// tinyobjloader reads a coordinate it cannot parse ("nan", "1.2.3", "x") as 0: each
// vertex line's first three coordinates must be finite numbers, checked before it parses.
void checkVertexLines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream fields(line.substr(2));
    std::string token;
    for (int k = 0; k < 3; ++k) {
      double value = 0;
      const bool read = static_cast<bool>(fields >> token);
      const auto [end, error] = read ? std::from_chars(token.data(), token.data() + token.size(), value)
                                     : std::from_chars_result{token.data(), std::errc::invalid_argument};
      if (!read || error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
        throw InputError(fmt::format("{}:{}: vertex coordinate {} is {}, expected a finite number", path, number,
                                     "xyz"[k], read ? "\"" + token + "\"" : "missing"));
      }
    }
  }
}

// tinyobjloader's own number parser differs from the check above: it reads "0e530" as
// 0 * 10^530, which is NaN. Its results are checked as well.
void checkParsedVertices(const std::string& path, const std::vector<tinyobj::real_t>& coordinates) {
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    if (!std::isfinite(coordinates[i])) {
      throw InputError(fmt::format("{}: vertex {} coordinate {} reads as {}, expected a finite number", path,
                                   i / 3 + 1, "xyz"[i % 3], coordinates[i]));
    }
  }
}

}  // namespace

TriangleMesh loadObj(const std::string& path, std::uint32_t material) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such OBJ file");
  checkVertexLines(path);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    throw InputError(fmt::format("{}: cannot read OBJ: {}", path, reader.Error()));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  checkParsedVertices(path, attrib.vertices);
  TriangleMesh mesh;
  const std::size_t vertexCount = attrib.vertices.size() / 3;
  for (std::size_t i = 0; i < vertexCount; ++i) {
    mesh.vertices.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  }
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    for (std::size_t k = 0; k + 2 < indices.size(); k += 3) {
      std::array<std::uint32_t, 3> triangle{};
      for (int c = 0; c < 3; ++c) {
        const int index = indices[k + c].vertex_index;
        if (index < 0 || static_cast<std::size_t>(index) >= vertexCount) {
          throw InputError(fmt::format("{}: shape '{}' face {} refers to vertex {} of {}", path, shape.name, k / 3,
                                       index + 1, vertexCount));
        }
        triangle[c] = static_cast<std::uint32_t>(index);
      }
      mesh.triangles.push_back(triangle);
    }
  }
  if (mesh.triangles.empty()) throw InputError(path + ": the OBJ file holds no faces");
  mesh.materialOfTriangle.assign(mesh.triangles.size(), material);
  return mesh;
}

TriangleMesh readObj(const JsonReader& item, std::uint32_t material, const std::string& baseDirectory) {
  std::filesystem::path file = item.string("file");
  if (file.is_relative()) file = std::filesystem::path(baseDirectory) / file;
  return builtAt(item, "file", [&] { return loadObj(file.string(), material); });
}

}  // namespace plenoscene
