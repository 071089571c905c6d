#include "core/run_progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>

namespace plenoscene {

namespace {
constexpr auto kQuiet = std::chrono::seconds(2);
constexpr auto kInterval = std::chrono::milliseconds(500);

std::atomic<RunProgress*> running{nullptr};
}  // namespace

RunProgress::RunProgress(std::vector<Step> steps, bool enabled)
    : steps_(std::move(steps)), enabled_(enabled), running_(steps_.size()), start_(Clock::now()),
      nextPrint_(start_ + kQuiet) {
  for (const Step& s : steps_) totalWork_ += s.work;
}

RunProgress::~RunProgress() {
  RunProgress* self = this;
  running.compare_exchange_strong(self, nullptr);
  if (printed_ && std::uncaught_exceptions() > 0) {  // a failed run: no final line, the error follows
    fmt::print(stderr, "\n");
  } else if (printed_) {
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    fmt::print(stderr, "\r{:<79}\n", fmt::format("[run] 100% in {:.1f} s", seconds));
  }
}

RunProgress* RunProgress::current() { return running.load(); }

void RunProgress::begin(const std::string& name, double work) {
  {
    std::lock_guard<std::mutex> lock(printing_);
    const auto it = std::find_if(steps_.begin(), steps_.end(), [&](const Step& s) { return s.name == name; });
    running_ = static_cast<std::size_t>(it - steps_.begin());
    if (running_ < steps_.size() && work >= 0) {
      totalWork_ += work - steps_[running_].work;
      steps_[running_].work = work;
    }
    runningName_ = name;
  }
  running.store(this);
  stepFraction(0);
}

void RunProgress::end(double work) {
  std::unique_lock<std::mutex> lock(printing_);
  if (running_ < steps_.size()) {
    if (work >= 0) {
      totalWork_ += work - steps_[running_].work;
      steps_[running_].work = work;
    }
    finishedWork_ += steps_[running_].work;
    steps_[running_].work = 0;  // a step named twice counts once
  }
  running_ = steps_.size();
  stepFraction_ = 0;
  RunProgress* self = this;
  running.compare_exchange_strong(self, nullptr);
  const std::string step = runningName_;
  const double done = fractionDone();
  lock.unlock();
  if (listener_) listener_(step, done);
}

void RunProgress::clearLine() {
  std::lock_guard<std::mutex> lock(printing_);
  if (printed_) fmt::print(stderr, "\r{:<79}\r", "");
}

double RunProgress::doneWork() const {
  const double step = running_ < steps_.size() ? steps_[running_].work : 0;
  return finishedWork_ + stepFraction_ * step;
}

double RunProgress::fractionDone() const { return totalWork_ > 0 ? std::min(1.0, doneWork() / totalWork_) : 0; }

double RunProgress::secondsLeft(double elapsed_s) const {
  const double done = doneWork();
  return done > 0 ? elapsed_s / done * std::max(0.0, totalWork_ - done) : -1;
}

void RunProgress::stepFraction(double fraction) {
  std::unique_lock<std::mutex> lock(printing_);
  stepFraction_ = std::clamp(fraction, 0.0, 1.0);
  if (enabled_ && Clock::now() >= nextPrint_) {
    nextPrint_ = Clock::now() + kInterval;
    print();
  }
  if (!listener_) return;
  const std::string step = runningName_;
  const double done = fractionDone();
  lock.unlock();
  listener_(step, done);
}

std::string RunProgress::timeLeft(double fraction, double secondsLeft) {
  if (!(fraction > 0.01) || !(secondsLeft >= 0)) return "";
  if (secondsLeft < 90) return fmt::format(", about {:.0f} s left", secondsLeft);
  if (secondsLeft < 5400) return fmt::format(", about {:.0f} min left", secondsLeft / 60);
  return fmt::format(", about {:.1f} h left", secondsLeft / 3600);
}

std::string RunProgress::summary(double runFraction, double secondsLeft) {
  return fmt::format("run {:.0f}%", 100 * std::clamp(runFraction, 0.0, 1.0)) + timeLeft(runFraction, secondsLeft);
}

void RunProgress::print() {
  printed_ = true;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::string line =
      fmt::format("[{}] {}: {:.0f}%", summary(fractionDone(), secondsLeft(elapsed)), runningName_, 100 * stepFraction_);
  fmt::print(stderr, "\r{:<79}", line);  // padded over the longer line before it
  std::fflush(stderr);
}

}  // namespace plenoscene
