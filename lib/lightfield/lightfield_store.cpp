#include "lightfield/lightfield_store.h"

#include "core/error.h"
#include "io/csv_table.h"
#include "lightfield/grid_file_reader.h"
#include "lightfield/sheet_grids.h"

#include <fmt/format.h>
#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <filesystem>
#include <algorithm>

namespace plenoscene {

// The packed layout: voxel (i, j, k) → its index into lobes_, over the store's topology.
struct LightFieldStore::Index {
  openvdb::Int32Grid::Ptr grid;
};

struct LightFieldStore::Accessor::Impl {
  const LightFieldStore* store;
  openvdb::Int32Grid::ConstAccessor index;
  mutable LobeForm form;
  mutable std::vector<double> radianceWeight;
};

namespace {

template <class T>
T metaValue(const openvdb::MetaMap& meta, const std::string& key, const std::string& path) {
  const auto value = meta.getMetadata<openvdb::TypedMetadata<T>>(key);
  if (!value) throw InputError(fmt::format("{}: metadata '{}' is missing or of the wrong type", path, key));
  return value->value();
}

// A comma-separated list of numbers in the metadata.
std::vector<double> numbersOf(const openvdb::MetaMap& meta, const std::string& key, const std::string& path) {
  return parseCsvNumbers(metaValue<std::string>(meta, key, path), fmt::format("{}: metadata '{}'", path, key));
}

openvdb::Coord coordOf(const LightFieldStore::VoxelCoord& v) { return openvdb::Coord(v[0], v[1], v[2]); }

std::string summaryUnit(const openvdb::GridBase& g) {
  const auto unit = g.getMetadata<openvdb::StringMetadata>("unit");
  return unit ? unit->value() : "";
}

// The voxels of surface_area, in leaf order, numbered into `index` (same topology).
std::vector<const openvdb::Int32Tree::LeafNodeType*> numberVoxels(const openvdb::FloatGrid& surface,
                                                                   openvdb::Int32Grid& index, VoxelLobes& lobes) {
  index.setTree(std::make_shared<openvdb::Int32Tree>(surface.tree(), -1, openvdb::TopologyCopy()));
  std::vector<const openvdb::Int32Tree::LeafNodeType*> leaves;
  std::int32_t next = 0;
  for (auto leaf = index.tree().beginLeaf(); leaf; ++leaf) {
    leaves.push_back(&*leaf);
    for (auto v = leaf->beginValueOn(); v; ++v) {
      v.setValue(next++);
      const openvdb::Coord ijk = v.getCoord();
      lobes.voxels.push_back({ijk.x(), ijk.y(), ijk.z()});
    }
  }
  return leaves;
}

// Grid `name`'s value of every voxel into target[v · stride + offset], leaf by leaf (a grid
// whose topology differs reads OpenVDB's background where it lacks a voxel). InputError
// naming the grid and voxel for a non-finite value (every query multiplies them), or a
// negative one where `nonNegative`.
void gather(const openvdb::FloatGrid& grid, const std::vector<const openvdb::Int32Tree::LeafNodeType*>& leaves,
            float* target, std::size_t stride, std::size_t offset, bool nonNegative, const std::string& path) {
  const auto access = grid.getConstAccessor();
  for (const auto* leaf : leaves) {
    const auto* source = access.probeConstLeaf(leaf->origin());
    for (auto v = leaf->cbeginValueOn(); v; ++v) {
      const float value = source ? source->getValue(v.pos()) : grid.background();
      if (!std::isfinite(value) || (nonNegative && value < 0)) {
        const openvdb::Coord ijk = v.getCoord();
        throw InputError(fmt::format("{}: grid '{}' holds {} at voxel ({}, {}, {}); expected a finite value{}", path,
                                     grid.getName(), value, ijk.x(), ijk.y(), ijk.z(), nonNegative ? " >= 0" : ""));
      }
      target[static_cast<std::size_t>(*v) * stride + offset] = value;
    }
  }
}

// Metadata a query computes with: finite, in range, and in agreement with the grids.
void requireConsistentMetadata(const StoreDescription& d, double voxelSize_m, const openvdb::FloatGrid& surface,
                               const std::string& path) {
  const auto bad = [&](const std::string& key, const std::string& expected, const std::string& got) {
    throw InputError(fmt::format("{}: metadata '{}' is {}; expected {}", path, key, got, expected));
  };
  const double transform = surface.voxelSize().x();
  if (!(std::isfinite(voxelSize_m) && voxelSize_m > 0))
    bad("voxel_size_m", "a voxel edge > 0 m", fmt::format("{:g}", voxelSize_m));
  if (std::abs(transform - voxelSize_m) > 1e-9 * voxelSize_m) {
    bad("voxel_size_m", fmt::format("the voxel size of the grids' transform, {:g} m", transform),
        fmt::format("{:g} m", voxelSize_m));
  }
  const Vec3d& o = d.origin_m;
  if (!(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z)))
    bad("origin_m", "finite coordinates", "not finite");
  if (!(std::isfinite(d.sunZenith_deg) && std::isfinite(d.sunAzimuth_deg))) {
    bad("sun_zenith_deg, sun_azimuth_deg", "finite angles", "not finite");
  }
  if (surface.activeVoxelCount() == 0) {
    throw InputError(path + ": the store holds no surface voxel (grid 'surface_area' is empty)");
  }
}

// As many radiance grids as the wavelengths (or the basis spectra) and coefficients make.
void requireRadianceGridCount(const StoreDescription& d, std::size_t fileChannels, std::size_t radianceGrids,
                              std::size_t coefficients, const std::string& path) {
  const auto bad = [&](const std::string& key, const std::string& expected, const std::string& got) {
    throw InputError(fmt::format("{}: metadata '{}' is {}; expected {}", path, key, got, expected));
  };
  const std::size_t rank = d.spectral.rank;
  if (rank == 0 && radianceGrids != fileChannels * coefficients) {
    bad("wavelengths_nm",
        fmt::format("{} wavelengths, one per {} radiance grids L_<λ>_*", radianceGrids / coefficients, coefficients),
        fmt::format("{} wavelengths", fileChannels));
  }
  if (rank > 0 && radianceGrids != rank * coefficients) {
    bad("spectral_rank", fmt::format("{}, one per {} radiance grids L_b<r>_*", radianceGrids / coefficients, coefficients),
        fmt::format("{}", rank));
  }
}

// Format 4: the spectral basis the radiance lobes are kept in (rank 0: lobes per channel).
void readSpectralBasis(const openvdb::MetaMap& meta, StoreDescription& d, std::size_t channels,
                       const std::string& path) {
  const int rank = metaValue<int>(meta, "spectral_rank", path);
  if (rank < 0 || static_cast<std::size_t>(rank) > channels) {
    throw InputError(fmt::format("{}: metadata 'spectral_rank' is {}; expected 0 … {} (the channel count)", path, rank,
                                 channels));
  }
  d.spectral.channels = channels;
  d.spectral.rank = static_cast<std::size_t>(rank);
  if (rank == 0) return;
  for (double b : numbersOf(meta, "spectral_basis", path)) {
    if (!(std::abs(b) <= 1.001)) {  // rows of an orthonormal basis: |B_rc| ≤ 1
      throw InputError(fmt::format("{}: metadata 'spectral_basis' holds {}; expected values of orthonormal spectra, "
                                   "within [-1, 1]",
                                   path, b));
    }
    d.spectral.spectra.push_back(static_cast<float>(b));
  }
  if (d.spectral.spectra.size() != d.spectral.rank * channels) {
    throw InputError(fmt::format("{}: metadata 'spectral_basis' holds {} values; expected spectral_rank × wavelengths "
                                 "= {}",
                                 path, d.spectral.spectra.size(), d.spectral.rank * channels));
  }
  d.spectralTolerance = metaValue<double>(meta, "spectral_tolerance", path);
  d.spectralErrorVoxels.largest = metaValue<double>(meta, "spectral_error_voxels_largest", path);
  d.spectralErrorVoxels.rms = metaValue<double>(meta, "spectral_error_voxels_rms", path);
  if (meta.getMetadata<openvdb::DoubleMetadata>("spectral_error_sheets_largest")) {
    d.spectralErrorSheets.largest = metaValue<double>(meta, "spectral_error_sheets_largest", path);
    d.spectralErrorSheets.rms = metaValue<double>(meta, "spectral_error_sheets_rms", path);
  }
}

// The channel of a stored wavelength (nm, within 1e-6), or an InputError, after `prefix`,
// that lists the stored ones.
std::size_t channelIn(const SpectralGrid& grid, double wavelength_nm, const std::string& prefix) {
  if (const auto c = grid.find(wavelength_nm)) return *c;
  std::string stored;
  for (std::size_t c = 0; c < grid.size(); ++c) stored += (c ? ", " : "") + fmt::format("{:g}", grid[c].centre_nm);
  throw InputError(fmt::format("{}wavelength {:g} nm is not in the store (it holds {} nm)", prefix, wavelength_nm,
                               stored));
}

// The file channels to read, in increasing order (all without a selection); InputError
// listing the stored wavelengths for one the store does not hold.
std::vector<std::size_t> keptChannels(const SpectralGrid& grid, const std::vector<double>& wanted_nm,
                                      const std::string& path) {
  std::vector<std::size_t> kept;
  if (wanted_nm.empty()) {
    for (std::size_t c = 0; c < grid.size(); ++c) kept.push_back(c);
    return kept;
  }
  for (double w : wanted_nm) kept.push_back(channelIn(grid, w, path + ": "));
  std::sort(kept.begin(), kept.end());  // a store's wavelengths increase
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

SpectralGrid subsetOf(const SpectralGrid& grid, const std::vector<std::size_t>& kept) {
  std::vector<SpectralChannel> channels;
  for (std::size_t c : kept) channels.push_back(grid[c]);
  return SpectralGrid(channels);
}

// The file metadata that describes the store (docs/store-format.md).
void readDescription(const openvdb::MetaMap& meta, int version, StoreDescription& d, const std::string& path) {
  const std::vector<double> wavelengths = numbersOf(meta, "wavelengths_nm", path);
  const std::vector<double> fwhm = numbersOf(meta, "fwhm_nm", path);
  std::vector<SpectralChannel> channels;
  for (std::size_t c = 0; c < wavelengths.size(); ++c)
    channels.push_back({wavelengths[c], c < fwhm.size() ? fwhm[c] : 0});
  try {
    d.grid = SpectralGrid(channels);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: metadata 'wavelengths_nm': {}", path, e.what()));
  }
  d.basis = metaValue<std::string>(meta, "basis", path);
  d.order = metaValue<int>(meta, "order", path);
  const openvdb::Vec3d o = metaValue<openvdb::Vec3d>(meta, "origin_m", path);
  d.origin_m = Vec3d(o.x(), o.y(), o.z());
  d.crs = metaValue<std::string>(meta, "crs", path);
  d.sunZenith_deg = metaValue<double>(meta, "sun_zenith_deg", path);
  d.sunAzimuth_deg = metaValue<double>(meta, "sun_azimuth_deg", path);
  d.atmosphere = metaValue<std::string>(meta, "atmosphere", path);
  if (version >= 2) d.atmosphereModel = nlohmann::json::parse(metaValue<std::string>(meta, "atmosphere_model", path));
  d.settings = nlohmann::json::parse(metaValue<std::string>(meta, "settings", path));
  if (version >= 4) readSpectralBasis(meta, d, d.grid.size(), path);
}

openvdb::points::PointDataGrid::Ptr pointGrid(const GridFileReader& reader, const std::string& name,
                                              const std::string& path) {
  auto g = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(reader.read(name));
  if (!g) throw InputError(path + ": grid '" + name + "' is not a point data grid");
  return g;
}

// Format 3 on: the surface sheets with the kept channels, and what their formula (13) needs
// into `d` (whose grid is still the file's).
SurfaceSheets readSheets(const GridFileReader& reader, StoreDescription& d, const std::vector<std::size_t>& kept,
                         const std::string& path) {
  const openvdb::MetaMap& meta = reader.metadata();
  d.materialsModel = nlohmann::json::parse(metaValue<std::string>(meta, "materials_model", path));
  const std::vector<double> beam = numbersOf(meta, "sun_beam_irradiance", path);
  if (beam.size() != d.grid.size()) {
    throw InputError(fmt::format("{}: metadata 'sun_beam_irradiance' holds {} values; expected one per wavelength ({})",
                                 path, beam.size(), d.grid.size()));
  }
  d.sunBeam.clear();
  for (std::size_t c : kept) d.sunBeam.push_back(beam[c]);
  const int order = metaValue<int>(meta, "sheet_order", path);
  if (order < 0 || order > 16) {
    throw InputError(fmt::format("{}: metadata 'sheet_order' is {}; expected an SH degree in 0 … 16", path, order));
  }
  const auto sheets = pointGrid(reader, kSheetGridName, path), triangles = pointGrid(reader, kTriangleGridName, path);
  return readSheetGrids(*sheets, *triangles, {d.grid.size(), &d.spectral, kept}, order,
                        metaValue<double>(meta, "sheet_tolerance", path), path);
}

}  // namespace

LightFieldStore::LightFieldStore() = default;
LightFieldStore::~LightFieldStore() = default;
LightFieldStore::LightFieldStore(LightFieldStore&&) noexcept = default;
LightFieldStore& LightFieldStore::operator=(LightFieldStore&&) noexcept = default;

LightFieldStore LightFieldStore::open(const std::string& path, const StoreSelection& selection) {
  const GridFileReader reader(path);  // InputError for a missing, non-VDB or truncated file
  LightFieldStore store;
  store.index_ = std::make_unique<Index>();
  try {
    const openvdb::MetaMap& meta = reader.metadata();
    if (!meta.getMetadata<openvdb::Int32Metadata>("plenoscene_format_version")) {
      std::string names;
      for (const auto& name : reader.names()) names += (names.empty() ? "" : ", ") + name;
      throw InputError(
          fmt::format("{}: an OpenVDB file, but not a plenoscene light-field store (no "
                      "plenoscene_format_version metadata; grids: {})",
                      path, names.empty() ? "none" : names));
    }
    const int version = metaValue<int>(meta, "plenoscene_format_version", path);
    store.formatVersion_ = version;
    if (const auto writer = meta.getMetadata<openvdb::StringMetadata>("plenoscene_version"))
      store.writtenBy_ = writer->value();
    if (version > kStoreFormatVersion) {
      throw InputError(fmt::format("{}: store format version {} is newer than this plenoscene reads ({})", path,
                                   version, kStoreFormatVersion));
    }
    StoreDescription& d = store.description_;
    readDescription(meta, version, d, path);
    store.fileChannels_ = d.grid.size();
    const std::vector<std::size_t> kept = keptChannels(d.grid, selection.wavelengths_nm, path);
    store.voxelSize_m_ = metaValue<double>(meta, "voxel_size_m", path);
    store.basis_ = makeLobeBasis(d.basis, d.order);
    const std::size_t N = store.basis_->size();
    if (static_cast<std::size_t>(metaValue<int>(meta, "coefficients", path)) != N) {
      throw InputError(path + ": the coefficient count does not match the basis");
    }
    const bool surfaceStored = version >= 3 && (reader.has(kSheetGridName) || reader.has(kTriangleGridName));
    store.hasVoxelLobes_ = !surfaceStored || selection.voxelLobesWithSurface;
    store.readVoxelGrids(reader, kept, path);
    if (surfaceStored) {
      store.sheets_ = std::make_unique<SurfaceSheets>(readSheets(reader, d, kept, path));
      store.grids_.push_back({kSheetGridName, "", store.sheets_->size(), true});
      store.grids_.push_back({kTriangleGridName, "m", store.sheets_->triangles.size(), true});
    }
    d.grid = subsetOf(d.grid, kept);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot read the light-field store: {}", path, e.what()));
  }
  return store;
}

// surface_area (the topology, the index and the bounds), then, if the voxel lobes are read,
// A_<k> and the radiance grids of the kept channels (or every basis weight grid, from which
// the kept channels are rebuilt), each read, gathered and released in parallel.
void LightFieldStore::readVoxelGrids(const GridFileReader& reader, const std::vector<std::size_t>& kept,
                                     const std::string& path) {
  const StoreDescription& d = description_;
  const std::size_t N = basis_->size(), K = kept.size(), R = d.spectral.rank;
  const auto floatGrid = [&](const std::string& name) {
    openvdb::FloatGrid::Ptr g = openvdb::gridPtrCast<openvdb::FloatGrid>(reader.read(name));
    if (!g) throw InputError(path + ": grid '" + name + "' is not a float grid");
    return g;
  };
  struct Wanted {
    std::string name;
    std::size_t stride, offset;  // of its values in the area lobes, the radiance lobes or the basis weights
  };
  // A_k, then L_b<r>_k (spectral basis) or L_<label>_k of the kept channels.
  std::vector<Wanted> wanted;
  for (std::size_t k = 0; k < N; ++k) wanted.push_back({fmt::format("A_{:03d}", k), N, k});
  for (std::size_t row = 0; row < (R > 0 ? R : K); ++row) {
    for (std::size_t k = 0; k < N; ++k) {
      wanted.push_back({R > 0 ? fmt::format("L_b{:02d}_{:03d}", row, k)
                              : fmt::format("L_{}_{:03d}", d.grid.label(kept[row]), k),
                        R > 0 ? R * N : K * N, row * N + k});
    }
  }
  std::size_t radianceGrids = 0;
  for (const auto& name : reader.names()) radianceGrids += name.rfind("L_", 0) == 0;
  const std::size_t expected = (R > 0 ? R : fileChannels_) * N;
  for (const Wanted& w : wanted) {
    if (reader.has(w.name)) continue;
    throw InputError(fmt::format("{}: grid '{}' is missing{}", path, w.name,
                                 radianceGrids == expected
                                     ? ""
                                     : fmt::format(" (the file holds {} radiance grids L_*; metadata 'spectral_rank' {} "
                                                   "and 'wavelengths_nm' ({} wavelengths) ask for {})",
                                                   radianceGrids, R, fileChannels_, expected)));
  }
  requireRadianceGridCount(d, fileChannels_, radianceGrids, N, path);
  const openvdb::FloatGrid::Ptr surface = floatGrid("surface_area");
  requireConsistentMetadata(d, voxelSize_m_, *surface, path);
  index_->grid = openvdb::Int32Grid::create(-1);
  lobes_.voxelSize_m = voxelSize_m_;
  lobes_.channels = K;
  lobes_.coefficients = N;
  const auto leaves = numberVoxels(*surface, *index_->grid, lobes_);
  const std::size_t V = lobes_.voxels.size();
  lobes_.surfaceArea.resize(V);
  gather(*surface, leaves, lobes_.surfaceArea.data(), 1, 0, /*nonNegative=*/true, path);
  grids_.push_back({"surface_area", summaryUnit(*surface), V});
  const openvdb::CoordBBox box = surface->evalActiveVoxelBoundingBox();
  const double h = voxelSize_m_;
  lower_m_ = Vec3d((box.min().x() - 0.5) * h, (box.min().y() - 0.5) * h, (box.min().z() - 0.5) * h);
  upper_m_ = Vec3d((box.max().x() + 0.5) * h, (box.max().y() + 0.5) * h, (box.max().z() + 0.5) * h);
  if (!hasVoxelLobes_) return;

  std::vector<float> weights(V * R * N);
  lobes_.area.resize(V * N);
  lobes_.radiance.resize(V * K * N);
  std::vector<GridSummary> summaries(wanted.size());
  tbb::parallel_for(std::size_t{0}, wanted.size(), [&](std::size_t i) {
    const Wanted& w = wanted[i];
    float* target = i < N ? lobes_.area.data() : R > 0 ? weights.data() : lobes_.radiance.data();
    const openvdb::FloatGrid::Ptr g = floatGrid(w.name);
    gather(*g, leaves, target, w.stride, w.offset, /*nonNegative=*/false, path);
    summaries[i] = {w.name, summaryUnit(*g), static_cast<std::size_t>(g->activeVoxelCount())};
  });
  grids_.insert(grids_.end(), summaries.begin(), summaries.end());
  if (R == 0) return;
  tbb::parallel_for(std::size_t{0}, V, [&](std::size_t v) {
    d.spectral.reconstruct(&weights[v * R * N], N, kept, &lobes_.radiance[v * K * N]);
  });
  const auto overflow = std::find_if(lobes_.radiance.begin(), lobes_.radiance.end(), [](float x) { return !std::isfinite(x); });
  if (overflow != lobes_.radiance.end()) {
    const auto& ijk = lobes_.voxels[static_cast<std::size_t>(overflow - lobes_.radiance.begin()) / (K * N)];
    throw InputError(fmt::format("{}: the grids L_b*_* and metadata 'spectral_basis' give a radiance of {} at voxel "
                                 "({}, {}, {}); expected a finite value",
                                 path, *overflow, ijk[0], ijk[1], ijk[2]));
  }
}

std::size_t LightFieldStore::activeVoxels() const { return lobes_.voxels.size(); }

std::vector<LightFieldStore::GridSummary> LightFieldStore::grids() const { return grids_; }

std::size_t LightFieldStore::channelOf(double wavelength_nm) const {
  return channelIn(description_.grid, wavelength_nm, "");
}

LightFieldStore::VoxelCoord LightFieldStore::voxelOf(const Vec3d& p) const {
  const double h = voxelSize_m_;
  return {static_cast<std::int32_t>(std::floor(p.x / h + 0.5)), static_cast<std::int32_t>(std::floor(p.y / h + 0.5)),
          static_cast<std::int32_t>(std::floor(p.z / h + 0.5))};
}

LightFieldStore::Accessor::Accessor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LightFieldStore::Accessor::~Accessor() = default;
LightFieldStore::Accessor::Accessor(Accessor&&) noexcept = default;

LightFieldStore::Accessor LightFieldStore::accessor() const {
  return Accessor(std::unique_ptr<Accessor::Impl>(new Accessor::Impl{this, index_->grid->getConstAccessor(), {}, {}}));
}

std::optional<std::size_t> LightFieldStore::Accessor::voxelIndex(const VoxelCoord& ijk) const {
  const std::int32_t v = impl_->index.getValue(coordOf(ijk));
  if (v < 0) return std::nullopt;
  return static_cast<std::size_t>(v);
}

bool LightFieldStore::Accessor::occupied(const Vec3d& p) const {
  return voxelIndex(impl_->store->voxelOf(p)).has_value();
}

double LightFieldStore::Accessor::projectedArea(const Vec3d& p, const Vec3d& toViewer) const {
  const std::optional<std::size_t> voxel = voxelIndex(impl_->store->voxelOf(p));
  if (!voxel || !impl_->store->hasVoxelLobes_) return 0;
  return std::max(0.0, impl_->store->basis_->evaluate(impl_->store->lobes_.areaLobe(*voxel), nullptr, toViewer));
}

std::optional<double> LightFieldStore::Accessor::radiance(const Vec3d& p, const Vec3d& toViewer,
                                                          std::size_t channel) const {
  const std::optional<std::size_t> voxel = voxelIndex(impl_->store->voxelOf(p));
  if (!voxel) return std::nullopt;
  double L = 0;
  if (!radianceOfVoxel(*voxel, toViewer, &channel, 1, &L)) return std::nullopt;
  return L;
}

bool LightFieldStore::Accessor::radianceOfVoxel(std::size_t voxel, const Vec3d& toViewer, const std::size_t* channels,
                                                std::size_t count, double* L) const {
  const LightFieldStore& store = *impl_->store;
  if (!store.hasVoxelLobes_) return false;
  const VoxelLobes& lobes = store.lobes_;
  LobeForm& form = impl_->form;
  store.basis_->formToward(toViewer, form);
  const float* areaLobe = lobes.areaLobe(voxel);
  const std::size_t terms = form.index.size();
  double area = 0;
  for (std::size_t j = 0; j < terms; ++j) area += form.weight[j] * areaLobe[form.index[j]];
  // Seen edge-on or from behind: a projected area below 1 % of the voxel's facet area is
  // where an SH area lobe rings around zero, beyond the directions the lobe was fitted to.
  if (area <= 1e-2 * lobes.surfaceArea[voxel]) return false;
  std::vector<double>& w = impl_->radianceWeight;
  w.assign(form.weight.begin(), form.weight.end());
  if (store.basis_->weightsByArea()) {  // L = Σ w·A·L / Σ w·A (docs/store-format.md, healpix)
    for (std::size_t j = 0; j < terms; ++j) w[j] *= areaLobe[form.index[j]] / area;
  }
  for (std::size_t c = 0; c < count; ++c) {
    const float* lobe = lobes.lobe(voxel, channels[c]);
    double sum = 0;
    for (std::size_t j = 0; j < terms; ++j) sum += w[j] * lobe[form.index[j]];
    L[c] = std::max(0.0, sum);
  }
  return true;
}

// Exact voxel DDA (Amanatides & Woo 1987) in index space shifted by +½, where voxel
// (i, j, k) is the cell [i, i+1) × [j, j+1) × [k, k+1) (OpenVDB centres voxels on integer
// coordinates): the ray is clipped to the store's box, a leaf-level DDA skips the 8³ cells
// without a leaf, and a voxel DDA inside each present leaf finds the first active voxel.
std::optional<LightFieldStore::SurfaceHit> LightFieldStore::Accessor::firstSurface(const Vec3d& origin,
                                                                                   const Vec3d& direction,
                                                                                   double maxDistance_m) const {
  const LightFieldStore& store = *impl_->store;
  if (store.lobes_.voxels.empty()) return std::nullopt;
  const double h = store.voxelSize_m_;
  const Vec3d q0 = origin / h + Vec3d(0.5);
  const Vec3d lo = store.lower_m_ / h + Vec3d(0.5), hi = store.upper_m_ / h + Vec3d(0.5);
  double t0 = 0, t1 = maxDistance_m / h;  // index units: the direction is unit, so t_m = t·h
  for (int a = 0; a < 3; ++a) {           // slab clip
    if (direction[a] == 0) {
      if (q0[a] < lo[a] || q0[a] >= hi[a]) return std::nullopt;
      continue;
    }
    double ta = (lo[a] - q0[a]) / direction[a], tb = (hi[a] - q0[a]) / direction[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return std::nullopt;
  using Ray = openvdb::math::Ray<double>;
  const Ray ray(openvdb::Vec3d(q0.x, q0.y, q0.z), openvdb::Vec3d(direction.x, direction.y, direction.z), t0, t1);
  openvdb::math::DDA<Ray, 3> leaves(ray, t0, t1);
  do {
    if (!impl_->index.probeConstLeaf(leaves.voxel())) continue;
    const double leafEnd = leaves.next();
    openvdb::math::DDA<Ray, 0> voxels(ray, leaves.time(), leafEnd);
    do {
      const std::int32_t v = impl_->index.getValue(voxels.voxel());
      if (v >= 0) {
        SurfaceHit hit;
        hit.voxel = static_cast<std::size_t>(v);
        hit.ijk = store.lobes_.voxels[hit.voxel];
        hit.distance_m = voxels.time() * h;
        hit.point_local_m = origin + direction * hit.distance_m;
        return hit;
      }
    } while (voxels.step());
  } while (leaves.step());
  return std::nullopt;
}

}  // namespace plenoscene
