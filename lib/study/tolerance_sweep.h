// The study's sweep of accuracy.tolerance (docs/accuracy.md, "One tolerance"): the sky
// stage as `simulate` runs it (the pipeline's planner, direct and sky stages, on every
// facet) under error control at each tolerance, and by fixed rules for comparison. Each
// facet's true error is measured against a reference run of error control at a fifth of
// the finest tolerance (its own estimate is reported with it), in the measure of the
// tolerance: |E_sky − E_sky,ref| relative to max(E_dir + E_sky,ref, 5 % of an open
// horizontal facet's E_in), the largest over channels.
#pragma once

#include "study/study_context.h"
#include "study/study_section.h"

#include <string>
#include <vector>

namespace plenoscene {

struct ToleranceSweepRow {
  std::string series;           // "error control" or the fixed rule's name
  std::string setting;          // e.g. "tolerance 0.002", "180 directions"
  double tolerance = 0;         // accuracy.tolerance (error control), 0 for a fixed rule
  double skyShare = 0;          // the sky's share of it: what each facet's estimate must meet
  double estimatedRms = 0;      // error control's own estimates (E_sky_err): RMS over the facets
  double estimatedLargest = 0;  // and largest
  double trueRms = 0, trueLargest = 0;
  double honestShare = 0;      // share of facets whose true error is at most their estimate
  double shareAboveShare = 0;  // share of facets whose true error exceeds the sky's share
  double meanRaysPerFacet = 0;
  double seconds = 0;  // the sky stage on every facet
};

struct ToleranceSweep {
  std::string channels;  // the channels the errors are the largest over
  std::string referenceMethod;
  double referenceEstimatedRms = 0, referenceSeconds = 0;
  std::vector<ToleranceSweepRow> rows;

  StudySection section() const;
};

ToleranceSweep runToleranceSweep(const StudyContext& context);

}  // namespace plenoscene
