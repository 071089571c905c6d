// facets.ply: binary little-endian PLY with the local-frame mesh and one float property
// per face for every field and channel (e.g. E_dir_550nm), which MeshLab, CloudCompare
// and Blender can colour by. Comments carry the units and the geo-referencing origin.
#pragma once

#include "core/spectral_field.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace plenoscene {

void writeFacetsPly(const std::string& path, const Scene& scene, const std::vector<const SpectralField*>& fields);

}  // namespace plenoscene
