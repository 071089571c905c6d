// A light-field store opened from lightfield.vdb: radiance at a position toward a
// direction for a stored wavelength, and the first surface voxel along a ray, without the
// mesh. On open the grids asked for are read (StoreSelection) and the lobes packed in memory,
// rebuilt per channel from the spectral basis where the file keeps one: an Int32 grid over the store's topology
// holds each voxel's index into contiguous coefficient arrays (one tree lookup per voxel
// instead of one per coefficient grid). The store is shared read-only; lookups go through
// an Accessor, one per thread (it caches the tree path of the last voxel, as OpenVDB's
// ValueAccessor does, and scratch space: it is not thread-safe itself).
#pragma once

#include "lightfield/lightfield_file.h"
#include "lightfield/lobe_basis.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

namespace plenoscene {

class GridFileReader;

// What to read of a store. The wavelengths read are the store's wavelengths afterwards
// (description().grid, channelOf); a store that holds the surface answers every query from
// it, so its voxel lobes may be left unread (their topology, surface_area, is always read).
struct StoreSelection {
  std::vector<double> wavelengths_nm;  // stored wavelengths (nm, within 1e-6); empty: all
  bool voxelLobesWithSurface = true;
};

class LightFieldStore {
 public:
  // Reads the grids `selection` asks for, each released once packed. Throws InputError
  // naming the file for a missing or non-VDB file, a VDB that is not a plenoscene store, a
  // newer format version, a missing grid, a wavelength the store does not hold, or a
  // truncated file.
  static LightFieldStore open(const std::string& path, const StoreSelection& selection = {});
  ~LightFieldStore();
  LightFieldStore(LightFieldStore&&) noexcept;
  LightFieldStore& operator=(LightFieldStore&&) noexcept;

  const StoreDescription& description() const { return description_; }
  const LobeBasis& basis() const { return *basis_; }
  double voxelSize_m() const { return voxelSize_m_; }
  std::size_t activeVoxels() const;
  int formatVersion() const { return formatVersion_; }         // plenoscene_format_version of the file
  std::size_t fileChannels() const { return fileChannels_; }   // wavelengths in the file (all, read or not)
  // False when opened without them (StoreSelection::voxelLobesWithSurface): lobes() then
  // holds the voxels and their facet area only, and the accessors answer nothing from them.
  bool hasVoxelLobes() const { return hasVoxelLobes_; }
  const std::string& writtenBy() const { return writtenBy_; }  // plenoscene_version that wrote it

  // The grids read, in this order: surface_area, A_<k>, L_<label>_<k> (or L_b<r>_<k>), then
  // (format 3 on) the point grids sheets and surface_triangles, counted in points.
  struct GridSummary {
    std::string name;
    std::string unit;
    std::size_t activeVoxels = 0;  // or points
    bool points = false;
  };
  std::vector<GridSummary> grids() const;

  // The channel of a stored wavelength (nm, within 1e-6), or an InputError listing them.
  std::size_t channelOf(double wavelength_nm) const;

  using VoxelCoord = std::array<std::int32_t, 3>;
  // The voxel holding a local point: floor(p/h + ½) per axis (docs/store-format.md).
  VoxelCoord voxelOf(const Vec3d& position_local_m) const;
  // The local box that holds every active voxel (voxel faces, not centres); empty store: lo > hi.
  Vec3d lowerCorner_m() const { return lower_m_; }
  Vec3d upperCorner_m() const { return upper_m_; }

  // The first surface voxel along a ray: the first active voxel whose cell the ray
  // enters (or starts in), found by an exact voxel DDA.
  struct SurfaceHit {
    std::size_t voxel = 0;  // index into lobes()
    VoxelCoord ijk{};
    double distance_m = 0;  // from the ray's origin to where it enters the voxel (0 if it starts inside)
    Vec3d point_local_m;    // that entry point
  };

  class Accessor {
   public:
    ~Accessor();
    Accessor(Accessor&&) noexcept;
    // L (W m-2 sr-1 nm-1) of the voxel holding `position_local_m` toward the unit world
    // direction; nothing for an empty voxel or a direction from which it cannot be seen.
    std::optional<double> radiance(const Vec3d& position_local_m, const Vec3d& toViewer, std::size_t channel) const;
    double projectedArea(const Vec3d& position_local_m, const Vec3d& toViewer) const;  // m², 0 for empty voxels
    bool occupied(const Vec3d& position_local_m) const;

    // The index of a voxel into lobes(), if it is active.
    std::optional<std::size_t> voxelIndex(const VoxelCoord& ijk) const;

    // Radiance of voxel `voxel` toward the unit world direction for `count` channels into
    // L[0..count); false (L untouched) where the voxel cannot be seen from there: a
    // projected area at most 1 % of its facet area (edge-on or from behind).
    bool radianceOfVoxel(std::size_t voxel, const Vec3d& toViewer, const std::size_t* channels, std::size_t count,
                         double* L) const;

    // First surface voxel along origin + t·direction (local frame, unit direction) for
    // t in [0, maxDistance_m]; nothing if the ray meets none.
    std::optional<SurfaceHit> firstSurface(const Vec3d& origin_local_m, const Vec3d& direction,
                                           double maxDistance_m = 1e300) const;

   private:
    friend class LightFieldStore;
    struct Impl;
    explicit Accessor(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };
  Accessor accessor() const;

  // Every stored voxel's lobes, in the in-memory layout of the writer (the packed
  // arrays the accessors read, in the file's voxel order).
  const VoxelLobes& lobes() const { return lobes_; }

  // The surface inside the voxels (format 3 on): the mesh's triangles and their radiance
  // sheets; null for a format 1 or 2 store.
  const SurfaceSheets* sheets() const { return sheets_.get(); }

 private:
  struct Index;
  LightFieldStore();
  void readVoxelGrids(const GridFileReader& reader, const std::vector<std::size_t>& kept, const std::string& path);
  StoreDescription description_;
  std::unique_ptr<LobeBasis> basis_;
  double voxelSize_m_ = 0;
  int formatVersion_ = 0;
  std::size_t fileChannels_ = 0;
  bool hasVoxelLobes_ = true;
  std::string writtenBy_;
  VoxelLobes lobes_;
  std::vector<GridSummary> grids_;
  Vec3d lower_m_, upper_m_;
  std::unique_ptr<Index> index_;
  std::unique_ptr<SurfaceSheets> sheets_;
};

}  // namespace plenoscene
