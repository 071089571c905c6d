// What every sweep of an accuracy study shares, read-only: the scene and its Embree scene,
// the probe facets, the channel errors are reported at, the options, and the scene's own
// irradiance (its settings) and outgoing radiance, on which the background and store
// sweeps build.
#pragma once

#include "radiance/outgoing_radiance.h"
#include "scene/scene.h"
#include "simulate/simulation.h"
#include "study/probes.h"
#include "trace/ray_tracer.h"

#include <algorithm>
#include <string>
#include <vector>

namespace plenoscene {

// The sweeps of a study, by the names `plenoscene study --sweeps` takes.
inline const std::vector<std::string> kStudySweeps{"sky",   "tolerance",  "background", "bounces", "sky_via_background",
                                                   "lobes", "voxel_size", "sheets"};

struct StudyOptions {
  bool quick = false;  // fewer and smaller settings: for tests
  bool showProgress = true;
  std::vector<std::string> sweeps;  // names from kStudySweeps; empty: every sweep

  bool runs(const std::string& sweep) const {
    return sweeps.empty() || std::find(sweeps.begin(), sweeps.end(), sweep) != sweeps.end();
  }
};

struct StudyContext {
  const Scene& scene;
  const RayTracer& tracer;
  std::vector<Probe> probes;
  std::size_t channel = 0;  // errors and probe values at this channel: the grid's middle one
  StudyOptions options;
  const IrradianceResult& baseline;  // formulas (1)–(12) with the scene's settings
  const OutgoingRadiance& radiance;  // formula (13) from the baseline
  std::string scratchDirectory;      // temporary store files
};

}  // namespace plenoscene
