// The stages of `plenoscene simulate`, in the order of the method (docs/method.md):
//   build Embree scene  -> Tracer
//   effects planner     -> Plan                  (asked once; its filters and lists go to the stages)
//   direct              -> DirectIrradiance      (2)
//   sky                 -> SkyIrradiance         (4)-(5)
//   background          -> Background            (6)-(12), when the planner's bound asks for it
//   incident            -> IncidentIrradiance    (1), and the planner's report of every effect
//   outgoing radiance   -> OutgoingRadiance      (13), the evaluator
//   view radiance       -> ViewRadiance          (13) toward the scene's view directions
//   store lobes         -> Lobes                 lobes per voxel
//   store lobe error    -> LobeError             their reconstruction error
#pragma once

#include "simulate/stage.h"

#include <memory>
#include <vector>

namespace plenoscene {

std::vector<std::unique_ptr<const Stage>> standardStages();

}  // namespace plenoscene
