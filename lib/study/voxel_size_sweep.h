// Sweep 6 of the study: the store's voxel size (½, 1, 2, 4 times the scene's), with the
// scene's basis: the store's answer at facet centres toward visible directions against
// formula (13), against the size of lightfield.vdb, with the time to fit and write.
#pragma once

#include "study/store_measurement.h"
#include "study/study_section.h"

namespace plenoscene {

struct VoxelSizeRow {
  double voxelSize_m = 0;
  double factor = 1;  // of the scene's voxel size
  StoreMeasurement store;
};

struct VoxelSizeSweep {
  std::vector<Probe> probes;
  std::string channelLabel, basis;
  double sceneVoxelSize_m = 0;
  std::size_t querySamples = 0;
  std::vector<VoxelSizeRow> rows;

  StudySection section() const;
};

VoxelSizeSweep runVoxelSizeSweep(const StudyContext& context, const QuerySamples& queries);

// The voxel size the scene asks for (output.store.voxel_size_m, or the default).
double sceneVoxelSize(const Scene& scene);

}  // namespace plenoscene
