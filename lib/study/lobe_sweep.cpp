#include "study/lobe_sweep.h"

#include "core/progress.h"
#include "study/voxel_size_sweep.h"

#include <fmt/format.h>

namespace plenoscene {

LobeSweep runLobeSweep(const StudyContext& context, const QuerySamples& queries) {
  LobeSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = context.scene.grid.label(context.channel);
  sweep.voxelSize_m = sceneVoxelSize(context.scene);
  sweep.querySamples = queries.samples.size();
  std::vector<std::pair<std::string, int>> settings;
  for (int order : context.options.quick ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}) {
    settings.emplace_back("sh", order);
  }
  for (int nside : context.options.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4}) {
    settings.emplace_back("healpix", nside);
  }
  Progress progress("study: lobes", settings.size(), context.options.showProgress);
  for (const auto& [name, order] : settings) {
    const std::unique_ptr<LobeBasis> basis = makeLobeBasis(name, order);
    sweep.rows.push_back({name, order, measureStore(context, *basis, sweep.voxelSize_m, queries)});
    progress.add(1);
  }
  return sweep;
}

StudySection LobeSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Lobe basis and order (light-field store)";
  SweepTables tables = storeSweepTables({"basis", "order"}, {"basis", "order"}, probes);
  for (const LobeRow& r : rows) addStoreRow(tables, {T::text(r.basis), T::number(r.order, "{:.0f}")}, r.store);
  section.csvFiles.emplace_back("lobes.csv", tables.csv);

  const auto seriesOf = [&](const std::string& basis, bool query, bool againstTime) {
    PlotSeries s{fmt::format("{} {}", basis == "sh" ? "SH degree 1.." : "HEALPix N_side 1..",
                             query ? "query vs (13)" : "lobe vs L_vox"),
                 {}};
    for (const LobeRow& r : rows) {
      if (r.basis != basis) continue;
      const double x = againstTime ? r.store.fitAndWriteSeconds() : r.store.fileBytesPerVoxel();
      s.points.emplace_back(x, query ? r.store.queryRms : r.store.lobeError.rms);
    }
    return s;
  };
  for (bool againstTime : {false, true}) {
    LogLogPlot plot{againstTime ? "lobes_time.png" : "lobes_bytes.png",
                    "Lobe basis and order, " + channelLabel,
                    againstTime ? "lobe fit + write time (s)" : "lightfield.vdb size per voxel (bytes)",
                    "RMS relative error (dimensionless)",
                    {}};
    for (const char* basis : {"sh", "healpix"}) {
      for (bool query : {false, true}) plot.series.push_back(seriesOf(basis, query, againstTime));
    }
    section.plots.push_back(plot);
  }
  section.markdown = fmt::format(
      "Voxel size {:g} m (the scene's). \"Lobe RMS error\": each checked voxel's lobe against a direct evaluation "
      "of L_vox (formula 13 on its facets) at golden-spiral directions from which the voxel can be seen, relative "
      "to the voxel's largest radiance. \"Query RMS error\": the store's radiance (LightFieldStore, read back from "
      "lightfield.vdb) at {} facet centres toward random directions from which the facet is visible, against "
      "formula (13) on the facet itself, relative to the RMS radiance; it includes the voxel's mixing of "
      "facets. Probe values: toward the probe's normal. At {}.\n\n{}",
      voxelSize_m, querySamples, channelLabel, tables.shown.markdown());
  return section;
}

}  // namespace plenoscene
