// Where the generated town's objects stand: a square site of terrain with relief, a flat
// sports ground, buildings (boxes with a flat or a gable roof) and tree crowns
// (spheroids on invisible trunks), placed at random without overlap, deterministic for a
// seed. Heights are absolute z in metres; x East, y North, the site centred on the origin.
#pragma once

#include "generate/terrain_relief.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

struct TownOptions {
  long facets = 50'000;  // the target facet count of the whole scene
  std::uint64_t seed = 1;
  double siteSize_m = 160;  // the site is siteSize_m × siteSize_m
  ReliefSettings relief;
  double buildingsPerHectare = 9;
  double treesPerHectare = 25;
};

enum class RoofShape { Flat, Gable };

struct Building {
  double x = 0, y = 0;      // centre of the footprint, m
  double length_m = 0;      // along the ridge (the rotated x axis)
  double width_m = 0;       // across it, width ≤ length
  double rotation_rad = 0;  // of the length axis from East, counter-clockwise
  double base_z = 0;        // bottom of the walls, below the lowest ground of the footprint
  double eave_z = 0;        // top of the walls
  double ridge_z = 0;       // = eave_z for a flat roof
  RoofShape roof = RoofShape::Flat;

  // Footprint corners counter-clockwise seen from above: (−l/2, −w/2), (l/2, −w/2), (l/2, w/2), (−l/2, w/2) rotated.
  void corners(double xs[4], double ys[4]) const;
  bool footprintContains(double px, double py) const;
};

struct TreeCrown {
  double x = 0, y = 0, centre_z = 0;  // m
  double radius_m = 0;                // horizontal semi-axis a
  double halfHeight_m = 0;            // vertical semi-axis c
};

struct TownLayout {
  double siteSize_m = 0;
  AxisRectangle site;
  AxisRectangle sportsGround;  // nominal: the terrain is flat over it
  std::vector<Building> buildings;
  std::vector<TreeCrown> trees;
};

// Places the objects of the town; flattens `relief` over the sports ground. Throws
// InputError when the options leave no room (e.g. a site too small for a sports ground).
TownLayout placeTown(const TownOptions& options, TerrainRelief& relief);

}  // namespace plenoscene
