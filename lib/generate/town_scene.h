// `plenoscene generate`: a procedural town written as one OBJ file per material and a
// scene.json (docs/scene-format.md) that refers to them — deterministic for a seed, the
// same bytes every time. Materials and their sources are in docs/scene-generator.md.
#pragma once

#include "generate/town_layout.h"
#include "generate/town_mesh.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace plenoscene {

struct TownSceneOptions {
  TownOptions town;
  std::vector<double> wavelengths_nm{450, 550, 650};
  int backgroundRays = 64;  // gathering K
  int bounces = 1;          // background bounces (0: auto)
};

struct GeneratedTown {
  TownLayout layout;
  TownMesh mesh;
};

// Layout and triangles, in memory. Throws InputError for options out of range.
GeneratedTown generateTown(const TownOptions& options);

// The scene file's JSON for a generated town whose OBJ files are `<material>.obj` beside it.
nlohmann::json townSceneJson(const TownSceneOptions& options, const GeneratedTown& town);

struct TownSceneSummary {
  std::string scenePath;
  std::size_t facets = 0;
  std::array<std::size_t, kTownMaterialCount> facetsByMaterial{};
  std::size_t buildings = 0, trees = 0;
};

// Writes folder/scene.json and folder/<material>.obj (creating the folder).
TownSceneSummary writeTownScene(const std::string& folder, const TownSceneOptions& options);

}  // namespace plenoscene
