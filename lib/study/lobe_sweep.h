// Sweep 5 of the study: the store's lobe basis and order — real spherical harmonics of
// degree 1 … 8 and HEALPix directions of N_side 1, 2, 4 — at the scene's voxel size:
// the lobes' reconstruction error against L_vox (store/lobe_error.h), the store's
// answer at facet centres against formula (13), and bytes per voxel (the values kept,
// and the lightfield.vdb file), with the time to fit and write.
#pragma once

#include "study/store_measurement.h"
#include "study/study_section.h"

namespace plenoscene {

struct LobeRow {
  std::string basis;
  int order = 0;
  StoreMeasurement store;
};

struct LobeSweep {
  std::vector<Probe> probes;
  std::string channelLabel;
  double voxelSize_m = 0;
  std::size_t querySamples = 0;
  std::vector<LobeRow> rows;

  StudySection section() const;
};

LobeSweep runLobeSweep(const StudyContext& context, const QuerySamples& queries);

}  // namespace plenoscene
