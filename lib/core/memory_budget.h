// Memory a step is about to allocate, checked against what the machine has, before the
// allocation: a value inside its documented range (2e9 facets, a 1e-6 m voxel, a 100 000²
// image) must stop at once with a clear error, not run for minutes and end in bad_alloc.
// Estimates are lower bounds of what the step needs; the check refuses when even the lower
// bound exceeds the memory available, unless the command line's --force turned it off.
#pragma once

#include <cstdint>
#include <string>

namespace plenoscene {

// MemAvailable of /proc/meminfo (free and reclaimable memory), in bytes; 0 if unknown.
std::uint64_t availableMemoryBytes();

// Off: requireMemory() never refuses (`--force`). Process-wide, like the thread cap.
void enforceMemoryBudget(bool enforce);

// The budget is the smaller of `bytes` and the memory available (0: no cap); for processes
// that share the machine with others, such as the fuzz targets.
void capMemoryBudget(std::uint64_t bytes);

// Throws InputError "<where>: <what> needs at least X GB, more than the Y GB available ..."
// when `bytes` exceeds the budget and the budget is enforced.
void requireMemory(double bytes, const std::string& where, const std::string& what);

}  // namespace plenoscene
