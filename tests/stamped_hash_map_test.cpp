// core/stamped_hash_map.h against std::unordered_map (the reference) over random keys,
// overwrites and many clears, through the growth of the table.
#include "core/stamped_hash_map.h"

#include <catch2/catch.hpp>

#include <random>
#include <unordered_map>

using namespace plenoscene;

TEST_CASE("Stamped hash map: the same answers as std::unordered_map across clears", "[stamped_hash_map]") {
  std::mt19937_64 random(5);
  StampedHashMap<> map;
  std::unordered_map<std::uint64_t, std::uint32_t> reference, previous;
  for (int round = 0; round < 200; ++round) {
    map.clear();
    previous.swap(reference);
    reference.clear();
    const int inserts = 1 + static_cast<int>(random() % 3000);
    for (int k = 0; k < inserts; ++k) {
      const std::uint64_t key = random() % 4096 * 0x9e3779b97f4a7c15ull;  // repeats: overwrites
      const auto value = static_cast<std::uint32_t>(random());
      map.set(key, value);
      reference[key] = value;
    }
    REQUIRE(map.size() == reference.size());
    for (const auto& [key, value] : reference) {
      const std::uint32_t* found = map.find(key);
      REQUIRE(found != nullptr);
      REQUIRE(*found == value);
    }
    for (const auto& entry : previous) {  // the last round's keys are gone unless set again
      REQUIRE((map.find(entry.first) != nullptr) == (reference.count(entry.first) == 1));
    }
  }
}
