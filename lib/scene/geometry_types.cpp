#include "scene/geometry_types.h"

#include "scene/obj_loader.h"
#include "scene/primitives.h"

namespace plenoscene {

const Registry<GeometryType>& geometryTypes() {
  static const Registry<GeometryType> types = [] {
    Registry<GeometryType> r("geometry types", "scene file: /geometry/<i>/type");
    r.add("rectangle", "a rectangle of size_m in the z = 0 plane, normal +z, of `facets` triangles",
          {readRectangle, "centre_m"});
    r.add("sphere", "a UV sphere of radius_m with outward normals, of `triangles` triangles",
          {readUvSphere, "centre_m"});
    r.add("obj", "every face of a Wavefront OBJ file, triangulated", {readObj, "translate_m"});
    return r;
  }();
  return types;
}

}  // namespace plenoscene
