// Sweep 3 of the study: the number of background bounces, through one matrix (the
// scene's own estimator), sun and sky parts propagated: E_bkg at the probes after b bounces against the bounces
// run to convergence (until a bounce adds less than 1e-9 of any facet's E_in), the
// largest share of bounce b in any facet's E_in (what the auto mode tests against its
// tolerance), and the wall time of the bounces.
#pragma once

#include "study/background_comparison.h"
#include "study/study_section.h"
#include "study/sweep_rows.h"

namespace plenoscene {

struct BounceRow {
  int bounces = 0;
  ProbeValues atProbes;        // E_bkg after `bounces`, relative to the converged one
  double largestMissing = 0;   // max over facets of (converged − this) E_bkg / converged E_in
  double lastBounceShare = 0;  // max over facets of this bounce / E_in so far
  bool autoStopsHere = false;  // the scene's tolerance would stop the auto mode after this bounce
  double seconds = 0;          // bounces 1..b
};

struct BounceSweep {
  std::vector<Probe> probes;
  std::string channelLabel, referenceMethod;
  double tolerance = 0;
  int convergedBounces = 0;
  std::vector<double> converged;  // per probe
  std::vector<BounceRow> rows;

  StudySection section() const;
};

BounceSweep runBounceSweep(const StudyContext& context, const BackgroundReference& matrix);

}  // namespace plenoscene
