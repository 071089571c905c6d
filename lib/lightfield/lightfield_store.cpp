#include "lightfield/lightfield_store.h"

#include "core/error.h"
#include "io/csv_table.h"
#include "lightfield/sheet_grids.h"

#include <fmt/format.h>
#include <openvdb/io/Stream.h>
#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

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

// The lobes of every voxel, gathered leaf by leaf from the coefficient grids into the
// packed arrays (all grids share the topology of surface_area; a grid whose topology
// differs reads OpenVDB's background 0 where it lacks a voxel).
VoxelLobes packLobes(const openvdb::FloatGrid& surface, const std::vector<openvdb::FloatGrid::Ptr>& area,
                     const std::vector<openvdb::FloatGrid::Ptr>& radiance, std::size_t channels, double voxelSize_m,
                     openvdb::Int32Grid& index) {
  VoxelLobes lobes;
  lobes.voxelSize_m = voxelSize_m;
  lobes.channels = channels;
  lobes.coefficients = area.size();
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
  const std::size_t V = lobes.voxels.size(), N = lobes.coefficients;
  lobes.surfaceArea.resize(V);
  lobes.area.resize(V * N);
  lobes.radiance.resize(V * channels * N);
  // Grid g's value of voxel v goes to target[v · stride + offset].
  const auto gather = [&](const openvdb::FloatGrid& grid, float* target, std::size_t stride, std::size_t offset) {
    const auto access = grid.getConstAccessor();
    for (const auto* leaf : leaves) {
      const auto* source = access.probeConstLeaf(leaf->origin());
      for (auto v = leaf->cbeginValueOn(); v; ++v) {
        const std::size_t voxel = static_cast<std::size_t>(*v);
        target[voxel * stride + offset] = source ? source->getValue(v.pos()) : grid.background();
      }
    }
  };
  const std::size_t grids = 1 + N + channels * N;
  tbb::parallel_for(std::size_t{0}, grids, [&](std::size_t g) {
    if (g == 0) return gather(surface, lobes.surfaceArea.data(), 1, 0);
    if (g <= N) return gather(*area[g - 1], lobes.area.data(), N, g - 1);
    const std::size_t r = g - 1 - N;  // channel · N + k
    gather(*radiance[r], lobes.radiance.data(), channels * N, r);
  });
  return lobes;
}

// The first non-finite (or, for surface_area, negative) value of the packed lobes, named by
// its grid and voxel; the store's values are what every query multiplies.
void requireFiniteLobes(const VoxelLobes& lobes, const StoreDescription& d, const std::string& path) {
  const std::size_t N = lobes.coefficients, C = lobes.channels;
  const auto fail = [&](const std::string& grid, std::size_t voxel, float value) {
    const auto& ijk = lobes.voxels[voxel];
    throw InputError(fmt::format("{}: grid '{}' holds {} at voxel ({}, {}, {}); expected a finite value{}", path, grid,
                                 value, ijk[0], ijk[1], ijk[2], grid == "surface_area" ? " >= 0" : ""));
  };
  for (std::size_t v = 0; v < lobes.voxels.size(); ++v) {
    if (!(std::isfinite(lobes.surfaceArea[v]) && lobes.surfaceArea[v] >= 0))
      fail("surface_area", v, lobes.surfaceArea[v]);
    for (std::size_t k = 0; k < N; ++k) {
      if (!std::isfinite(lobes.area[v * N + k])) fail(fmt::format("A_{:03d}", k), v, lobes.area[v * N + k]);
    }
    for (std::size_t r = 0; r < C * N; ++r) {
      const float value = lobes.radiance[v * C * N + r];
      if (!std::isfinite(value)) fail(fmt::format("L_{}_{:03d}", d.grid.label(r / N), r % N), v, value);
    }
  }
}

// Metadata a query computes with: finite, in range, and in agreement with the grids.
void requireConsistentMetadata(const StoreDescription& d, double voxelSize_m, const openvdb::FloatGrid& surface,
                               std::size_t radianceGrids, std::size_t coefficients, const std::string& path) {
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
  if (radianceGrids != d.grid.size() * coefficients) {
    bad("wavelengths_nm",
        fmt::format("{} wavelengths, one per {} radiance grids L_<λ>_*", radianceGrids / coefficients, coefficients),
        fmt::format("{} wavelengths", d.grid.size()));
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

openvdb::points::PointDataGrid::Ptr pointGrid(const std::map<std::string, openvdb::GridBase::Ptr>& byName,
                                              const std::string& name, const std::string& path) {
  const auto it = byName.find(name);
  if (it == byName.end()) throw InputError(path + ": grid '" + name + "' is missing");
  auto g = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(it->second);
  if (!g) throw InputError(path + ": grid '" + name + "' is not a point data grid");
  return g;
}

// Format 3: the surface sheets, and what their formula (13) needs into `d`.
SurfaceSheets readSheets(const std::map<std::string, openvdb::GridBase::Ptr>& byName, const openvdb::MetaMap& meta,
                         StoreDescription& d, const std::string& path) {
  d.materialsModel = nlohmann::json::parse(metaValue<std::string>(meta, "materials_model", path));
  d.sunBeam = numbersOf(meta, "sun_beam_irradiance", path);
  if (d.sunBeam.size() != d.grid.size()) {
    throw InputError(fmt::format("{}: metadata 'sun_beam_irradiance' holds {} values; expected one per wavelength ({})",
                                 path, d.sunBeam.size(), d.grid.size()));
  }
  const int order = metaValue<int>(meta, "sheet_order", path);
  if (order < 0 || order > 16) {
    throw InputError(fmt::format("{}: metadata 'sheet_order' is {}; expected an SH degree in 0 … 16", path, order));
  }
  const auto sheets = pointGrid(byName, kSheetGridName, path), triangles = pointGrid(byName, kTriangleGridName, path);
  return readSheetGrids(*sheets, *triangles, d.grid.size(), order, metaValue<double>(meta, "sheet_tolerance", path),
                        path);
}

}  // namespace

LightFieldStore::LightFieldStore() = default;
LightFieldStore::~LightFieldStore() = default;
LightFieldStore::LightFieldStore(LightFieldStore&&) noexcept = default;
LightFieldStore& LightFieldStore::operator=(LightFieldStore&&) noexcept = default;

LightFieldStore LightFieldStore::open(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such light-field store");
  openvdb::initialize();
  LightFieldStore store;
  store.index_ = std::make_unique<Index>();
  try {
    // One pass through a stream that throws at a short read: io::File goes on after one and
    // then trusts garbage lengths (a file cut inside its metadata made it allocate gigabytes;
    // one cut inside its last grid opened with corrupt coefficients). Everything is read now:
    // no delayed loading from a file that may change.
    std::ifstream in(path, std::ios::binary);
    std::int64_t magic = 0;
    if (!in.read(reinterpret_cast<char*>(&magic), sizeof magic) || magic != openvdb::OPENVDB_MAGIC) {
      throw InputError(path + ": not an OpenVDB file (it does not start with the VDB magic number)");
    }
    in.seekg(0);
    in.exceptions(std::ios::failbit | std::ios::badbit);
    openvdb::io::Stream stream(in, false);
    const openvdb::MetaMap::Ptr meta = stream.getMetadata();
    const openvdb::GridPtrVecPtr all = stream.getGrids();
    std::map<std::string, openvdb::GridBase::Ptr> byName;
    for (const auto& g : *all) byName[g->getName()] = g;
    if (!meta->getMetadata<openvdb::Int32Metadata>("plenoscene_format_version")) {
      std::string names;
      for (const auto& g : *all) names += (names.empty() ? "" : ", ") + g->getName();
      throw InputError(
          fmt::format("{}: an OpenVDB file, but not a plenoscene light-field store (no "
                      "plenoscene_format_version metadata; grids: {})",
                      path, names.empty() ? "none" : names));
    }
    const int version = metaValue<int>(*meta, "plenoscene_format_version", path);
    store.formatVersion_ = version;
    if (const auto writer = meta->getMetadata<openvdb::StringMetadata>("plenoscene_version"))
      store.writtenBy_ = writer->value();
    if (version > kStoreFormatVersion) {
      throw InputError(fmt::format("{}: store format version {} is newer than this plenoscene reads ({})", path,
                                   version, kStoreFormatVersion));
    }
    StoreDescription& d = store.description_;
    const std::vector<double> wavelengths = numbersOf(*meta, "wavelengths_nm", path);
    const std::vector<double> fwhm = numbersOf(*meta, "fwhm_nm", path);
    std::vector<SpectralChannel> channels;
    for (std::size_t c = 0; c < wavelengths.size(); ++c)
      channels.push_back({wavelengths[c], c < fwhm.size() ? fwhm[c] : 0});
    try {
      d.grid = SpectralGrid(channels);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: metadata 'wavelengths_nm': {}", path, e.what()));
    }
    d.basis = metaValue<std::string>(*meta, "basis", path);
    d.order = metaValue<int>(*meta, "order", path);
    const openvdb::Vec3d o = metaValue<openvdb::Vec3d>(*meta, "origin_m", path);
    d.origin_m = Vec3d(o.x(), o.y(), o.z());
    d.crs = metaValue<std::string>(*meta, "crs", path);
    d.sunZenith_deg = metaValue<double>(*meta, "sun_zenith_deg", path);
    d.sunAzimuth_deg = metaValue<double>(*meta, "sun_azimuth_deg", path);
    d.atmosphere = metaValue<std::string>(*meta, "atmosphere", path);
    if (version >= 2)
      d.atmosphereModel = nlohmann::json::parse(metaValue<std::string>(*meta, "atmosphere_model", path));
    d.settings = nlohmann::json::parse(metaValue<std::string>(*meta, "settings", path));
    store.voxelSize_m_ = metaValue<double>(*meta, "voxel_size_m", path);
    store.basis_ = makeLobeBasis(d.basis, d.order);
    const std::size_t N = store.basis_->size();
    if (static_cast<std::size_t>(metaValue<int>(*meta, "coefficients", path)) != N) {
      throw InputError(path + ": the coefficient count does not match the basis");
    }
    const auto grid = [&](const std::string& name) {
      const auto it = byName.find(name);
      if (it == byName.end()) throw InputError(path + ": grid '" + name + "' is missing");
      openvdb::FloatGrid::Ptr g = openvdb::gridPtrCast<openvdb::FloatGrid>(it->second);
      if (!g) throw InputError(path + ": grid '" + name + "' is not a float grid");
      store.grids_.push_back({name, summaryUnit(*g), static_cast<std::size_t>(g->activeVoxelCount())});
      return g;
    };
    const openvdb::FloatGrid::Ptr surface = grid("surface_area");
    std::vector<openvdb::FloatGrid::Ptr> area, radiance;
    for (std::size_t k = 0; k < N; ++k) area.push_back(grid(fmt::format("A_{:03d}", k)));
    for (std::size_t c = 0; c < d.grid.size(); ++c) {
      for (std::size_t k = 0; k < N; ++k) radiance.push_back(grid(fmt::format("L_{}_{:03d}", d.grid.label(c), k)));
    }
    if (version >= 3 && (byName.count(kSheetGridName) || byName.count(kTriangleGridName))) {  // the surface is optional
      store.sheets_ = std::make_unique<SurfaceSheets>(readSheets(byName, *meta, d, path));
      store.grids_.push_back({kSheetGridName, "", store.sheets_->size(), true});
      store.grids_.push_back({kTriangleGridName, "m", store.sheets_->triangles.size(), true});
    }
    std::size_t radianceGrids = 0;
    for (const auto& [name, g] : byName) radianceGrids += name.rfind("L_", 0) == 0;
    requireConsistentMetadata(d, store.voxelSize_m_, *surface, radianceGrids, N, path);
    store.index_->grid = openvdb::Int32Grid::create(-1);
    store.lobes_ = packLobes(*surface, area, radiance, d.grid.size(), store.voxelSize_m_, *store.index_->grid);
    requireFiniteLobes(store.lobes_, d, path);
    const openvdb::CoordBBox box = surface->evalActiveVoxelBoundingBox();
    const double h = store.voxelSize_m_;
    store.lower_m_ = Vec3d((box.min().x() - 0.5) * h, (box.min().y() - 0.5) * h, (box.min().z() - 0.5) * h);
    store.upper_m_ = Vec3d((box.max().x() + 0.5) * h, (box.max().y() + 0.5) * h, (box.max().z() + 0.5) * h);
  } catch (const InputError&) {
    throw;
  } catch (const std::ios_base::failure&) {
    throw InputError(path + ": the light-field store is truncated or damaged (the file ends before its data)");
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot read the light-field store: {}", path, e.what()));
  }
  return store;
}

std::size_t LightFieldStore::activeVoxels() const { return lobes_.voxels.size(); }

std::vector<LightFieldStore::GridSummary> LightFieldStore::grids() const { return grids_; }

std::size_t LightFieldStore::channelOf(double wavelength_nm) const {
  std::string stored;
  for (std::size_t c = 0; c < description_.grid.size(); ++c) {
    if (std::abs(description_.grid[c].centre_nm - wavelength_nm) < 1e-6) return c;
    stored += (c ? ", " : "") + fmt::format("{:g}", description_.grid[c].centre_nm);
  }
  throw InputError(fmt::format("wavelength {:g} nm is not in the store (it holds {} nm)", wavelength_nm, stored));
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
  if (!voxel) return 0;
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
