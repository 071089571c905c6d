// Sweep 2 of the study: the background (formulas 6–12), one bounce, by estimator — the
// reference matrix (the exact pair sum on scenes up to kExactReferenceFacets facets)
// against hemisphere gathering with K = 16 … 1024 rays per facet: E_bkg at the probes,
// its error, the RMS error over all facets, the gathering's stated standard error, and
// the wall time of building the matrix plus the bounce.
#pragma once

#include "study/background_comparison.h"
#include "study/study_section.h"
#include "study/sweep_rows.h"

namespace plenoscene {

struct BackgroundEstimatorRow {
  std::string estimator;
  int raysPerFacet = 0;  // K; 0 for the exact pair sum
  ProbeValues atProbes;  // E_bkg (W m-2 nm-1), error relative to the reference
  FieldError scene;      // over all facets
  std::uint64_t rays = 0;
  std::size_t entries = 0;
  double seconds = 0;  // matrix + one bounce
};

struct BackgroundEstimatorSweep {
  std::vector<Probe> probes;
  std::string channelLabel, referenceMethod;
  std::vector<double> reference;  // per probe
  std::vector<BackgroundEstimatorRow> rows;

  StudySection section() const;
};

// Probe errors are relative to the probe's reference E_bkg, or to the scene's largest
// where the probe's is 0.
BackgroundEstimatorSweep runBackgroundEstimatorSweep(const StudyContext& context, const BackgroundReference& reference,
                                                     const OneBounce& referenceBounce);

}  // namespace plenoscene
