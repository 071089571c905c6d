// The local frame of a facet (METHOD.md §1): zenith = unit normal, East and North span
// the tangent plane, right-handed (east × north = normal).
#pragma once

#include "core/direction.h"

namespace plenoscene {

struct LocalFrame {
  Vec3d east;
  Vec3d north;
  Vec3d normal;

  // East is world East (+x) projected on the tangent plane; for normals within 1e-6 rad
  // of ±x, where that projection vanishes, North is world North projected instead.
  static LocalFrame fromNormal(const Vec3d& unitNormal);

  Vec3d worldFromLocal(const Vec3d& v) const { return east * v.x + north * v.y + normal * v.z; }
  Vec3d localFromWorld(const Vec3d& v) const { return {east ^ v, north ^ v, normal ^ v}; }
};

}  // namespace plenoscene
