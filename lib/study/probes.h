// The probe facets of an accuracy study: where each sweep reports its values. Four kinds,
// each named in the scene (study.probes.<key>_m, a world point: the facet whose centroid
// is nearest) or chosen from the geometry:
//   open_ground      the ground facet farthest (horizontally) from the occluders' footprint
//                    centre, or the ground's centre when nothing stands above the ground
//   below_occluder   the ground facet nearest below the occluders' footprint centre
//   occluder_bottom  the occluder facet that faces most steeply down (nearest the centre)
//   occluder_top     the occluder facet that faces most steeply up (nearest the centre)
// The ground is the lowest level of upward-facing facets (normal within 2.6° of +z);
// occluders are the other facets. Kinds the geometry does not have are left out.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace plenoscene {

struct Probe {
  std::string key;    // e.g. "below_occluder"
  std::string label;  // e.g. "ground below the occluder"
  std::size_t facet = 0;
  std::string chosenBy;  // how it was found, for the report
};

// Throws InputError when the scene has no valid facet.
std::vector<Probe> chooseProbes(const Scene& scene);

}  // namespace plenoscene
