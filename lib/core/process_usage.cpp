#include "core/process_usage.h"

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace plenoscene {
namespace {

double statusField_MiB(const std::string& key) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.compare(0, key.size(), key) == 0 && line.size() > key.size() && line[key.size()] == ':') {
      return std::stod(line.substr(key.size() + 1)) / 1024.0;  // the kernel writes kB
    }
  }
  return 0;
}

}  // namespace

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double residentMemory_MiB() { return statusField_MiB("VmRSS"); }

double peakResidentMemory_MiB() { return statusField_MiB("VmHWM"); }

bool resetPeakResidentMemory() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5\n";
  return static_cast<bool>(clear.flush());
}

}  // namespace plenoscene
