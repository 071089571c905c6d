#include "trace/occluder_bounds.h"

#include "core/units.h"
#include "trace/ray_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kStackDepth = 128;

float largestMagnitude(const Vec3f& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// A box relative to a ray origin, padded by a millionth of the coordinates' magnitude: far
// more than float rounding moves a hit in Embree's watertight test or a distance in the
// slab test below (both relative errors of about 1e-7 over the scene's extent).
struct RelativeBox {
  float lo[3], hi[3];
};

RelativeBox relativeTo(const Vec3f& origin, const Box3f& box, float widen = 0) {
  const float pad = 1e-6f * (largestMagnitude(origin) + std::max(largestMagnitude(box.lo), largestMagnitude(box.hi))) +
                    1e-12f + widen;
  RelativeBox r;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = box.lo[a] - origin[a] - pad;
    r.hi[a] = box.hi[a] - origin[a] + pad;
  }
  return r;
}

// Slab test of the ray t·d, t > 0, against a box relative to its origin, with the inverse
// direction. A zero component was replaced by 1e-30 before inverting: finite products, no
// NaN, and the slab then holds the ray for all t or none, as it should.
bool meets(const RelativeBox& b, const float inverse[3]) {
  float tNear = 0, tFar = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float t1 = b.lo[a] * inverse[a], t2 = b.hi[a] * inverse[a];
    tNear = std::max(tNear, std::min(t1, t2));
    tFar = std::min(tFar, std::max(t1, t2));
  }
  return tNear <= tFar;
}

// ∫ max(0, cos θ) dω over a spherical cap of half-angle α whose axis makes angle β with the
// normal: exactly π sin²α cos β when the cap lies above the horizon; otherwise at most the
// cap's solid angle times the largest cosine in it.
double capProjectedSolidAngleBound(double sinAlpha, double cosBeta) {
  const double alpha = std::asin(std::min(1.0, sinAlpha));
  const double beta = std::acos(std::clamp(cosBeta, -1.0, 1.0));
  if (beta + alpha <= kPi / 2) return kPi * sinAlpha * sinAlpha * cosBeta;
  if (beta - alpha >= kPi / 2) return 0;
  return 2 * kPi * (1 - std::cos(alpha)) * std::cos(std::max(0.0, beta - alpha));
}

// Facet f's plane, raised by the margin: a point counts as above it beyond the margin.
struct RaisedPlane {
  Vec3d point, normal;
  double margin;

  RaisedPlane(const FacetTable& facets, std::size_t f)
      : point(toDouble(facets.centroid_m[f])), normal(toDouble(facets.normal[f])) {
    // δ: the height of the facet's ray origin above its plane; a quarter of it is the margin.
    margin = 0.25 * ((toDouble(rayOriginAbove(facets, f)) - point) ^ normal);
  }
  bool above(const Vec3f& p) const { return ((toDouble(p) - point) ^ normal) > margin; }
  // -1: the box lies wholly on or below the plane; 1: wholly above; 0: it straddles.
  int side(const Box3f& box) const {
    const Vec3d lo = toDouble(box.lo), hi = toDouble(box.hi);
    const Vec3d half = 0.5 * (hi - lo);
    const double centre = (0.5 * (lo + hi) - point) ^ normal;
    const double reach = std::abs(normal.x) * half.x + std::abs(normal.y) * half.y + std::abs(normal.z) * half.z;
    if (centre + reach <= margin) return -1;
    return centre - reach > margin ? 1 : 0;
  }
};

// Whether a triangle has a vertex above the plane; if so, its box is added to *box.
bool triangleAbove(const RaisedPlane& plane, const LocalMesh& mesh, std::uint32_t facet, Box3f* box) {
  const auto& triangle = mesh.triangles[facet];
  const Vec3f& a = mesh.vertices_m[triangle[0]];
  const Vec3f& b = mesh.vertices_m[triangle[1]];
  const Vec3f& d = mesh.vertices_m[triangle[2]];
  if (!plane.above(a) && !plane.above(b) && !plane.above(d)) return false;
  box->extend(a), box->extend(b), box->extend(d);
  return true;
}

}  // namespace

void Box3f::extend(const Vec3f& p) {
  lo = Vec3f(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
  hi = Vec3f(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
}

void Box3f::extend(const Box3f& b) {
  if (b.empty()) return;
  extend(b.lo);
  extend(b.hi);
}

double Box3f::halfArea() const {
  if (empty()) return 0;
  const Vec3d e = toDouble(hi - lo);
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

void OccluderSet::add(const Box3f& box) {
  if (count_ < kMaxBoxes) {
    boxes_[count_++] = box;
    return;
  }
  int best = 0;
  double bestGrowth = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count_; ++i) {
    Box3f merged = boxes_[i];
    merged.extend(box);
    const double growth = merged.halfArea() - boxes_[i].halfArea();
    if (growth < bestGrowth) bestGrowth = growth, best = i;
  }
  boxes_[best].extend(box);
}

std::size_t OccluderSet::mayBlock(const Vec3f& origin, const Vec3f* directions, std::size_t count,
                                  std::uint8_t* blocked) const {
  RelativeBox boxes[kMaxBoxes];
  for (int i = 0; i < count_; ++i) boxes[i] = relativeTo(origin, boxes_[i]);
  std::size_t total = 0;
  for (std::size_t k = 0; k < count; ++k) {
    float inverse[3];
    for (int a = 0; a < 3; ++a) inverse[a] = 1.f / (directions[k][a] != 0 ? directions[k][a] : 1e-30f);
    bool any = false;
    for (int i = 0; i < count_ && !any; ++i) any = meets(boxes[i], inverse);
    blocked[k] = any;
    total += any;
  }
  return total;
}

static_assert(OccluderSet::kMaxBoxes <= RayFilter::kMaxCones);

int OccluderSet::boundingCones(const Vec3f& origin, DirectionCone* cones) const {
  constexpr double kMargin = 1e-6;  // rad: float rays, rounded boxes
  for (int i = 0; i < count_; ++i) {
    const Vec3d lo = toDouble(boxes_[i].lo), hi = toDouble(boxes_[i].hi);
    const double radius = 0.5 * (hi - lo).length() * (1 + 1e-6) + 1e-9;
    const Vec3d towardCentre = 0.5 * (lo + hi) - toDouble(origin);
    const double distance = towardCentre.length();
    if (distance <= radius) return -1;
    const double half = std::asin(radius / distance) + kMargin;
    if (half >= kPi) return -1;
    cones[i] = {towardCentre / distance, std::cos(half), std::sin(half)};
  }
  return count_;
}

double OccluderSet::projectedSolidAngleBound(const Vec3d& point, const Vec3d& normal) const {
  double bound = 0;
  for (int i = 0; i < count_; ++i) {
    const Vec3d lo = toDouble(boxes_[i].lo), hi = toDouble(boxes_[i].hi);
    const double radius = 0.5 * (hi - lo).length() * (1 + 1e-6) + 1e-12;  // the box's bounding sphere
    const Vec3d towardCentre = 0.5 * (lo + hi) - point;
    const double distance = towardCentre.length();
    if (distance <= radius) return kPi;  // the point may lie inside: anything is possible
    bound += capProjectedSolidAngleBound(radius / distance, (towardCentre ^ normal) / distance);
  }
  return std::min(bound, kPi);
}

OccluderBounds::OccluderBounds(const LocalMesh& mesh, const FacetTable& facets) : mesh_(mesh), facets_(facets) {
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets.valid[f]) facetOrder_.push_back(static_cast<std::uint32_t>(f));
  }
  if (facetOrder_.empty()) return;
  struct Task {
    std::uint32_t node, begin, end;
  };
  std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(facetOrder_.size())}};
  nodes_.push_back({});
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Box3f box, centroids;
    for (std::uint32_t i = task.begin; i < task.end; ++i) {
      const std::uint32_t f = facetOrder_[i];
      for (std::uint32_t v : mesh.triangles[f]) box.extend(mesh.vertices_m[v]);
      centroids.extend(facets.centroid_m[f]);
    }
    nodes_[task.node].box = box;
    if (task.end - task.begin <= kLeafSize) {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = task.end - task.begin;
      continue;
    }
    // Split at the middle of the centroids' longest axis; at the median when that leaves a side empty.
    const Vec3f extent = centroids.hi - centroids.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const float middle = 0.5f * (centroids.lo[axis] + centroids.hi[axis]);
    const auto begin = facetOrder_.begin() + task.begin, end = facetOrder_.begin() + task.end;
    auto split = std::partition(begin, end, [&](std::uint32_t f) { return facets.centroid_m[f][axis] < middle; });
    if (split == begin || split == end) {
      split = begin + (end - begin) / 2;
      std::nth_element(begin, split, end, [&](std::uint32_t a, std::uint32_t b) {
        return facets.centroid_m[a][axis] < facets.centroid_m[b][axis];
      });
    }
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    const auto at = static_cast<std::uint32_t>(split - facetOrder_.begin());
    tasks.push_back({left, task.begin, at});
    tasks.push_back({left + 1, at, task.end});
  }
}

std::size_t OccluderBounds::bytes() const {
  return nodes_.size() * sizeof(Node) + facetOrder_.size() * sizeof(std::uint32_t);
}

OccluderSet OccluderBounds::above(std::size_t f, int visitBudget) const {
  OccluderSet set;
  if (!facets_.valid[f] || nodes_.empty()) return set;
  const RaisedPlane plane(facets_, f);
  std::uint32_t stack[kStackDepth];
  int depth = 0, visits = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    const int side = plane.side(node.box);
    if (side < 0) continue;
    if (side > 0 || ++visits > visitBudget || (node.count == 0 && depth + 2 > kStackDepth)) {
      set.add(node.box);  // wholly above, or opened no further: the whole box counts
      continue;
    }
    if (node.count == 0) {
      stack[depth++] = node.first;
      stack[depth++] = node.first + 1;
      continue;
    }
    Box3f part;
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
      triangleAbove(plane, mesh_, facetOrder_[i], &part);
    if (!part.empty()) set.add(part);
  }
  return set;
}

bool OccluderBounds::anyAbove(std::size_t f) const {
  if (!facets_.valid[f] || nodes_.empty()) return false;
  const RaisedPlane plane(facets_, f);
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    const int side = plane.side(node.box);
    if (side > 0) return true;
    if (side < 0) continue;
    if (node.count == 0) {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
      continue;
    }
    Box3f box;
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      if (triangleAbove(plane, mesh_, facetOrder_[i], &box)) return true;
    }
  }
  return false;
}

bool OccluderBounds::mayBlock(std::size_t f, const Vec3f& origin, const Vec3f& direction, float widen_m) const {
  if (!facets_.valid[f] || nodes_.empty()) return false;
  const RaisedPlane plane(facets_, f);
  float inverse[3];
  for (int a = 0; a < 3; ++a) inverse[a] = 1.f / (direction[a] != 0 ? direction[a] : 1e-30f);
  const auto meetsRay = [&](const Box3f& box) { return meets(relativeTo(origin, box, widen_m), inverse); };
  std::uint32_t stack[kStackDepth];
  int depth = 0, visits = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (plane.side(node.box) < 0 || !meetsRay(node.box)) continue;
    if (++visits > kPreciseBudget || (node.count == 0 && depth + 2 > kStackDepth)) return true;
    if (node.count == 0) {
      stack[depth++] = node.first;
      stack[depth++] = node.first + 1;
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      Box3f box;
      if (triangleAbove(plane, mesh_, facetOrder_[i], &box) && meetsRay(box)) return true;
    }
  }
  return false;
}

float OccluderBounds::radiusAboutCentroid(std::size_t f) const {
  float radius = 0;
  for (const std::uint32_t v : mesh_.triangles[f]) {
    radius = std::max(radius, (mesh_.vertices_m[v] - facets_.centroid_m[f]).length());
  }
  return radius;
}

bool OccluderBounds::mayShadowAnyPoint(std::size_t f, const Vec3f& origin, const Vec3f& direction) const {
  return mayBlock(f, origin, direction, radiusAboutCentroid(f));
}

}  // namespace plenoscene
