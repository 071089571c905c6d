// A per-facet spectral quantity: values[facet · channels + channel], wavelengths innermost
// so that shading loops over channels are contiguous. Travels with its grid and unit.
#pragma once

#include "core/huge_page_allocator.h"
#include "core/spectral_grid.h"

#include <string>
#include <vector>

namespace plenoscene {

struct SpectralField {
  std::string name;       // symbol, e.g. "E_dir"
  std::string qualifier;  // after the channel in output names, e.g. "_30_120" in L_o_550nm_30_120
  std::string unit;       // e.g. "W m-2 nm-1"
  SpectralGrid grid;
  std::size_t facetCount = 0;
  std::vector<float, HugePageAllocator<float>> values;

  SpectralField() = default;
  SpectralField(std::string name_, std::string unit_, SpectralGrid grid_, std::size_t facets)
      : name(std::move(name_)), unit(std::move(unit_)), grid(std::move(grid_)), facetCount(facets),
        values(facets * grid.size(), 0.f) {}

  std::size_t channels() const { return grid.size(); }
  float* row(std::size_t facet) { return values.data() + facet * channels(); }
  const float* row(std::size_t facet) const { return values.data() + facet * channels(); }
  float at(std::size_t facet, std::size_t channel) const { return values[facet * channels() + channel]; }
};

}  // namespace plenoscene
