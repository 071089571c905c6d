#include "study/voxel_size_sweep.h"

#include "core/progress.h"
#include "store/voxel_lobe_builder.h"

#include <fmt/format.h>

namespace plenoscene {

double sceneVoxelSize(const Scene& scene) {
  return scene.store.voxelSize_m > 0 ? scene.store.voxelSize_m : defaultVoxelSize(scene.facets);
}

VoxelSizeSweep runVoxelSizeSweep(const StudyContext& context, const QuerySamples& queries) {
  const Scene& scene = context.scene;
  VoxelSizeSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = scene.grid.label(context.channel);
  sweep.sceneVoxelSize_m = sceneVoxelSize(scene);
  sweep.querySamples = queries.samples.size();
  const std::unique_ptr<LobeBasis> basis = makeLobeBasis(scene.store.basis, scene.store.order);
  sweep.basis = fmt::format("{} {}", basis->name(), basis->order());
  const std::vector<double> factors =
      context.options.quick ? std::vector<double>{1, 2} : std::vector<double>{0.5, 1, 2, 4, 8};
  Progress progress("study: voxel size", factors.size(), context.options.showProgress);
  for (double factor : factors) {
    const double size = factor * sweep.sceneVoxelSize_m;
    sweep.rows.push_back({size, factor, measureStore(context, *basis, size, queries)});
    progress.add(1);
  }
  return sweep;
}

StudySection VoxelSizeSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Voxel size (light-field store)";
  SweepTables tables = storeSweepTables({"voxel_size_m", "factor"}, {"voxel size (m)", "of the scene's"}, probes);
  for (const VoxelSizeRow& r : rows) {
    addStoreRow(tables, {T::number(r.voxelSize_m, "{:.4g}"), T::number(r.factor, "{:g}")}, r.store);
  }
  section.csvFiles.emplace_back("voxel_size.csv", tables.csv);
  for (bool againstTime : {false, true}) {
    LogLogPlot plot{againstTime ? "voxel_size_time.png" : "voxel_size_bytes.png",
                    "Voxel size (" + basis + "), " + channelLabel,
                    againstTime ? "lobe fit + write time (s)" : "lightfield.vdb size (bytes)",
                    "RMS relative error (dimensionless)",
                    {}};
    PlotSeries query{"query vs (13) at facet centres", {}}, lobe{"lobe vs L_vox", {}};
    for (const VoxelSizeRow& r : rows) {
      const double x = againstTime ? r.store.fitAndWriteSeconds() : r.store.fileBytes;
      query.points.emplace_back(x, r.store.queryRms);
      lobe.points.emplace_back(x, r.store.lobeError.rms);
    }
    plot.series = {query, lobe};
    section.plots.push_back(plot);
  }
  section.markdown = fmt::format(
      "Basis {} (the scene's); the scene's voxel size is {:g} m. The store's radiance at {} facet centres toward "
      "random visible directions against formula (13) on the facet (errors as in the lobe sweep), against the "
      "size of lightfield.vdb. At {}.\n\n{}",
      basis, sceneVoxelSize_m, querySamples, channelLabel, tables.shown.markdown());
  return section;
}

}  // namespace plenoscene
