#include "trace/ray_filter.h"

namespace plenoscene {
namespace {

// Asks the filter which rays to trace; returns how many. When that is some but not all,
// the selected directions are gathered into scratch.directions.
std::size_t selectRays(const RayFilter& filter, std::size_t f, const Vec3f& origin, const Vec3f* directions,
                       std::size_t count, FilteredRays& scratch) {
  scratch.trace.resize(count);
  const std::size_t selected = filter.select(f, origin, directions, count, scratch.trace.data());
  if (selected == count) return selected;
  scratch.directions.clear();
  for (std::size_t k = 0; k < count; ++k) {
    if (scratch.trace[k]) scratch.directions.push_back(directions[k]);
  }
  return selected;
}

}  // namespace

std::size_t occludedFromFacet(const RayTracer& tracer, const RayFilter* filter, std::size_t f, const Vec3f& origin,
                              const Vec3f* directions, std::size_t count, float tfar, std::uint8_t* occluded,
                              FilteredRays& scratch) {
  if (!filter) {
    tracer.occludedFromPoint(origin, directions, count, tfar, occluded);
    return count;
  }
  const std::size_t selected = selectRays(*filter, f, origin, directions, count, scratch);
  if (selected == count) {  // the same packets as without a filter
    tracer.occludedFromPoint(origin, directions, count, tfar, occluded);
    return count;
  }
  scratch.occluded.resize(selected);
  tracer.occludedFromPoint(origin, scratch.directions.data(), selected, tfar, scratch.occluded.data());
  for (std::size_t k = 0, j = 0; k < count; ++k) occluded[k] = scratch.trace[k] ? scratch.occluded[j++] : 0;
  return selected;
}

std::size_t firstHitsFromFacet(const RayTracer& tracer, const RayFilter* filter, std::size_t f, const Vec3f& origin,
                               const Vec3f* directions, std::size_t count, std::int32_t* facet, FilteredRays& scratch) {
  if (!filter) {
    tracer.firstHitsFromPoint(origin, directions, count, facet);
    return count;
  }
  const std::size_t selected = selectRays(*filter, f, origin, directions, count, scratch);
  if (selected == count) {
    tracer.firstHitsFromPoint(origin, directions, count, facet);
    return count;
  }
  scratch.hits.resize(selected);
  tracer.firstHitsFromPoint(origin, scratch.directions.data(), selected, scratch.hits.data());
  for (std::size_t k = 0, j = 0; k < count; ++k) facet[k] = scratch.trace[k] ? scratch.hits[j++] : -1;
  return selected;
}

}  // namespace plenoscene
