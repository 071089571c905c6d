// The planner's geometric bounds (trace/occluder_bounds.h) against brute force: every
// facet with a vertex above a facet's plane lies in one of the boxes found for it, rays
// the boxes rule out are unoccluded when traced, and the projected solid angle bound is at
// least the exact view factor of a sphere (Howell B-21).
#include "core/units.h"
#include "scene_fixtures.h"
#include "trace/occluder_bounds.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

bool inside(const Vec3f& p, const Box3f& b) {
  return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z;
}

// A ground, a sphere above it and a tilted wall: planes that cut through each other.
Scene mixedScene() {
  json d = baseScene();
  d["geometry"] = {rectangle(6, 6, 288), sphere(1, 120, {0.5, -0.5, 2.5}),
                   rectangle(3, 2, 24, {-2, 1, 1}, {70, 0, 25})};
  return makeScene(d);
}

}  // namespace

TEST_CASE("Occluder bounds: a flat ground has nothing above any facet", "[occluder_bounds]") {
  json d = baseScene();
  d["geometry"] = json::array({rectangle(10, 10, 5000, {1000, -2000, 0})});  // far from the origin: float rounding
  const Scene s = makeScene(d);
  const OccluderBounds bounds(s.mesh, s.facets);
  // Reference: coplanar facets, so no vertex lies above any facet's plane.
  for (std::size_t f = 0; f < s.facets.size(); ++f) REQUIRE(bounds.above(f).empty());
}

TEST_CASE("Occluder bounds: every facet above a facet's plane lies in its boxes", "[occluder_bounds]") {
  const Scene s = mixedScene();
  const OccluderBounds bounds(s.mesh, s.facets);
  // Reference: brute force over all facets and their vertices; a facet counts as above when
  // a vertex lies 1e-4 m above the plane (the planner's margin is far smaller, so it must
  // keep at least these).
  // Both the precise search and the coarse one (larger boxes, never fewer facets), and the
  // exact yes/no search.
  const int budget = GENERATE(OccluderBounds::kPreciseBudget, OccluderBounds::kCoarseBudget);
  CAPTURE(budget);
  std::size_t open = 0, checked = 0;
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    const OccluderSet set = bounds.above(f, budget);
    open += set.empty();
    if (budget == OccluderBounds::kPreciseBudget) REQUIRE(bounds.anyAbove(f) == !set.empty());
    const Vec3f c = s.facets.centroid_m[f], n = s.facets.normal[f];
    for (std::size_t g = 0; g < s.facets.size(); ++g) {
      bool above = false;
      for (std::uint32_t v : s.mesh.triangles[g]) above = above || ((s.mesh.vertices_m[v] - c) ^ n) > 1e-4f;
      if (!above) continue;
      ++checked;
      REQUIRE(bounds.anyAbove(f));
      for (std::uint32_t v : s.mesh.triangles[g]) {
        bool contained = false;
        for (int i = 0; i < set.size(); ++i) contained = contained || inside(s.mesh.vertices_m[v], set.box(i));
        CAPTURE(f, g, v);
        REQUIRE(contained);
      }
    }
    REQUIRE(set.size() <= OccluderSet::kMaxBoxes);
  }
  CHECK(checked > 0);
  // The sphere's upper facets: nothing above them (the coarse search keeps whole straddling
  // subtrees, so it may find none open).
  if (budget == OccluderBounds::kPreciseBudget) CHECK(open > 0);
}

TEST_CASE("Occluder bounds: rays the boxes rule out are unoccluded when traced", "[occluder_bounds]") {
  const Scene s = mixedScene();
  const OccluderBounds bounds(s.mesh, s.facets);
  const RayTracer tracer(s.mesh, s.facets);
  // Reference: Embree on the same rays. Random directions of each facet's upper hemisphere.
  std::mt19937 random(7);
  std::normal_distribution<float> gauss;
  // Three tests: the precise boxes, the coarse ones, and the single-ray descent of the
  // hierarchy, whose facet boxes lie inside the precise boxes: it rules out at least as
  // many rays.
  std::size_t ruledOut = 0, ruledOutCoarse = 0, ruledOutByDescent = 0, blocked = 0;
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    const OccluderSet set = bounds.above(f), coarse = bounds.above(f, OccluderBounds::kCoarseBudget);
    const Vec3f origin = rayOriginAbove(s.facets, f);
    for (int k = 0; k < 64; ++k) {
      Vec3f d(gauss(random), gauss(random), gauss(random));
      d.normalize();
      if ((d ^ s.facets.normal[f]) <= 0) d = -d;
      std::uint8_t occluded = 0;
      tracer.occludedFromPoint(origin, &d, 1, INFINITY, &occluded);
      blocked += occluded;
      CAPTURE(f, d.x, d.y, d.z);
      const bool byBoxes = set.mayBlock(origin, d), byCoarse = coarse.mayBlock(origin, d);
      const bool byDescent = bounds.mayBlock(f, origin, d);
      REQUIRE((occluded == 0 || (byBoxes && byCoarse && byDescent)));
      ruledOut += !byBoxes, ruledOutCoarse += !byCoarse, ruledOutByDescent += !byDescent;
    }
  }
  CHECK(ruledOutCoarse > 0);
  CHECK(ruledOutByDescent >= ruledOut);
  CHECK(blocked > 0);
}

TEST_CASE("Occluder bounds: the bounding cones hold every ray the boxes may block", "[occluder_bounds]") {
  const Scene s = mixedScene();
  const OccluderBounds bounds(s.mesh, s.facets);
  // Reference: the boxes' own slab test on random directions of each facet's hemisphere;
  // and the cones must rule rays out too (they are not the whole hemisphere).
  std::mt19937 random(11);
  std::normal_distribution<double> gauss;
  std::size_t mayBlock = 0, outsideCones = 0;
  for (std::size_t f = 0; f < s.facets.size(); ++f) {
    const OccluderSet set = bounds.above(f);
    const Vec3f origin = rayOriginAbove(s.facets, f);
    DirectionCone cones[RayFilter::kMaxCones];
    const int count = set.boundingCones(origin, cones);
    if (set.empty()) REQUIRE(count == 0);
    if (count < 0) continue;
    for (int k = 0; k < 64; ++k) {
      Vec3d d(gauss(random), gauss(random), gauss(random));
      d.normalize();
      if ((d ^ toDouble(s.facets.normal[f])) <= 0) d = -d;
      bool inCone = false;
      for (int c = 0; c < count; ++c) inCone = inCone || (d ^ cones[c].axis) >= cones[c].cosHalf;
      const bool blocks = set.mayBlock(origin, toFloat(d));
      CAPTURE(f, d.x, d.y, d.z);
      REQUIRE((!blocks || inCone));
      mayBlock += blocks, outsideCones += !inCone;
    }
  }
  CHECK(mayBlock > 0);
  CHECK(outsideCones > 0);
}

TEST_CASE("Occluder bounds: the projected solid angle bound holds the view factor of a sphere", "[occluder_bounds]") {
  // Howell B-21: a differential element facing a sphere of radius R at distance h from its
  // centre sees it with F = (R/h)²; π F is the projected solid angle.
  json d = baseScene();
  d["geometry"] = {rectangle(1, 1, 2), sphere(2, 2400, {0, 0, 12})};
  const Scene s = makeScene(d);
  const OccluderBounds bounds(s.mesh, s.facets);
  const OccluderSet set = bounds.above(0);
  REQUIRE(set.size() == 1);
  const Vec3f c = s.facets.centroid_m[0];
  const double bound = set.projectedSolidAngleBound(Vec3d(c.x, c.y, c.z), Vec3d(0, 0, 1));
  const double exact = kPi * std::pow(2.0 / std::hypot(12.0, std::hypot(c.x, c.y)), 2);
  CAPTURE(bound, exact);
  CHECK(bound >= exact);
  CHECK(bound <= 4 * exact);  // the box's bounding sphere has radius 2√3, not 2
}
