// What a light-field store costs and how well it answers, for the store sweeps of the
// study: lobes built for one basis and voxel size, written to lightfield.vdb and opened
// again through LightFieldStore, then queried at facet centres toward random directions
// from which each facet is visible (its upper hemisphere, the ray toward the viewer
// unblocked), against a direct evaluation of formula (13) on the facet itself.
#pragma once

#include "lightfield/lobe_basis.h"
#include "store/lobe_error.h"
#include "study/study_context.h"
#include "study/sweep_rows.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct QuerySample {
  std::size_t facet = 0;
  Vec3d toViewer;     // unit, world
  double direct = 0;  // Lo (13) at the context's channel, W m-2 sr-1 nm-1
};

struct QuerySamples {
  std::vector<QuerySample> samples;
  std::vector<QuerySample> probes;  // per probe: toward the facet's normal
};

// `facets` random valid facets (fixed seed), `perFacet` visible directions each.
QuerySamples sampleQueries(const StudyContext& context, std::size_t facets, std::size_t perFacet);

struct StoreMeasurement {
  std::size_t voxels = 0;
  std::size_t coefficients = 0;
  double valueBytesPerVoxel = 0;  // floats kept per voxel: (channels + 1) lobes + the facet area
  double fileBytes = 0;
  double buildSeconds = 0, writeSeconds = 0;
  double queryRms = 0;                         // RMS(store − direct) / RMS(direct) over the samples
  double query95 = 0;                          // 95th percentile of |store − direct| / RMS(direct)
  std::size_t queryMisses = 0;                 // samples the store had no answer for (counted as 0)
  std::vector<double> probeValue, probeError;  // store's L toward each probe's normal, relative error
  LobeError lobeError;                         // the lobes against L_vox (store/lobe_error.h)

  double fileBytesPerVoxel() const { return fileBytes / double(std::max<std::size_t>(1, voxels)); }
  double fitAndWriteSeconds() const { return buildSeconds + writeSeconds; }
};

StoreMeasurement measureStore(const StudyContext& context, const LobeBasis& basis, double voxelSize_m,
                              const QuerySamples& queries);

// The tables of a store sweep: the setting's own columns, then the measurement's, every
// figure in the CSV file and fewer in markdown.
SweepTables storeSweepTables(std::vector<std::string> csvSetting, std::vector<std::string> shownSetting,
                             const std::vector<Probe>& probes);
// A row of them: the setting's cells (the same in both tables), then the measurement's.
void addStoreRow(SweepTables& tables, const std::vector<StudyTable::Cell>& setting, const StoreMeasurement& m);

}  // namespace plenoscene
