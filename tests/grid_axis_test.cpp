// GridAxis (atmosphere/grid_axis.h): the cell of a coordinate on even, uneven and periodic
// axes. Reference: a linear search over the nodes and the fraction (x − v_i)/(v_{i+1} − v_i)
// computed directly, at 20 001 coordinates per axis.
#include "atmosphere/grid_axis.h"
#include "core/units.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace plenoscene;

namespace {

// The cell by a linear search: i with v[i] ≤ x < v[i+1] (the last cell holds the end), x
// clamped to [v.front(), v.back()].
std::pair<std::size_t, double> searched(const std::vector<double>& v, double x) {
  x = std::min(std::max(x, v.front()), v.back());
  std::size_t i = 0;
  while (i + 2 < v.size() && v[i + 1] <= x) ++i;
  return {i, (x - v[i]) / (v[i + 1] - v[i])};
}

void checkAgainstSearch(const std::vector<double>& nodes, double from, double to) {
  const GridAxis axis(nodes, false);
  for (int k = 0; k <= 20000; ++k) {
    const double x = from + (to - from) * k / 20000;
    const auto [i, t] = searched(nodes, x);
    const GridAxis::Cell c = axis.cell(x);
    INFO("x = " << x);
    REQUIRE(c.lower == i);
    REQUIRE(c.upper == i + 1);
    REQUIRE(c.t == Approx(t).margin(1e-12));
  }
}

}  // namespace

TEST_CASE("GridAxis: evenly and unevenly spaced nodes, coordinates clamped at the ends", "[grid_axis]") {
  std::vector<double> even;
  for (int i = 0; i <= 36; ++i) even.push_back(radiansFromDegrees(2.5 * i));
  checkAgainstSearch(even, -0.1, 1.7);
  std::vector<double> withSunLine = even;  // the CIE sky's grid: a node inserted at the sun's zenith
  withSunLine.insert(withSunLine.begin() + 13, radiansFromDegrees(31.3));
  checkAgainstSearch(withSunLine, -0.1, 1.7);
  checkAgainstSearch({0, 0.01, 0.02, 0.5, 0.51, 1.5, 3.0}, -1, 4);  // clustered nodes, several per bin
}

TEST_CASE("GridAxis: a periodic axis wraps its last cell to the first node plus 2 pi", "[grid_axis]") {
  // Nodes 10°, 100°, 190°, 280°: the wrap cell runs from 280° to 370°.
  const std::vector<double> nodes{radiansFromDegrees(10), radiansFromDegrees(100), radiansFromDegrees(190),
                                  radiansFromDegrees(280)};
  const GridAxis axis(nodes, true);
  const GridAxis::Cell wrapAbove = axis.cell(radiansFromDegrees(325));  // 45° into the 90° wrap cell
  CHECK(wrapAbove.lower == 3);
  CHECK(wrapAbove.upper == 0);
  CHECK(wrapAbove.t == Approx(0.5).margin(1e-12));
  const GridAxis::Cell wrapBelow = axis.cell(radiansFromDegrees(1));  // 81° into it
  CHECK(wrapBelow.lower == 3);
  CHECK(wrapBelow.t == Approx(0.9).margin(1e-12));
  const GridAxis::Cell fromAtan2 = axis.cell(radiansFromDegrees(-35));  // atan2's range: 325°
  CHECK(fromAtan2.lower == 3);
  CHECK(fromAtan2.t == Approx(0.5).margin(1e-12));
  const GridAxis::Cell inside = axis.cell(radiansFromDegrees(130));
  CHECK(inside.lower == 1);
  CHECK(inside.upper == 2);
  CHECK(inside.t == Approx(30.0 / 90).margin(1e-12));
}

TEST_CASE("GridAxis: an uneven periodic axis against a search over its nodes and the wrap", "[grid_axis]") {
  // Reference: the nodes extended by the first + 2π, the coordinate taken into [first,
  // first + 2π), a linear search; the wrap cell's upper node is node 0. Coordinates at every
  // node, just below it, and over atan2's range and [0, 2π).
  const std::vector<double> nodes{0.3, 0.35, 1.0, 2.9, 3.0, 4.4, 6.0};
  const GridAxis axis(nodes, true);
  std::vector<double> extended = nodes;
  extended.push_back(nodes.front() + 2 * kPi);
  std::vector<double> xs;
  for (double v : nodes) {
    xs.insert(xs.end(), {v, std::nextafter(v, -1.0)});
    if (v > kPi) xs.push_back(v - 2 * kPi);  // the same direction as atan2 gives it
  }
  for (int k = 0; k <= 20000; ++k) xs.push_back(-kPi + 3 * kPi * k / 20000 * (1 - 1e-12));
  for (double x : xs) {
    double inRange = x < 0 ? x + 2 * kPi : x;
    if (inRange < nodes.front()) inRange += 2 * kPi;
    const auto [i, t] = searched(extended, inRange);
    const GridAxis::Cell c = axis.cell(x);
    INFO("x = " << x);
    REQUIRE(c.lower == i);
    REQUIRE(c.upper == (i + 1) % nodes.size());
    REQUIRE(c.t == Approx(t).margin(1e-12));
  }
}

TEST_CASE("GridAxis: a single node is one cell of zero width", "[grid_axis]") {
  const GridAxis flat({0.0}, false), ring({1.0}, true);
  for (double x : {-1.0, 0.0, 2.0}) {
    CHECK(flat.cell(x).lower == 0);
    CHECK(flat.cell(x).upper == 0);
    CHECK(flat.cell(x).t == 0);
    CHECK(ring.cell(x).lower == 0);
    CHECK(ring.cell(x).upper == 0);
  }
}
