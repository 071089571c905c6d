// The generated town as triangles, one mesh per material, with a facet budget spread
// over the surfaces in proportion to their area (so facets have about the same size
// everywhere): the terrain as a height-field grid (the sports ground is its cells inside
// the field, snapped inward to grid lines; cells wholly inside a building are left out),
// walls and roofs as patches, crowns as spheroids. The terrain takes what the other
// surfaces leave of the target, so the total lands within a few facets per grid row.
#pragma once

#include "generate/town_layout.h"
#include "scene/triangle_mesh.h"

#include <array>
#include <string>

namespace plenoscene {

enum class TownMaterial { Soil, Grass, Wall, Roof, Canopy };
inline constexpr std::size_t kTownMaterialCount = 5;
const char* nameOf(TownMaterial material);

struct TownMesh {
  std::array<TriangleMesh, kTownMaterialCount> byMaterial;  // indexed by TownMaterial
  long gridCells = 0;                                       // the terrain grid is gridCells × gridCells
  double cell_m = 0;                                        // its spacing
  long cellsUnderBuildings = 0;                             // left out of the terrain
  AxisRectangle sportsGround;                               // as meshed, snapped inward to grid lines

  std::size_t facetCount() const;
};

// Throws InputError when the target is too small for the layout's buildings and crowns.
TownMesh tessellateTown(const TownLayout& town, const TerrainRelief& relief, long targetFacets);

}  // namespace plenoscene
