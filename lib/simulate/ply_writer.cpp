#include "simulate/ply_writer.h"

#include "io/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace plenoscene {
namespace {

static_assert(sizeof(float) == 4, "PLY float is 32-bit");

template <class T>
char* put(char* cursor, T value) {  // x86-64 is little-endian, as the header states
  std::memcpy(cursor, &value, sizeof(T));
  return cursor + sizeof(T);
}

std::string header(const Scene& scene, const std::vector<const SpectralField*>& fields) {
  const Vec3d& o = scene.mesh.origin_m;
  std::string h = "ply\nformat binary_little_endian 1.0\n";
  h += fmt::format("comment plenoscene {} facets of scene '{}'\n", PLENOSCENE_VERSION, scene.name);
  h += "comment frame: x East, y North, z Up, metres, relative to origin_m\n";
  h += fmt::format("comment origin_m {:.3f} {:.3f} {:.3f}\n", o.x, o.y, o.z);
  if (!scene.crs.empty()) h += "comment crs " + scene.crs + "\n";
  // The face property `material` is an index into these names.
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    h += fmt::format("comment material {} {} ({})\n", m, scene.materials[m].name,
                     scene.materials[m].reflectance->name());
  }
  for (const SpectralField* f : fields) h += fmt::format("comment unit {}{} {}\n", f->name, f->qualifier, f->unit);
  h += fmt::format("element vertex {}\n", scene.mesh.vertices_m.size());
  h += "property float x\nproperty float y\nproperty float z\n";
  h += fmt::format("element face {}\n", scene.facets.size());
  h += "property list uchar uint vertex_indices\n";
  h += "property uint material\nproperty uchar valid\nproperty float area_m2\n";
  for (const SpectralField* f : fields) {
    for (std::size_t c = 0; c < f->channels(); ++c)
      h += fmt::format("property float {}_{}{}\n", f->name, f->grid.label(c), f->qualifier);
  }
  return h + "end_header\n";
}

}  // namespace

void writeFacetsPly(const std::string& path, const Scene& scene, const std::vector<const SpectralField*>& fields) {
  AtomicFile file(path);
  std::ofstream out(file.temporaryPath(), std::ios::binary);
  out << header(scene, fields);
  std::vector<char> bytes(scene.mesh.vertices_m.size() * 12);
  char* cursor = bytes.data();
  for (const Vec3f& v : scene.mesh.vertices_m) {
    cursor = put(put(put(cursor, v.x), v.y), v.z);
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::size_t channels = 0;
  for (const SpectralField* f : fields) channels += f->channels();
  const std::size_t faceBytes = 1 + 12 + 4 + 1 + 4 + 4 * channels;
  constexpr std::size_t kFacesPerChunk = 4096;
  bytes.resize(faceBytes * kFacesPerChunk);
  for (std::size_t first = 0; first < scene.facets.size(); first += kFacesPerChunk) {
    const std::size_t last = std::min(scene.facets.size(), first + kFacesPerChunk);
    cursor = bytes.data();
    for (std::size_t face = first; face < last; ++face) {
      cursor = put(cursor, std::uint8_t{3});
      for (std::uint32_t index : scene.mesh.triangles[face]) cursor = put(cursor, index);
      cursor = put(put(put(cursor, scene.facets.material[face]), scene.facets.valid[face]), scene.facets.area_m2[face]);
      for (const SpectralField* f : fields) {
        std::memcpy(cursor, f->row(face), 4 * f->channels());
        cursor += 4 * f->channels();
      }
    }
    out.write(bytes.data(), cursor - bytes.data());
  }
  out.close();
  if (!out) throw writeFailure(file.temporaryPath());
  file.commit();
}

}  // namespace plenoscene
