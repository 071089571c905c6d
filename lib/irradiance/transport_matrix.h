// What each target facet receives from the other facets, as a sparse matrix with one row
// per target: E_t = Σ_e weight_e · L(source_e → t), formulas (8)–(12). Both background
// estimators build one; every bounce then reuses it without tracing again.
//   exact pair sum: one entry per mutually visible pair, weight = π·F(dA_t → facet_s);
//   gathering:      one entry per ray that hits a facet's front, weight = π/K_t.
#pragma once

#include "core/huge_page_allocator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plenoscene {

struct TransportMatrix {
  std::vector<std::uint64_t> rowStart;  // facets + 1 entries
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> source;
  // sr (E in W m-2 nm-1 per L in W m-2 sr-1 nm-1): one per entry (exact), or one per row
  // (gathering: π/K_t for the K_t rays of row t), which saves 4 bytes an entry. Read them
  // through weightOf().
  std::vector<float, HugePageAllocator<float>> entryWeight;
  std::vector<float> rowWeight;
  // Gathering: the rays K_t of each row, so that its standard error can be estimated (rays
  // that hit nothing are samples of value 0); empty: exact.
  std::vector<std::uint32_t> raysOfRow;

  std::size_t rows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }
  std::size_t entries() const { return source.size(); }
  float weightOf(std::size_t row, std::uint64_t entry) const {
    return entryWeight.empty() ? rowWeight[row] : entryWeight[entry];
  }
  std::size_t bytes() const {
    return rowStart.size() * sizeof(std::uint64_t) + source.size() * sizeof(std::uint32_t) +
           entryWeight.size() * sizeof(float) + rowWeight.size() * sizeof(float) +
           raysOfRow.size() * sizeof(std::uint32_t);
  }
};

}  // namespace plenoscene
