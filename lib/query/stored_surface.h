// The surface a format-3 store keeps (lightfield/surface_sheets.h), as a query meets it: a
// ray is intersected with the store's own triangles (Embree), so silhouettes and edges are
// where the mesh has them at any pixel size, and the radiance toward the sensor is formula
// (13) of the triangle's sheet, evaluated with the scene's own reflectance model:
//   Lo(ω) = ρ_m(ω_sun, ω)/π · F τd E0 max(0, n_t·ω_sun) + Σ_k d_k Y_k(ω),
// exact in the sun's directional shape (hot spots included) and within the sheet tolerance
// and the diffuse lobe's fit otherwise. Shared read-only by every thread.
#pragma once

#include "lightfield/lightfield_store.h"
#include "lightfield/spherical_harmonics_basis.h"
#include "reflectance/material.h"
#include "scene/facet_table.h"
#include "trace/ray_tracer.h"

#include <memory>
#include <optional>
#include <vector>

namespace plenoscene {

class StoredSurface {
 public:
  // Rebuilds the materials the store carries and the ray tracer over its triangles.
  // InputError naming the store's path when it has no sheets (format 1 or 2) or its
  // materials do not read back or do not cover the sheets' material ids.
  StoredSurface(const LightFieldStore& store, const std::string& path);
  ~StoredSurface();

  struct Hit {
    std::uint32_t triangle = 0;
    double distance_m = 0;  // from the ray's origin
  };
  // First triangle along origin + t·direction (local frame, unit direction), t ≤ maxDistance_m.
  std::optional<Hit> firstHit(const Vec3d& origin_local_m, const Vec3d& direction, double maxDistance_m = 1e300) const;

  // Lo (W m-2 sr-1 nm-1) of triangle t toward the unit world direction, for `count` store
  // channels into L; false (L untouched) when the triangle is seen from behind or edge-on.
  bool radiance(std::uint32_t triangle, const Vec3d& toViewer, const std::size_t* channels, std::size_t count,
                double* L) const;

  std::uint32_t sheetOf(std::uint32_t triangle) const { return sheets_.sheetOfTriangle[triangle]; }
  const Vec3f& normalOf(std::uint32_t triangle) const { return facets_.normal[triangle]; }
  const LightFieldStore::VoxelCoord& voxelOf(std::uint32_t triangle) const { return sheets_.voxel[sheetOf(triangle)]; }

 private:
  const SurfaceSheets& sheets_;
  std::vector<Material> materials_;
  std::vector<double> sunBeam_;
  Vec3d toSun_;
  SphericalHarmonicsBasis basis_;
  LocalMesh mesh_;
  FacetTable facets_;
  std::unique_ptr<RayTracer> tracer_;
  Vec3d lower_m_, upper_m_;  // the triangles' bounding box, widened a little
};

}  // namespace plenoscene
