// Progress of a long stage on stderr: silent for the first two seconds, then a line at
// most every half second with the time left at its pace so far. Made while a step of a RunProgress runs, it forwards
// its share to that run's one line instead (core/run_progress.h). add() may be called from many threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "core/run_progress.h"

namespace plenoscene {

class Progress {
 public:
  Progress(std::string stage, std::uint64_t total, bool enabled = true);
  ~Progress();  // prints the final line if anything was printed
  void add(std::uint64_t done);

 private:
  using Clock = std::chrono::steady_clock;
  std::string stage_;
  std::uint64_t total_;
  bool enabled_;
  RunProgress* run_;  // the run this stage is a step of, or nullptr
  std::atomic<std::uint64_t> done_{0};
  Clock::time_point start_;
  std::atomic<std::int64_t> nextPrint_ns_;
  std::mutex printing_;
  bool printed_ = false;
};

}  // namespace plenoscene
