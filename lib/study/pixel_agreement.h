// A store's answer against the scene, pixel by pixel: along every ray of a ray set, the
// facet the Embree ray tracer finds on the scene's own mesh and its L_o (13) toward the
// ray (OutgoingRadiance, what facets.ply holds), against the Lo the query gave (a query at
// the surface, with keepParts). A pixel counts when the store or the mesh sees a front
// surface there; it is within a bound when both do and every channel is within it.
#pragma once

#include "query/at_sensor_radiance.h"
#include "radiance/outgoing_radiance.h"
#include "trace/ray_tracer.h"

#include <vector>

namespace plenoscene {

struct PixelAgreement {
  static constexpr double kNoSurface = -1;   // in `map`: neither sees a front surface
  static constexpr double kUnmatched = 1e9;  // only one of them does

  std::size_t pixels = 0, within1 = 0, within5 = 0;  // within 1 % and 5 %
  std::vector<double> worst;  // per pixel counted: the largest relative difference over the channels, or kUnmatched
  std::vector<double> map;    // per ray: the same, or kNoSurface

  double shareWithin1() const { return pixels ? double(within1) / double(pixels) : 0; }
  double shareWithin5() const { return pixels ? double(within5) / double(pixels) : 0; }
  double quantile(double q) const;  // of `worst`; 0 without pixels
};

// `out` from computeAtSensorRadiance with keepParts over every channel of the scene.
PixelAgreement agreementWithMesh(const Scene& scene, const RayTracer& tracer, const OutgoingRadiance& radiance,
                                 const RaySet& rays, const RayRadiance& out);

}  // namespace plenoscene
