#include "store/lightfield_store.h"

#include "core/error.h"

#include <fmt/format.h>
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace plenoscene {

struct LightFieldStore::Grids {
  openvdb::FloatGrid::Ptr surface;
  std::vector<openvdb::FloatGrid::Ptr> area;      // [k]
  std::vector<openvdb::FloatGrid::Ptr> radiance;  // [channel · N + k]
};

struct LightFieldStore::Accessor::Impl {
  const LightFieldStore* store;
  openvdb::FloatGrid::ConstAccessor surface;
  std::vector<openvdb::FloatGrid::ConstAccessor> area, radiance;
  mutable std::vector<float> coefficients, areaCoefficients;
};

namespace {

template <class T>
T metaValue(const openvdb::MetaMap& meta, const std::string& key, const std::string& path) {
  const auto value = meta.getMetadata<openvdb::TypedMetadata<T>>(key);
  if (!value) throw InputError(fmt::format("{}: metadata '{}' is missing or of the wrong type", path, key));
  return value->value();
}

std::vector<double> numbersOf(const std::string& csv) {
  std::vector<double> values;
  std::stringstream in(csv);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stod(item));
  return values;
}

openvdb::Coord voxelOf(const Vec3d& p, double h) {
  return openvdb::Coord(static_cast<int>(std::floor(p.x / h + 0.5)), static_cast<int>(std::floor(p.y / h + 0.5)),
                        static_cast<int>(std::floor(p.z / h + 0.5)));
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
  store.grids_ = std::make_unique<Grids>();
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
      throw InputError(fmt::format("{}: an OpenVDB file, but not a plenoscene light-field store (no "
                                   "plenoscene_format_version metadata; grids: {})",
                                   path, names.empty() ? "none" : names));
    }
    const int version = metaValue<int>(*meta, "plenoscene_format_version", path);
    store.formatVersion_ = version;
    if (const auto writer = meta->getMetadata<openvdb::StringMetadata>("plenoscene_version")) store.writtenBy_ = writer->value();
    if (version > kStoreFormatVersion) {
      throw InputError(fmt::format("{}: store format version {} is newer than this plenoscene reads ({})", path,
                                   version, kStoreFormatVersion));
    }
    StoreDescription& d = store.description_;
    const std::vector<double> wavelengths = numbersOf(metaValue<std::string>(*meta, "wavelengths_nm", path));
    const std::vector<double> fwhm = numbersOf(metaValue<std::string>(*meta, "fwhm_nm", path));
    std::vector<SpectralChannel> channels;
    for (std::size_t c = 0; c < wavelengths.size(); ++c) channels.push_back({wavelengths[c], c < fwhm.size() ? fwhm[c] : 0});
    d.grid = SpectralGrid(channels);
    d.basis = metaValue<std::string>(*meta, "basis", path);
    d.order = metaValue<int>(*meta, "order", path);
    const openvdb::Vec3d o = metaValue<openvdb::Vec3d>(*meta, "origin_m", path);
    d.origin_m = Vec3d(o.x(), o.y(), o.z());
    d.crs = metaValue<std::string>(*meta, "crs", path);
    d.sunZenith_deg = metaValue<double>(*meta, "sun_zenith_deg", path);
    d.sunAzimuth_deg = metaValue<double>(*meta, "sun_azimuth_deg", path);
    d.atmosphere = metaValue<std::string>(*meta, "atmosphere", path);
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
      return g;
    };
    store.grids_->surface = grid("surface_area");
    for (std::size_t k = 0; k < N; ++k) store.grids_->area.push_back(grid(fmt::format("A_{:03d}", k)));
    for (std::size_t c = 0; c < d.grid.size(); ++c) {
      for (std::size_t k = 0; k < N; ++k) store.grids_->radiance.push_back(grid(fmt::format("L_{}_{:03d}", d.grid.label(c), k)));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::ios_base::failure&) {
    throw InputError(path + ": the light-field store is truncated or damaged (the file ends before its data)");
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot read the light-field store: {}", path, e.what()));
  }
  return store;
}

std::size_t LightFieldStore::activeVoxels() const { return grids_->surface->activeVoxelCount(); }

std::vector<LightFieldStore::GridSummary> LightFieldStore::grids() const {
  std::vector<GridSummary> summary;
  const auto add = [&](const openvdb::FloatGrid::Ptr& g) {
    const auto unit = g->getMetadata<openvdb::StringMetadata>("unit");
    summary.push_back({g->getName(), unit ? unit->value() : "", static_cast<std::size_t>(g->activeVoxelCount())});
  };
  add(grids_->surface);
  for (const auto& g : grids_->area) add(g);
  for (const auto& g : grids_->radiance) add(g);
  return summary;
}

std::size_t LightFieldStore::channelOf(double wavelength_nm) const {
  std::string stored;
  for (std::size_t c = 0; c < description_.grid.size(); ++c) {
    if (std::abs(description_.grid[c].centre_nm - wavelength_nm) < 1e-6) return c;
    stored += (c ? ", " : "") + fmt::format("{:g}", description_.grid[c].centre_nm);
  }
  throw InputError(fmt::format("wavelength {:g} nm is not in the store (it holds {} nm)", wavelength_nm, stored));
}

LightFieldStore::Accessor::Accessor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LightFieldStore::Accessor::~Accessor() = default;
LightFieldStore::Accessor::Accessor(Accessor&&) noexcept = default;

LightFieldStore::Accessor LightFieldStore::accessor() const {
  auto impl = std::unique_ptr<Accessor::Impl>(new Accessor::Impl{this, grids_->surface->getConstAccessor(), {}, {}, {}, {}});
  for (const auto& g : grids_->area) impl->area.push_back(g->getConstAccessor());
  for (const auto& g : grids_->radiance) impl->radiance.push_back(g->getConstAccessor());
  impl->coefficients.resize(basis_->size());
  impl->areaCoefficients.resize(basis_->size());
  return Accessor(std::move(impl));
}

bool LightFieldStore::Accessor::occupied(const Vec3d& p) const {
  return impl_->surface.isValueOn(voxelOf(p, impl_->store->voxelSize_m_));
}

double LightFieldStore::Accessor::projectedArea(const Vec3d& p, const Vec3d& toViewer) const {
  const openvdb::Coord ijk = voxelOf(p, impl_->store->voxelSize_m_);
  if (!impl_->surface.isValueOn(ijk)) return 0;
  for (std::size_t k = 0; k < impl_->area.size(); ++k) impl_->areaCoefficients[k] = impl_->area[k].getValue(ijk);
  return std::max(0.0, impl_->store->basis_->evaluate(impl_->areaCoefficients.data(), nullptr, toViewer));
}

std::optional<double> LightFieldStore::Accessor::radiance(const Vec3d& p, const Vec3d& toViewer,
                                                          std::size_t channel) const {
  const openvdb::Coord ijk = voxelOf(p, impl_->store->voxelSize_m_);
  if (!impl_->surface.isValueOn(ijk)) return std::nullopt;
  const std::size_t N = impl_->area.size();
  for (std::size_t k = 0; k < N; ++k) {
    impl_->areaCoefficients[k] = impl_->area[k].getValue(ijk);
    impl_->coefficients[k] = impl_->radiance[channel * N + k].getValue(ijk);
  }
  const LobeBasis& basis = *impl_->store->basis_;
  // Seen edge-on or from behind: a projected area below 1 % of the voxel's facet area is
  // where an SH area lobe rings around zero, beyond the directions the lobe was fitted to.
  const double area = basis.evaluate(impl_->areaCoefficients.data(), nullptr, toViewer);
  if (area <= 1e-2 * impl_->surface.getValue(ijk)) return std::nullopt;
  return std::max(0.0, basis.evaluate(impl_->coefficients.data(), impl_->areaCoefficients.data(), toViewer));
}

VoxelLobes LightFieldStore::lobes() const {
  VoxelLobes lobes;
  lobes.voxelSize_m = voxelSize_m_;
  lobes.channels = description_.grid.size();
  lobes.coefficients = basis_->size();
  const std::size_t N = lobes.coefficients;
  for (auto it = grids_->surface->cbeginValueOn(); it; ++it) {
    const openvdb::Coord ijk = it.getCoord();
    lobes.voxels.push_back({ijk.x(), ijk.y(), ijk.z()});
    lobes.surfaceArea.push_back(*it);
  }
  const Accessor access = accessor();
  for (const auto& v : lobes.voxels) {
    const openvdb::Coord ijk(v[0], v[1], v[2]);
    for (std::size_t k = 0; k < N; ++k) lobes.area.push_back(access.impl_->area[k].getValue(ijk));
    for (std::size_t c = 0; c < lobes.channels; ++c) {
      for (std::size_t k = 0; k < N; ++k) lobes.radiance.push_back(access.impl_->radiance[c * N + k].getValue(ijk));
    }
  }
  return lobes;
}

}  // namespace plenoscene
