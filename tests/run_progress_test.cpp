// The whole run's progress line (core/run_progress.h): the share done is the expected work
// of the steps finished plus the running step's share of its own, over the sum; the time
// left is that pace times the work still to do. References: the arithmetic on the stated
// work units, worked by hand in each case.
#include "core/progress.h"
#include "core/run_progress.h"

#include <catch2/catch.hpp>

using namespace plenoscene;

TEST_CASE("run progress: finished steps and the running step's share make the run's share", "[progress]") {
  RunProgress run({{"a", 1}, {"b", 3}}, false);
  CHECK(run.fractionDone() == 0);
  CHECK(run.secondsLeft(1) < 0);  // no pace before any work
  run.begin("a");
  run.stepFraction(0.5);
  CHECK(run.fractionDone() == Approx(0.5 / 4));
  run.end();
  CHECK(run.fractionDone() == Approx(1.0 / 4));
  CHECK(run.secondsLeft(2) == Approx(2.0 / 1 * 3));  // 1 unit in 2 s, 3 units to do
  run.begin("b");
  run.stepFraction(0.5);
  CHECK(run.fractionDone() == Approx(2.5 / 4));
  CHECK(run.secondsLeft(5) == Approx(5 / 2.5 * 1.5));
}

TEST_CASE("run progress: revised work sets the pace of the rest", "[progress]") {
  RunProgress run({{"a", 1}, {"b", 3}}, false);
  run.begin("a", 2);  // the step's own estimate once it starts
  run.end(3);         // the rays it turned out to trace
  CHECK(run.fractionDone() == Approx(3.0 / 6));
  CHECK(run.secondsLeft(6) == Approx(6.0 / 3 * 3));
  run.begin("unplanned");  // a step not in the list moves nothing
  run.stepFraction(1);
  run.end();
  CHECK(run.fractionDone() == Approx(0.5));
}

TEST_CASE("run progress: a stage's Progress made during a step forwards its share", "[progress]") {
  RunProgress run({{"sky", 10}}, false);
  run.begin("sky");
  REQUIRE(RunProgress::current() == &run);
  {
    Progress stage("sky", 4);
    stage.add(1);  // the first add is forwarded at once
    CHECK(run.fractionDone() == Approx(0.25));
  }
  run.end();
  CHECK(RunProgress::current() == nullptr);
  CHECK(run.fractionDone() == Approx(1));
}

TEST_CASE("run progress: the line's wording", "[progress]") {
  CHECK(RunProgress::summary(0.42, 12.3) == "run 42%, about 12 s left");
  CHECK(RunProgress::summary(0.5, 600) == "run 50%, about 10 min left");
  CHECK(RunProgress::summary(0.1, 7200) == "run 10%, about 2.0 h left");
  CHECK(RunProgress::summary(0.005, 100) == "run 0%");  // too early for a pace
}
