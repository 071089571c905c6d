// Where geometry can block a ray that leaves a facet: the effects planner's geometric test
// (docs/design.md, "The effects planner").
//
// A ray leaves facet f from rayOriginAbove(f), a height δ above f's plane, into f's upper
// hemisphere, so it stays at least δ above that plane: it can meet only facets with a
// vertex above the plane. `OccluderBounds` finds, for any facet, a few axis-aligned boxes
// that hold every such facet (a vertex counts as above when it lies more than δ/4 above
// the plane, so coplanar neighbours, within float rounding, do not). A ray that meets none
// of the boxes meets no geometry: tracing it would find it unoccluded, and skipping it
// changes nothing. A facet with no box has an empty upper hemisphere: it casts no ray that
// can hit anything, sees no other facet and is seen by none from its front.
//
// The boxes come from a bounding-volume hierarchy over the facets (midpoint splits, four
// facets a leaf): subtrees wholly above the plane count as one box, subtrees wholly on or
// below it are skipped, straddling ones are opened down to their facets, within a budget
// of node visits past which a straddling subtree counts whole. A single ray (the sun's)
// is tested against the hierarchy itself, which is tighter than the merged boxes. At most kMaxBoxes are kept;
// a further box merges into the one it enlarges least. Everything errs on the side of
// "may block": boxes are padded for float rounding.
#pragma once

#include "core/direction.h"
#include "scene/facet_table.h"
#include "trace/ray_filter.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

struct Box3f {
  Vec3f lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};

  bool empty() const { return lo.x > hi.x; }
  void extend(const Vec3f& p);
  void extend(const Box3f& b);
  double halfArea() const;  // half the surface area, for merging
};

// The boxes that hold every facet lying above one facet's plane.
class OccluderSet {
 public:
  static constexpr int kMaxBoxes = 4;

  bool empty() const { return count_ == 0; }
  int size() const { return count_; }
  const Box3f& box(int i) const { return boxes_[i]; }
  void add(const Box3f& box);

  // False only when the ray from `origin` along `direction` (t > 0) meets none of the boxes.
  bool mayBlock(const Vec3f& origin, const Vec3f& direction) const {
    std::uint8_t blocked = 0;
    mayBlock(origin, &direction, 1, &blocked);
    return blocked;
  }
  // The same for many rays from one origin: blocked[k] = 0 only when ray k meets no box.
  // Returns the number of rays that may be blocked.
  std::size_t mayBlock(const Vec3f& origin, const Vec3f* directions, std::size_t count, std::uint8_t* blocked) const;

  // Cones from `origin` holding every ray that meets a box (each box by its bounding
  // sphere, widened by 1e-6 rad for float rays): returns how many, or -1 when `origin`
  // may lie inside a sphere.
  int boundingCones(const Vec3f& origin, DirectionCone* cones) const;

  // An upper bound (sr) of ∫ cos θ dω over the directions from `point` of the upper
  // hemisphere of `normal` that meet a box (each box by its bounding sphere), at most π:
  // π times the largest form-factor sum from `point` to the facets above its plane.
  double projectedSolidAngleBound(const Vec3d& point, const Vec3d& normal) const;

 private:
  int count_ = 0;
  Box3f boxes_[kMaxBoxes];
};

// Shared read-only: `above` may be called from many threads at once.
class OccluderBounds {
 public:
  OccluderBounds(const LocalMesh& mesh, const FacetTable& facets);

  // Node visits of a search before straddling subtrees count whole: the default resolves
  // a sphere's sides against the ground; a coarse search is a quick, looser superset.
  static constexpr int kPreciseBudget = 256;
  static constexpr int kCoarseBudget = 16;

  // The boxes of the facets above facet f's plane; empty for a degenerate facet. A smaller
  // budget gives larger boxes (a superset of the same facets), never fewer.
  OccluderSet above(std::size_t f, int visitBudget = kPreciseBudget) const;

  // Whether any facet lies above f's plane (exact, no budget; stops at the first found).
  bool anyAbove(std::size_t f) const;

  // False only when the ray from `origin` along `direction` (t > 0) meets the box of no
  // facet above f's plane, each box widened by `widen_m` on every side: the hierarchy is
  // descended along the ray down to each facet's own box, within kPreciseBudget visits past
  // which the answer is true.
  bool mayBlock(std::size_t f, const Vec3f& origin, const Vec3f& direction, float widen_m = 0) const;

  // The same for the rays from every point of facet f, `origin` being its raised centroid:
  // a ray from a point p with |p − c| ≤ r meets a box B only if the ray from c meets B
  // widened by r (the cube of half-side r holds p − c), r the facet's radius about its
  // centroid. False proves the whole facet unshadowed along `direction`.
  bool mayShadowAnyPoint(std::size_t f, const Vec3f& origin, const Vec3f& direction) const;

  // The largest distance from facet f's centroid to its vertices, m.
  float radiusAboutCentroid(std::size_t f) const;

  std::size_t nodes() const { return nodes_.size(); }
  std::size_t bytes() const;

 private:
  struct Node {
    Box3f box;
    std::uint32_t first;  // inner node: index of the left child (the right one follows); leaf: first facet
    std::uint32_t count;  // leaf: number of facets (> 0); inner node: 0
  };
  const LocalMesh& mesh_;
  const FacetTable& facets_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> facetOrder_;  // facet ids, leaf by leaf
};

}  // namespace plenoscene
