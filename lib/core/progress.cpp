#include "core/progress.h"

#include <fmt/format.h>

#include <cstdio>

namespace plenoscene {

namespace {
constexpr std::int64_t kQuiet_ns = 2'000'000'000;
constexpr std::int64_t kInterval_ns = 500'000'000;
constexpr std::int64_t kRunInterval_ns = 100'000'000;  // the run's line has its own quiet time
}  // namespace

Progress::Progress(std::string stage, std::uint64_t total, bool enabled)
    : stage_(std::move(stage)), total_(total), enabled_(enabled), run_(RunProgress::current()), start_(Clock::now()),
      nextPrint_ns_(run_ ? 0 : kQuiet_ns) {}

Progress::~Progress() {
  if (printed_) {
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    fmt::print(stderr, "\r{:<79}\n", fmt::format("[{}] 100% ({:.1f} s)", stage_, seconds));
  }
}

void Progress::add(std::uint64_t done) {
  const std::uint64_t now_done = done_ += done;
  if (!enabled_) return;
  const std::int64_t elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start_).count();
  std::int64_t next = nextPrint_ns_.load();
  const std::int64_t interval = run_ ? kRunInterval_ns : kInterval_ns;
  if (elapsed < next || !nextPrint_ns_.compare_exchange_strong(next, elapsed + interval)) return;
  const double fraction = total_ ? static_cast<double>(now_done) / static_cast<double>(total_) : 1.0;
  if (run_) return run_->stepFraction(fraction);
  std::lock_guard<std::mutex> lock(printing_);
  printed_ = true;
  const double secondsLeft = fraction > 0 ? elapsed * 1e-9 * (1 - fraction) / fraction : -1;
  const std::string line =
      fmt::format("[{}] {:3.0f}%{}", stage_, 100 * fraction, RunProgress::timeLeft(fraction, secondsLeft));
  fmt::print(stderr, "\r{:<79}", line);  // padded over the longer line before it
  std::fflush(stderr);
}

}  // namespace plenoscene
