#include "simulate/invariants.h"

#include "core/error.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// The first row of [range) for which rowFails(row) holds, or kNone.
template <class RowFails>
std::size_t firstFailingRow(WorkRange range, RowFails&& rowFails) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(range.begin, range.end, 4096), kNone,
      [&](const auto& r, std::size_t found) {
        for (std::size_t i = r.begin(); i != r.end() && i < found; ++i) {
          if (rowFails(i)) return i;
        }
        return found;
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

std::string wavelengthOf(const SpectralField& field, std::size_t channel) { return field.grid.label(channel); }

}  // namespace

void requireFiniteNonNegative(const std::string& stage, const SpectralField& field, WorkRange facets) {
  const std::size_t C = field.channels();
  const auto bad = [](float v) { return !(v >= 0) || !std::isfinite(v); };
  const std::size_t f = firstFailingRow(facets.clippedTo(field.facetCount), [&](std::size_t row) {
    const float* v = field.row(row);
    return std::any_of(v, v + C, bad);
  });
  if (f == kNone) return;
  const float* v = field.row(f);
  const std::size_t c = static_cast<std::size_t>(std::find_if(v, v + C, bad) - v);
  throw NumericalError(fmt::format("stage '{}': {}{} of facet {} at {} is {} ({}, expected a finite value >= 0)", stage,
                                   field.name, field.qualifier, f, wavelengthOf(field, c), v[c], field.unit));
}

void requireWithinBound(const std::string& stage, const SpectralField& E_bkg, const SpectralField& E_bkg_stderr,
                        const EffectBound& bound, double noiseMargin, WorkRange facets) {
  if (!bound.rigorous || !std::isfinite(bound.absolute)) return;
  const std::size_t C = E_bkg.channels();
  const auto limit = [&](std::size_t f, std::size_t c) {
    return bound.absolute * (1 + 1e-3) + noiseMargin * E_bkg_stderr.at(f, c);
  };
  const std::size_t f = firstFailingRow(facets.clippedTo(E_bkg.facetCount), [&](std::size_t row) {
    for (std::size_t c = 0; c < C; ++c) {
      if (E_bkg.at(row, c) > limit(row, c)) return true;
    }
    return false;
  });
  if (f == kNone) return;
  std::size_t c = 0;
  while (E_bkg.at(f, c) <= limit(f, c)) ++c;
  throw NumericalError(
      fmt::format("stage '{}': E_bkg of facet {} at {} is {:.6g} {}, above the effects planner's "
                  "bound {:.6g} on every facet's background",
                  stage, f, wavelengthOf(E_bkg, c), E_bkg.at(f, c), E_bkg.unit, bound.absolute));
}

void requireFiniteSheets(const std::string& stage, const SurfaceSheets& sheets) {
  for (std::size_t s = 0; s < sheets.size(); ++s) {
    const float F = sheets.litFraction[s];
    const float* d = &sheets.diffuse[s * sheets.channels * sheets.coefficients];
    const bool finite =
        std::all_of(d, d + sheets.channels * sheets.coefficients, [](float v) { return std::isfinite(v); });
    if (!(F >= 0 && F <= 1) || !finite) {
      const auto& v = sheets.voxel[s];
      throw NumericalError(
          fmt::format("stage '{}': sheet {} of voxel ({}, {}, {}) has lit fraction {} and {} diffuse lobe", stage, s,
                      v[0], v[1], v[2], F, finite ? "a finite" : "a non-finite"));
    }
  }
}

void requireFiniteLobes(const std::string& stage, const VoxelLobes& lobes) {
  const auto notFinite = [](float v) { return !std::isfinite(v); };
  const auto at = std::find_if(lobes.radiance.begin(), lobes.radiance.end(), notFinite);
  if (at != lobes.radiance.end()) {
    const auto i = static_cast<std::size_t>(at - lobes.radiance.begin());
    const std::size_t perVoxel = lobes.channels * lobes.coefficients;
    const auto& v = lobes.voxels[i / perVoxel];
    throw NumericalError(
        fmt::format("stage '{}': the radiance lobe of voxel ({}, {}, {}), channel {}, coefficient {} "
                    "is {}",
                    stage, v[0], v[1], v[2], i % perVoxel / lobes.coefficients, i % lobes.coefficients, *at));
  }
  const auto area = std::find_if(lobes.area.begin(), lobes.area.end(), notFinite);
  if (area != lobes.area.end()) {
    const auto i = static_cast<std::size_t>(area - lobes.area.begin());
    const auto& v = lobes.voxels[i / lobes.coefficients];
    throw NumericalError(fmt::format("stage '{}': the projected-area lobe of voxel ({}, {}, {}), coefficient {} is {}",
                                     stage, v[0], v[1], v[2], i % lobes.coefficients, *area));
  }
}

}  // namespace plenoscene
