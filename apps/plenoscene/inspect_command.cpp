// `plenoscene inspect FILE.vdb`: a summary of a light-field store (docs/store-format.md) —
// its grids, size, wavelengths, basis, frame, sun, atmosphere, settings, and the range of
// each channel's radiance toward a few view directions over the voxels.
#include "commands.h"

#include "core/direction.h"
#include "core/units.h"
#include "lightfield/lightfield_store.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>

namespace plenoscene::cli {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  void add(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    ++count;
  }
};

std::string rangeText(const Range& r) {
  return r.count ? fmt::format("{:>12.6g} {:>12.6g}", r.lo, r.hi) : fmt::format("{:>12} {:>12}", "—", "—");
}

// Consecutive grids whose names differ only in the trailing coefficient index, as one row.
void printGrids(const std::vector<LightFieldStore::GridSummary>& grids) {
  fmt::print("grids ({}):\n", grids.size());
  for (std::size_t i = 0; i < grids.size();) {
    const std::string& name = grids[i].name;
    const std::size_t cut = name.rfind('_');
    const bool indexed = cut != std::string::npos && name.find_first_not_of("0123456789", cut + 1) == std::string::npos;
    std::size_t j = i + 1;
    std::size_t lo = grids[i].activeVoxels, hi = grids[i].activeVoxels;
    while (indexed && j < grids.size() && grids[j].name.compare(0, cut + 1, name, 0, cut + 1) == 0 &&
           grids[j].unit == grids[i].unit) {
      lo = std::min(lo, grids[j].activeVoxels);
      hi = std::max(hi, grids[j].activeVoxels);
      ++j;
    }
    const std::string names = j - i > 1 ? fmt::format("{} … {} ({})", name, grids[j - 1].name, j - i) : name;
    const std::string voxels = lo == hi ? fmt::format("{}", lo) : fmt::format("{}–{}", lo, hi);
    fmt::print("  {:<34} {:<16} {:>10} {}\n", names, grids[i].unit, voxels,
               grids[i].points ? "points" : "active voxels");
    i = j;
  }
}

}  // namespace

// The store's spectral basis, its tolerance and residuals, or that it keeps a lobe per channel.
void printSpectralBasis(const LightFieldStore& store) {
  const StoreDescription& d = store.description();
  if (d.spectral.rank == 0) {
    fmt::print("  spectral      one lobe per wavelength\n");
    return;
  }
  fmt::print(
      "  spectral      {} basis spectra for {} wavelengths, each lobe set's relative RMS residual at most {:g}; "
      "measured: voxels largest {:.2g}, RMS {:.2g}",
      d.spectral.rank, store.fileChannels(), d.spectralTolerance, d.spectralErrorVoxels.largest,
      d.spectralErrorVoxels.rms);
  if (store.sheets()) {
    fmt::print("; sheets largest {:.2g}, RMS {:.2g}", d.spectralErrorSheets.largest, d.spectralErrorSheets.rms);
  }
  fmt::print("\n");
}

std::function<void()> addInspectCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto wavelengths_nm = std::make_shared<std::vector<double>>();
  CLI::App* command = app.add_subcommand("inspect", "Summary of a light-field store (lightfield.vdb)");
  command->add_option("file", *path, "Light-field store written by `plenoscene simulate`")->required();
  command->add_option("--wavelengths", *wavelengths_nm, "Stored wavelengths to read and summarise, nm (default: all)")
      ->delimiter(',');
  return [command, path, wavelengths_nm] {
    if (!command->parsed()) return;
    const LightFieldStore store = LightFieldStore::open(*path, {*wavelengths_nm});  // InputError for anything else
    const StoreDescription& d = store.description();
    const LobeBasis& basis = store.basis();
    const VoxelLobes lobes = store.lobes();
    const std::size_t V = lobes.voxels.size();
    const double bytes = static_cast<double>(std::filesystem::file_size(*path));

    fmt::print("{}: plenoscene light-field store, format {} (written by plenoscene {})\n", *path, store.formatVersion(),
               store.writtenBy().empty() ? "?" : store.writtenBy());
    fmt::print("  size          {:.2f} MB, {} active voxels, {:.1f} bytes per voxel ({} values of {} bytes)\n",
               bytes / 1e6, V, V ? bytes / V : 0.0,
               ((d.spectral.rank > 0 ? d.spectral.rank : store.fileChannels()) + 1) * lobes.coefficients + 1,
               d.halfFloats ? "2 (half)" : "4");
    std::string wavelengths, widths;
    for (std::size_t c = 0; c < d.grid.size(); ++c) {
      wavelengths += fmt::format("{}{:g}", c ? ", " : "", d.grid[c].centre_nm);
      widths += fmt::format("{}{:g}", c ? ", " : "", d.grid[c].fwhm_nm);
    }
    fmt::print("  wavelengths   {} nm (FWHM {} nm){}\n", wavelengths, widths,
               store.fileChannels() > d.grid.size() ? fmt::format(", {} of the {} stored", d.grid.size(),
                                                                  store.fileChannels())
                                                    : "");
    printSpectralBasis(store);
    fmt::print("  basis         {} order {} ({}), {} coefficients per lobe\n", basis.name(), basis.order(),
               basis.name() == "sh" ? "degree l_max" : "HEALPix N_side", basis.size());
    fmt::print("  voxels        {:g} m; voxel (i, j, k) centred at (i, j, k)·{:g} m in the local frame\n",
               store.voxelSize_m(), store.voxelSize_m());
    fmt::print("  origin        ({:.3f}, {:.3f}, {:.3f}) m, world = local + origin; CRS {}\n", d.origin_m.x,
               d.origin_m.y, d.origin_m.z, d.crs.empty() ? "none" : d.crs);
    fmt::print("  sun           zenith {:g}°, azimuth {:g}°\n", d.sunZenith_deg, d.sunAzimuth_deg);
    fmt::print("  atmosphere    {}\n", d.atmosphere);
    if (const SurfaceSheets* sheets = store.sheets()) {
      fmt::print(
          "  surface       {} triangles in {} radiance sheets (facets of a voxel that agree within {:g} of E_in); "
          "formula (13) at query time: exact sun term, SH degree {} diffuse lobes\n",
          sheets->triangles.size(), sheets->size(), sheets->tolerance, sheets->order);
    }
    fmt::print("  settings      {}\n", d.settings.dump());
    printGrids(store.grids());

    // Ranges over the voxels seen from each direction (toward the viewer, world frame).
    const std::vector<std::pair<std::string, Vec3d>> views{
        {"nadir view", Vec3d(0, 0, 1)},
        {"zenith 30° az 0°", directionFromAngles(radiansFromDegrees(30), 0)},
        {"zenith 60° az 90°", directionFromAngles(radiansFromDegrees(60), radiansFromDegrees(90))}};
    Range surface;
    for (float a : lobes.surfaceArea) surface.add(a);
    fmt::print("ranges over the voxels:\n  {:<28} {:<22} {:>12} {:>12} {:>8}\n", "quantity", "toward", "min", "max",
               "voxels");
    fmt::print("  {:<28} {:<22} {} {:>8}  m2\n", "surface_area", "—", rangeText(surface), surface.count);
    for (const auto& [label, toViewer] : views) {
      Range area;
      std::vector<Range> L(lobes.channels);
      for (std::size_t v = 0; v < V; ++v) {
        const double A = basis.evaluate(lobes.areaLobe(v), nullptr, toViewer);
        if (A <= 0) continue;  // not seen from this direction
        area.add(A);
        for (std::size_t c = 0; c < lobes.channels; ++c)
          L[c].add(basis.evaluate(lobes.lobe(v, c), lobes.areaLobe(v), toViewer));
      }
      fmt::print("  {:<28} {:<22} {} {:>8}  m2\n", "projected area A", label, rangeText(area), area.count);
      for (std::size_t c = 0; c < lobes.channels; ++c) {
        fmt::print("  {:<28} {:<22} {} {:>8}  W m-2 sr-1 nm-1\n", fmt::format("radiance L at {}", d.grid.label(c)),
                   label, rangeText(L[c]), L[c].count);
      }
    }
  };
}

}  // namespace plenoscene::cli
