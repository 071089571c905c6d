// Formula (14) for every ray of a ray set, from the light-field store alone:
//   L_sensor = Lo·τu + L_path,
// with Lo of the first surface along the ray toward the sensor, and τu, L_path of the path
// from that surface point to the sensor (tabulated per query, path_term_table.h). With the
// store's surface (format 3, stored_surface.h) the surface is the first of the store's
// triangles and Lo its sheet's formula (13); without it, the first surface voxel (entered
// at its face) and its lobe. A ray that meets no surface sees the sky when it goes up (the
// atmosphere's downwelling sky radiance toward that direction times the share of it
// scattered into the ray above the sensor, sky_share_table.h), and otherwise nothing:
// L = 0, the mask value. A surface seen from behind (a triangle; a voxel
// edge-on too, a projected area ≤ 1 % of its facet area toward the sensor) stops the ray:
// surfaces are opaque and facets emit from their front side only, so Lo = 0 there and the
// sensor sees the path radiance alone. Rays run in parallel over tiles of 16 × 16 (TBB).
#pragma once

#include "atmosphere/atmosphere.h"
#include "lightfield/lightfield_store.h"
#include "query/path_term_table.h"
#include "query/ray_set.h"
#include "query/sky_share_table.h"
#include "query/stored_surface.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// What a query reads: the store, the atmosphere rebuilt from it, the channels asked for.
struct SensorQuery {
  const LightFieldStore* store = nullptr;
  const Atmosphere* atmosphere = nullptr;
  const StoredSurface* surface = nullptr;  // the store's triangles and sheets; null: its voxel lobes
  std::vector<std::size_t> channels;       // store channels, in output order
  double pathTolerance = 1e-4;             // largest relative error of the tabulated τu and L_path
  std::size_t pathCallBudget = 16000;      // atmosphere calls the path-term table may spend
  double skyShareTolerance = 5e-3;         // largest error of the tabulated sky share, relative to the ground's sky
  std::size_t skyShareCallBudget = 4000;   // atmosphere calls (0.3–0.5 ms each) the sky-share table may spend
  bool showProgress = false;

  // A query of every channel of the store.
  static SensorQuery ofEveryChannel(const LightFieldStore& store, const Atmosphere& atmosphere,
                                    const StoredSurface* surface);
};

enum class Seen : std::uint8_t {
  Nothing = 0,            // went down (or sideways) and met no surface: mask value 0
  Surface = 1,            // a surface (triangle or voxel), seen from its front
  SurfaceFromBehind = 2,  // a surface seen from behind (a voxel: or edge-on): Lo = 0
  Sky = 3,                // went up and met no surface: sky radiance
};

// Per ray; arrays of rays × channels are [ray · channels + channel].
struct RayRadiance {
  std::vector<float> L_sensor;           // W m-2 sr-1 nm-1
  std::vector<float> Lo, tau_u, L_path;  // filled only with keepParts
  std::vector<Seen> seen;
  std::vector<double> distance_m;  // sensor to the surface point (0 without a surface)
  std::vector<LightFieldStore::VoxelCoord>
      voxel;  // the surface voxel, or the voxel of the triangle's sheet ({0, 0, 0} without one)
};

struct QueryTimes {
  double marching_s = 0;   // first surface of every ray
  double lobes_s = 0;      // Lo toward the sensor, and the sky
  double pathTable_s = 0;  // tabulating τu and L_path (direct atmosphere calls)
  double pathTerms_s = 0;  // applying (14) per ray from the table
  double skyShare_s = 0;   // tabulating and applying the sky's share above the sensors
  std::size_t rays = 0, surfaceRays = 0, skyRays = 0;
  PathTableQuality pathTable;
  SkyShareQuality skyShare;
};

// The atmosphere sees local points plus (0, 0, origin_m.z): its surface altitude is that of
// world z = 0, and horizontal offsets do not matter to a horizontally uniform atmosphere
// (its spherical Earth is then tangent at the store's origin rather than at world 0).
QueryTimes computeAtSensorRadiance(const SensorQuery& query, const RaySet& rays, bool keepParts, RayRadiance& out);

// The memory a query holds per ray: L_sensor (and Lo, τu, L_path with keepParts) per
// channel, what the ray saw, its distance, voxel and voxel index, and the image built from it.
double queryBytesPerRay(std::size_t channels, bool keepParts);

}  // namespace plenoscene
