// What each target facet receives from the other facets, as a sparse matrix with one row
// per target: E_t = Σ_e weight_e · L(source_e → t), formulas (8)–(12). Both background
// estimators build one; every bounce then reuses it without tracing again.
//   exact pair sum: one entry per mutually visible pair, weight = π·F(dA_t → facet_s);
//   gathering:      one entry per ray that hits a facet's front, weight = π/K.
#pragma once

#include "core/huge_page_allocator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plenoscene {

struct TransportMatrix {
  std::vector<std::uint64_t> rowStart;  // facets + 1 entries
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> source;
  // sr (E in W m-2 nm-1 per L in W m-2 sr-1 nm-1): one per entry, or none when every
  // entry weighs `uniformWeight` (gathering: π/K), which saves 4 bytes an entry. Read
  // them through weightOf().
  std::vector<float, HugePageAllocator<float>> entryWeight;
  float uniformWeight = 0;
  int samplesPerRow = 0;  // gathering: K, so that each row's standard error can be estimated; 0: exact

  std::size_t rows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }
  std::size_t entries() const { return source.size(); }
  float weightOf(std::uint64_t entry) const { return entryWeight.empty() ? uniformWeight : entryWeight[entry]; }
  std::size_t bytes() const {
    return rowStart.size() * sizeof(std::uint64_t) + source.size() * sizeof(std::uint32_t) +
           entryWeight.size() * sizeof(float);
  }
};

}  // namespace plenoscene
