// A map from 64-bit keys to 32-bit values for per-thread scratch that is emptied many times
// (once per facet): open addressing with linear probing, emptied in O(1) by starting a new
// generation, so emptying and refilling allocates nothing once the table has grown. `Hash`
// maps a key to a 64-bit slot number (taken modulo the table's size); a hash that keeps
// keys looked up together in nearby slots saves cache misses.
#pragma once

#include "core/split_mix.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace plenoscene {

struct SplitMixHash {
  std::uint64_t operator()(std::uint64_t key) const { return splitMix64Hash(key); }
};

template <typename Hash = SplitMixHash>
class StampedHashMap {
 public:
  void clear() {
    if (++generation_ == 0) {  // the stamps wrapped: forget them for real
      slots_.assign(slots_.size(), Slot{});
      generation_ = 1;
    }
    size_ = 0;
  }

  void set(std::uint64_t key, std::uint32_t value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& slot = slots_[slotOf(key)];
    if (slot.generation != generation_) {
      slot = {key, generation_, value};
      ++size_;
    } else {
      slot.value = value;
    }
  }

  // The value of `key`, or nullptr when it has none in this generation.
  const std::uint32_t* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Slot& slot = slots_[slotOf(key)];
    return slot.generation == generation_ ? &slot.value : nullptr;
  }

  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;  // 0: never used
    std::uint32_t value = 0;
  };

  // The slot holding `key` in this generation, or the free one where it would go.
  std::size_t slotOf(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = Hash{}(key) & mask;
    while (slots_[i].generation == generation_ && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  void grow() {
    std::vector<Slot> old(std::max<std::size_t>(64, 2 * slots_.size()));
    old.swap(slots_);
    const std::uint32_t live = generation_;
    size_ = 0;
    for (const Slot& slot : old) {
      if (slot.generation == live) set(slot.key, slot.value);
    }
  }

  std::vector<Slot> slots_;
  std::uint32_t generation_ = 1;
  std::size_t size_ = 0;
};

}  // namespace plenoscene
