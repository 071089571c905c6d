#include "study/store_measurement.h"

#include "core/local_frame.h"
#include "core/units.h"
#include "core/wall_clock.h"
#include "lightfield/lightfield_file.h"
#include "lightfield/lightfield_store.h"
#include "store/store_description.h"
#include "store/voxel_lobe_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

namespace plenoscene {
namespace {

double directRadiance(const StudyContext& context, std::size_t f, const Vec3d& toViewer) {
  std::vector<float> L(context.scene.grid.size());
  context.radiance.toward(f, {toViewer}, L.data());  // (13)
  return L[context.channel];
}

// `cells` followed by every figure of the measurement (the CSV row).
std::vector<StudyTable::Cell> withCsvCells(std::vector<StudyTable::Cell> cells, const StoreMeasurement& m) {
  using T = StudyTable;
  cells.insert(cells.end(), {T::number(double(m.voxels)), T::number(double(m.coefficients)),
                             T::number(m.valueBytesPerVoxel), T::number(m.fileBytes), T::number(m.fileBytesPerVoxel()),
                             T::number(m.lobeError.rms), T::number(m.lobeError.largest), T::number(m.queryRms),
                             T::number(m.query95), T::number(double(m.queryMisses))});
  for (std::size_t i = 0; i < m.probeValue.size(); ++i) {
    cells.insert(cells.end(), {T::number(m.probeValue[i]), T::number(m.probeError[i])});
  }
  cells.insert(cells.end(), {T::number(m.buildSeconds), T::number(m.writeSeconds)});
  return cells;
}

// `cells` followed by the measurement's columns in markdown.
std::vector<StudyTable::Cell> withShownCells(std::vector<StudyTable::Cell> cells, const StoreMeasurement& m) {
  using T = StudyTable;
  cells.insert(cells.end(),
               {T::number(double(m.voxels), "{:.0f}"), T::number(double(m.coefficients), "{:.0f}"),
                T::text(fmt::format("{:.0f}, {:.0f}", m.valueBytesPerVoxel, m.fileBytesPerVoxel())),
                T::number(m.fileBytes / 1e6, "{:.2f}"),
                T::text(fmt::format("{:.2f} % ({:.0f} %)", 100 * m.lobeError.rms, 100 * m.lobeError.largest)),
                T::text(fmt::format("{:.2f} % ({:.1f} %)", 100 * m.queryRms, 100 * m.query95)),
                T::number(double(m.queryMisses), "{:.0f}")});
  for (std::size_t i = 0; i < m.probeValue.size(); ++i) {
    cells.push_back(T::text(fmt::format("{:.4g} ({:+.1e})", m.probeValue[i], m.probeError[i])));
  }
  cells.push_back(T::number(m.fitAndWriteSeconds(), "{:.2f}"));
  return cells;
}

}  // namespace

QuerySamples sampleQueries(const StudyContext& context, std::size_t facets, std::size_t perFacet) {
  const FacetTable& table = context.scene.facets;
  std::vector<std::size_t> valid;
  for (std::size_t f = 0; f < table.size(); ++f) {
    if (table.valid[f]) valid.push_back(f);
  }
  QuerySamples q;
  std::mt19937_64 random(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, valid.size() - 1);
  for (std::size_t i = 0; i < facets; ++i) {
    const std::size_t f = valid[pick(random)];
    const LocalFrame frame = LocalFrame::fromNormal(toDouble(table.normal[f]));
    // Uniform directions of the upper hemisphere; a few tries for one that is not blocked.
    for (std::size_t found = 0, tries = 0; found < perFacet && tries < 8 * perFacet; ++tries) {
      const double z = unit(random), phi = 2 * kPi * unit(random), r = std::sqrt(std::max(0.0, 1 - z * z));
      const Vec3d d = frame.worldFromLocal(Vec3d(r * std::cos(phi), r * std::sin(phi), z));
      const Vec3f df(float(d.x), float(d.y), float(d.z));
      std::uint8_t blocked = 0;
      context.tracer.occludedFromPoint(rayOriginAbove(table, f), &df, 1, std::numeric_limits<float>::infinity(),
                                       &blocked);
      if (blocked) continue;
      q.samples.push_back({f, d, directRadiance(context, f, d)});
      ++found;
    }
  }
  for (const Probe& p : context.probes) {
    const Vec3d n = toDouble(table.normal[p.facet]);
    q.probes.push_back({p.facet, n, directRadiance(context, p.facet, n)});
  }
  return q;
}

StoreMeasurement measureStore(const StudyContext& context, const LobeBasis& basis, double voxelSize_m,
                              const QuerySamples& queries) {
  const Scene& scene = context.scene;
  StoreMeasurement m;
  auto start = std::chrono::steady_clock::now();
  const VoxelLobes lobes = buildVoxelLobes(scene, context.radiance, basis, voxelSize_m);
  m.buildSeconds = secondsSince(start);
  m.voxels = lobes.voxels.size();
  m.coefficients = basis.size();
  m.valueBytesPerVoxel = double((lobes.channels + 1) * basis.size() + 1) * sizeof(float);

  const StoreDescription d =
      storeDescriptionOf(scene, basis,
                         {{"scene", scene.file}, {"written_by", "plenoscene study"}, {"voxel_size_m", voxelSize_m}});
  const std::string path = (std::filesystem::path(context.scratchDirectory) /
                            fmt::format("{}{}_{:g}m.vdb", basis.name(), basis.order(), voxelSize_m))
                               .string();
  start = std::chrono::steady_clock::now();
  writeLightField(path, lobes, d);
  m.writeSeconds = secondsSince(start);
  m.fileBytes = double(std::filesystem::file_size(path));

  {
    const LightFieldStore store = LightFieldStore::open(path);
    const LightFieldStore::Accessor accessor = store.accessor();
    const auto query = [&](const QuerySample& s) {
      return accessor.radiance(toDouble(scene.facets.centroid_m[s.facet]), s.toViewer, context.channel);
    };
    double squares = 0, directSquares = 0;
    std::vector<double> deviations;
    for (const QuerySample& s : queries.samples) {
      const std::optional<double> L = query(s);
      if (!L) ++m.queryMisses;
      const double e = L.value_or(0.0) - s.direct;
      squares += e * e;
      directSquares += s.direct * s.direct;
      deviations.push_back(std::abs(e));
    }
    const double rmsDirect = std::sqrt(directSquares / std::max<std::size_t>(1, queries.samples.size()));
    if (rmsDirect > 0) {
      m.queryRms = std::sqrt(squares / queries.samples.size()) / rmsDirect;
      std::sort(deviations.begin(), deviations.end());
      m.query95 = deviations[std::min(deviations.size() - 1, deviations.size() * 95 / 100)] / rmsDirect;
    }
    for (const QuerySample& s : queries.probes) {
      const double L = query(s).value_or(0.0);
      m.probeValue.push_back(L);
      m.probeError.push_back(errorAgainstReference(L, s.direct, rmsDirect));
    }
  }
  std::filesystem::remove(path);
  const bool quick = context.options.quick;
  const std::size_t checked = quick ? 200 : 800;
  m.lobeError = measureLobeError(scene, context.radiance, basis, lobes, std::max<std::size_t>(1, m.voxels / checked),
                                 quick ? 64 : 128);
  return m;
}

SweepTables storeSweepTables(std::vector<std::string> csvSetting, std::vector<std::string> shownSetting,
                             const std::vector<Probe>& probes) {
  csvSetting.insert(csvSetting.end(),
                    {"active_voxels", "coefficients", "value_bytes_per_voxel", "file_bytes", "file_bytes_per_voxel",
                     "lobe_rms_error", "lobe_largest_error", "query_rms_error", "query_p95_error", "query_misses"});
  shownSetting.insert(shownSetting.end(), {"voxels", "coefficients", "bytes per voxel: values, file", "file (MB)",
                                           "lobe RMS error (largest)", "query RMS error (95 %)", "misses"});
  return {csvHeadersPerProbe(std::move(csvSetting), probes, {"_L_W_m-2_sr-1_nm-1", "_relative_error"},
                             {"build_seconds", "write_seconds"}),
          shownHeadersPerProbe(std::move(shownSetting), probes, "L ", " (error)", {"fit + write (s)"})};
}

void addStoreRow(SweepTables& tables, const std::vector<StudyTable::Cell>& setting, const StoreMeasurement& m) {
  tables.addRow(withCsvCells(setting, m), withShownCells(setting, m));
}

}  // namespace plenoscene
