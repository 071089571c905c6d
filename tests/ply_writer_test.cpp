// facets.ply against the PLY format (Turk 1994, as MeshLab and CloudCompare read it):
// the header declares what follows, and the binary body has exactly the declared size.
#include "scene_fixtures.h"
#include "simulate/ply_writer.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;

TEST_CASE("facets.ply: header, per-face properties and body size match the format", "[ply]") {
  json s = baseScene();
  s["geometry"] = {rectangle(2, 2, 8), sphere(0.5, 24, {0, 0, 2})};
  const Scene scene = makeScene(s);
  const Irradiance light = computeIrradiance(scene);
  const TempDirectory folder;
  const std::string path = (folder.path() / "facets.ply").string();
  writeFacetsPly(path, scene, {&light.E_dir, &light.E_sky});

  std::ifstream in(path, std::ios::binary);
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string bytes = whole.str();
  const std::size_t end = bytes.find("end_header\n");
  REQUIRE(end != std::string::npos);
  const std::string header = bytes.substr(0, end);
  CHECK(header.rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  CHECK(header.find("element vertex " + std::to_string(scene.mesh.vertices_m.size())) != std::string::npos);
  CHECK(header.find("element face 32") != std::string::npos);
  CHECK(header.find("property float E_dir_450nm") != std::string::npos);
  CHECK(header.find("property float E_sky_650nm") != std::string::npos);
  CHECK(header.find("comment origin_m") != std::string::npos);
  CHECK(header.find("comment material 0 grey (lambertian)\n") != std::string::npos);  // the fixture's one material
  const std::size_t body = bytes.size() - (end + std::strlen("end_header\n"));
  // vertices: 3 floats; faces: uchar count + 3 uint + uint material + uchar valid + float area + 4 floats
  CHECK(body == scene.mesh.vertices_m.size() * 12 + 32 * (1 + 12 + 4 + 1 + 4 + 4 * 4));

  // The first face's E_dir at 450 nm, read back from its byte offset.
  const std::size_t firstFace = end + std::strlen("end_header\n") + scene.mesh.vertices_m.size() * 12;
  float value;
  std::memcpy(&value, bytes.data() + firstFace + 1 + 12 + 4 + 1 + 4, 4);
  CHECK(value == light.E_dir.at(0, 0));
  // No temporary file is left behind.
  CHECK(std::distance(std::filesystem::directory_iterator(folder.path()), {}) == 1);
}
