// Which of the sky quadrature's directions each facet sees the sky through (V of
// formula 4), one bit per facet and node, kept so that the outgoing radiance (13) can
// weight each sky direction by the BRF later without tracing again: 180 directions
// cost 24 bytes per facet.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct SkyVisibility {
  std::size_t directions = 0;
  std::size_t wordsPerFacet = 0;
  std::vector<std::uint64_t> bits;

  void resize(std::size_t facets, std::size_t directionCount) {
    directions = directionCount;
    wordsPerFacet = (directionCount + 63) / 64;
    bits.assign(facets * wordsPerFacet, 0);
  }
  void set(std::size_t facet, std::size_t direction) {
    bits[facet * wordsPerFacet + direction / 64] |= std::uint64_t{1} << (direction % 64);
  }
  void clear(std::size_t facet) {
    std::fill_n(bits.begin() + static_cast<std::ptrdiff_t>(facet * wordsPerFacet), wordsPerFacet, 0);
  }
  bool visible(std::size_t facet, std::size_t direction) const {
    return (bits[facet * wordsPerFacet + direction / 64] >> (direction % 64)) & 1;
  }
  std::size_t bytesPerFacet() const { return wordsPerFacet * sizeof(std::uint64_t); }
};

}  // namespace plenoscene
