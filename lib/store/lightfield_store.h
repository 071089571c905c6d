// A light-field store opened from lightfield.vdb: radiance at a position toward a
// direction for a stored wavelength, without the mesh. The store is shared read-only;
// lookups go through an Accessor, one per thread (it caches the tree path of the last
// voxel, as OpenVDB's ValueAccessor does, and is not thread-safe itself).
#pragma once

#include "store/lightfield_file.h"
#include "store/lobe_basis.h"

#include <memory>
#include <optional>

namespace plenoscene {

class LightFieldStore {
 public:
  // Throws InputError naming the file for a missing or non-VDB file, a VDB that is not a
  // plenoscene store, a newer format version, a missing grid, or a truncated file.
  static LightFieldStore open(const std::string& path);
  ~LightFieldStore();
  LightFieldStore(LightFieldStore&&) noexcept;
  LightFieldStore& operator=(LightFieldStore&&) noexcept;

  const StoreDescription& description() const { return description_; }
  const LobeBasis& basis() const { return *basis_; }
  double voxelSize_m() const { return voxelSize_m_; }
  std::size_t activeVoxels() const;
  int formatVersion() const { return formatVersion_; }             // plenoscene_format_version of the file
  const std::string& writtenBy() const { return writtenBy_; }      // plenoscene_version that wrote it

  // The file's grids in the order they are read: surface_area, A_<k>, L_<label>_<k>.
  struct GridSummary {
    std::string name;
    std::string unit;
    std::size_t activeVoxels = 0;
  };
  std::vector<GridSummary> grids() const;

  // The channel of a stored wavelength (nm, within 1e-6), or an InputError listing them.
  std::size_t channelOf(double wavelength_nm) const;

  class Accessor {
   public:
    ~Accessor();
    Accessor(Accessor&&) noexcept;
    // L (W m-2 sr-1 nm-1) of the voxel holding `position_local_m` toward the unit world
    // direction; nothing for an empty voxel or a direction from which it cannot be seen.
    std::optional<double> radiance(const Vec3d& position_local_m, const Vec3d& toViewer, std::size_t channel) const;
    double projectedArea(const Vec3d& position_local_m, const Vec3d& toViewer) const;  // m², 0 for empty voxels
    bool occupied(const Vec3d& position_local_m) const;

   private:
    friend class LightFieldStore;
    struct Impl;
    explicit Accessor(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };
  Accessor accessor() const;

  // Every stored voxel's lobes, in the in-memory layout of the writer (for tests, tools).
  VoxelLobes lobes() const;

 private:
  struct Grids;
  LightFieldStore();
  StoreDescription description_;
  std::unique_ptr<LobeBasis> basis_;
  double voxelSize_m_ = 0;
  int formatVersion_ = 0;
  std::string writtenBy_;
  std::unique_ptr<Grids> grids_;
};

}  // namespace plenoscene
