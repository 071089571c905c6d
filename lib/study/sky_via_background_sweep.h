// Sweep 4 of the study: sky via background on and off (the sky part of formula 6), one
// bounce as in the paper, through the reference matrix and through the scene's own
// gathering (timed on and off; the reference's "off" is the sun part of its "on" bounce): the sky part's share of E_bkg
// at the probes and per material (the paper: at most 9 % on the sphere), what leaving it out costs (the error of "off"
// against "on"), and the time: of the bounce, and of the stage with the matrix (the paper: 70 times the sun-only
// background, tracing the sky again from each background facet).
#pragma once

#include "study/background_comparison.h"
#include "study/study_section.h"

namespace plenoscene {

struct SkyViaBackgroundRow {
  std::string estimator;
  bool skyViaBackground = false;
  std::vector<double> value, skyShare, error;    // per probe: E_bkg, E_bkg_sky / E_bkg, relative to "on"
  double bounceSeconds = -1, stageSeconds = -1;  // -1: not timed
};

struct MaterialShare {
  std::string estimator, material;
  double skyShare = 0;  // area-weighted Σ s·E_bkg_sky / Σ s·E_bkg over the material's facets
};

struct SkyViaBackgroundSweep {
  std::vector<Probe> probes;
  std::string channelLabel;
  std::vector<SkyViaBackgroundRow> rows;  // pairs: on, off
  std::vector<MaterialShare> materials;

  StudySection section() const;
};

SkyViaBackgroundSweep runSkyViaBackgroundSweep(const StudyContext& context, const BackgroundReference& reference,
                                               const OneBounce& referenceBounce,
                                               const BackgroundReference& sceneGathering);

}  // namespace plenoscene
