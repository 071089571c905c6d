// Tessellated pieces of the generated scene, appended to a TriangleMesh: flat
// parallelogram patches (walls, roof planes, flat roofs), subdivided triangles (gables)
// and spheroids (tree crowns). Every piece's lit side follows the right-hand rule. The
// pieces add vertices and triangles only; the caller assigns materials.
#pragma once

#include "scene/triangle_mesh.h"

#include <utility>

namespace plenoscene {

// nu × nv cells of the parallelogram origin + s·u + t·v (s, t in [0, 1]), two triangles
// each, normal along u × v.
void appendGridPatch(TriangleMesh& mesh, const Vec3d& origin, const Vec3d& u, const Vec3d& v, long nu, long nv);

// The triangle (a, b, c) split into m² congruent triangles, normal along (b − a) × (c − a).
void appendSubdividedTriangle(TriangleMesh& mesh, const Vec3d& a, const Vec3d& b, const Vec3d& c, long m);

// A spheroid with horizontal semi-axis a and vertical semi-axis c: a UV sphere of m + 1
// latitude bands and 2m segments (4m² triangles, scene/primitives.h) scaled and moved.
void appendSpheroid(TriangleMesh& mesh, const Vec3d& centre, double a, double c, long m);

// Subdivision counts that give about `facets` triangles of similar shape.
std::pair<long, long> gridCellsFor(double facets, double length_u, double length_v);  // nu, nv ≥ 1
long triangleSubdivisionFor(double facets);                                           // m ≥ 1
long spheroidBandsFor(double facets);                                                 // m ≥ 3

}  // namespace plenoscene
