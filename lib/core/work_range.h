// A contiguous range of a stage's work items (facets, voxels, suns): [begin, end).
// Stages compute on a range of a replicated scene and write into the caller's arrays, so
// a run can hand different ranges to different processes or passes.
#pragma once

#include <cstddef>

namespace plenoscene {

struct WorkRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  static WorkRange all(std::size_t count) { return {0, count}; }
  // Every item, however many there are (clip it with clippedTo).
  static constexpr WorkRange everything() { return {0, static_cast<std::size_t>(-1)}; }
  WorkRange clippedTo(std::size_t count) const { return {begin < count ? begin : count, end < count ? end : count}; }
  std::size_t size() const { return end > begin ? end - begin : 0; }
  bool empty() const { return size() == 0; }
  bool contains(std::size_t item) const { return item >= begin && item < end; }
};

}  // namespace plenoscene
