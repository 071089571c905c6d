// One progress line for a whole run on stderr: the step running, its own share done, the
// run's share done and the time left. The run is a list of steps, each with its expected
// work in ray equivalents (a traced ray counts one; work that traces none is converted by
// the step's own rule, see Stage::expectedWork). The time left is the work still to do
// times the seconds per unit measured on the work done so far, so it corrects itself as
// the run goes. Silent for the first two seconds, like Progress.
//
// Thread safety: one RunProgress per run, made and stepped on the caller's thread; a
// Progress made while a step runs forwards its share from any thread (Progress::add).
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace plenoscene {

class RunProgress {
 public:
  struct Step {
    std::string name;
    double work;  // expected, ray equivalents (> 0)
  };

  RunProgress(std::vector<Step> steps, bool enabled);
  ~RunProgress();  // prints the run's final line if anything was printed
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;

  // Marks the step `name` as running (the steps finished so far count as done), with its
  // expected work revised to `work` when that is given (>= 0); a name not in the list runs
  // as a step of no planned work.
  void begin(const std::string& name, double work = -1);
  // The running step's own share done, in [0, 1] (from the step's Progress).
  void stepFraction(double fraction);
  // The running step is done; `work`, when given (>= 0), is the work it turned out to take
  // (the rays it traced), which then sets the pace for the steps still to run.
  void end(double work = -1);

  // Blanks the line, so that a message printed next (a warning) starts at its beginning.
  void clearLine();

  // Told the running step's name and the run's share done, in [0, 1], when a step begins
  // and ends and whenever the step reports its share (at most every 0.1 s), on the thread
  // that reports. It may throw to stop the run: the exception leaves the step.
  using Listener = std::function<void(const std::string& step, double runFraction)>;
  void listen(Listener listener) { listener_ = std::move(listener); }

  // The run whose step is running on this process, or nullptr.
  static RunProgress* current();

  // The share of the run's expected work done, and the seconds left at the pace so far
  // (`elapsed_s` for that work; negative before any work is done).
  double fractionDone() const;
  double secondsLeft(double elapsed_s) const;

  // "run 42%, about 12 s left".
  static std::string summary(double runFraction, double secondsLeft);
  // ", about 12 s left" (or min, h); empty when `fraction` done is too small for a pace.
  static std::string timeLeft(double fraction, double secondsLeft);

 private:
  using Clock = std::chrono::steady_clock;
  void print();
  double doneWork() const;

  std::vector<Step> steps_;
  double totalWork_ = 0;
  bool enabled_;
  std::size_t running_ = 0;  // index into steps_, or steps_.size() for an unplanned step
  std::string runningName_;
  double finishedWork_ = 0;
  double stepFraction_ = 0;  // of the running step
  Clock::time_point start_;
  Clock::time_point nextPrint_;
  std::mutex printing_;
  bool printed_ = false;
  Listener listener_;
};

}  // namespace plenoscene
