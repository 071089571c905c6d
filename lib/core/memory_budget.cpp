#include "core/memory_budget.h"

#include "core/error.h"

#include <fmt/format.h>

#include <atomic>
#include <fstream>
#include <sstream>

namespace plenoscene {
namespace {

std::atomic<bool> enforced{true};
std::atomic<std::uint64_t> cap{0};

}  // namespace

std::uint64_t availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream words(line);
    std::string key;
    std::uint64_t kib = 0;
    if (words >> key >> kib && key == "MemAvailable:") return kib * 1024;
  }
  return 0;
}

void enforceMemoryBudget(bool enforce) { enforced = enforce; }

void capMemoryBudget(std::uint64_t bytes) { cap = bytes; }

void requireMemory(double bytes, const std::string& where, const std::string& what) {
  if (!enforced) return;
  std::uint64_t available = availableMemoryBytes();
  if (cap > 0 && (available == 0 || cap < available)) available = cap;
  if (available == 0 || bytes <= static_cast<double>(available)) return;
  throw InputError(fmt::format("{}: {} needs at least {:.3g} GB, more than the {:.3g} GB of memory available; "
                               "expected a smaller value (or pass --force to try anyway)",
                               where, what, bytes / 1e9, static_cast<double>(available) / 1e9));
}

}  // namespace plenoscene
