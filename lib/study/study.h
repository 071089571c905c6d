// `plenoscene study`: what each accuracy setting costs in time and buys in error, on one
// scene. Runs the sweeps of lib/study (sky quadrature, tolerance, background estimator, bounces,
// sky via background, lobe basis, voxel size), or those StudyOptions::sweeps names, each
// against a converged reference computed in the same run, and writes into the output folder one CSV per table, PNG
// plots (error against cost, log–log) and study.md, a markdown report that shows them all.
#pragma once

#include "study/background_estimator_sweep.h"
#include "study/bounce_sweep.h"
#include "study/lobe_sweep.h"
#include "study/sheet_sweep.h"
#include "study/sky_quadrature_sweep.h"
#include "study/sky_via_background_sweep.h"
#include "study/tolerance_sweep.h"
#include "study/voxel_size_sweep.h"

#include <memory>
#include <string>
#include <vector>

namespace plenoscene {

// A scene made ready for the sweeps: read, its Embree scene built, probes chosen, and its
// own irradiance and outgoing radiance computed. Benchmarks run single sweeps on one.
class StudySession {
 public:
  // `scratchDirectory`: where the store sweeps write their temporary files.
  StudySession(const std::string& scenePath, const StudyOptions& options, const std::string& scratchDirectory);
  ~StudySession();
  const StudyContext& context() const { return *context_; }

 private:
  Scene scene_;
  std::unique_ptr<RayTracer> tracer_;
  std::unique_ptr<IrradianceResult> baseline_;
  std::unique_ptr<OutgoingRadiance> radiance_;
  std::unique_ptr<StudyContext> context_;
};

struct StudyResult {
  std::vector<Probe> probes;
  SkyQuadratureSweep sky;
  ToleranceSweep tolerance;
  BackgroundEstimatorSweep background;
  BounceSweep bounces;
  SkyViaBackgroundSweep skyViaBackground;
  LobeSweep lobes;
  VoxelSizeSweep voxelSize;
  SheetSweep sheets;
  std::vector<std::string> files;  // written, relative to the output folder
  double seconds = 0;
};

// Throws InputError for a bad scene; every file is written atomically.
StudyResult runStudy(const std::string& scenePath, const std::string& outputDirectory, const StudyOptions& options);

}  // namespace plenoscene
