#include "trace/ray_tracer.h"

#include "core/error.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace plenoscene {

struct RayTracer::Impl {
  BuildQuality quality = BuildQuality::High;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint32_t> facetOfPrimitive;  // Embree primID → facet id

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void throwOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree failed to ") + what + " (error code " +
                             std::to_string(static_cast<int>(error)) + ")");
  }
}

// Lane k of a packet: a ray from o along d over (0, tfar).
void setLane(RTCRay16& packet, std::size_t k, const Vec3f& o, const Vec3f& d, float tfar) {
  packet.org_x[k] = o.x;
  packet.org_y[k] = o.y;
  packet.org_z[k] = o.z;
  packet.dir_x[k] = d.x;
  packet.dir_y[k] = d.y;
  packet.dir_z[k] = d.z;
  packet.tnear[k] = 0.f;
  packet.tfar[k] = tfar;
  packet.mask[k] = 0xFFFFFFFFu;
  packet.time[k] = 0.f;
  packet.flags[k] = 0;
}

// Occlusion of `count` rays in packets of 16 (rtcOccluded16: about twice the rate of
// single rays for rays that escape, measured with Embree 3.13 on 2 cores; docs/performance.md).
template <class OriginOf, class DirectionOf, class TfarOf>
void traceOcclusion(RTCScene scene, std::size_t count, std::uint8_t* occluded, OriginOf originOf,
                    DirectionOf directionOf, TfarOf tfarOf) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay16 packet;
  int valid[16];
  for (std::size_t first = 0; first < count; first += 16) {
    const std::size_t n = std::min<std::size_t>(16, count - first);
    for (std::size_t k = 0; k < 16; ++k) {
      valid[k] = k < n ? -1 : 0;
      const std::size_t i = first + std::min(k, n - 1);
      setLane(packet, k, originOf(i), directionOf(i), tfarOf(i));
    }
    rtcOccluded16(valid, scene, &context, &packet);
    for (std::size_t k = 0; k < n; ++k) occluded[first + k] = packet.tfar[k] < 0 ? 1 : 0;
  }
}

}  // namespace

const char* nameOf(BuildQuality quality) { return quality == BuildQuality::High ? "high" : "medium"; }

const char* RayTracer::embreeVersion() { return RTC_VERSION_STRING; }

BuildQuality RayTracer::qualityFor(std::size_t) { return BuildQuality::High; }

RayTracer::RayTracer(const LocalMesh& mesh, const FacetTable& facets, BuildQuality quality)
    : impl_(std::make_unique<Impl>()) {
  impl_->quality = quality;
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree could not create a device");
  impl_->scene = rtcNewScene(impl_->device);
  // ROBUST makes the triangle test watertight: without it, rays through shared edges
  // of the sphere slipped through (seen as specks in previews, and as leaks of sun or
  // sky through closed meshes).
  const RTCBuildQuality embreeQuality =
      quality == BuildQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
  rtcSetSceneBuildQuality(impl_->scene, embreeQuality);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);

  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geometry, embreeQuality);
  auto* vertices =
      static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                  3 * sizeof(float), std::max<std::size_t>(mesh.vertices_m.size(), 1)));
  for (std::size_t v = 0; v < mesh.vertices_m.size(); ++v) {
    vertices[3 * v] = mesh.vertices_m[v].x;
    vertices[3 * v + 1] = mesh.vertices_m[v].y;
    vertices[3 * v + 2] = mesh.vertices_m[v].z;
  }
  const std::size_t validCount = facets.size() - facets.degenerateCount;
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                                      RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t),
                                                                      std::max<std::size_t>(validCount, 1)));
  impl_->facetOfPrimitive.reserve(validCount);
  std::size_t p = 0;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    std::copy(mesh.triangles[f].begin(), mesh.triangles[f].end(), indices + 3 * p);
    impl_->facetOfPrimitive.push_back(static_cast<std::uint32_t>(f));
    ++p;
  }
  if (validCount == 0) std::fill(indices, indices + 3, 0u);  // one empty triangle: Embree skips it
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  throwOnEmbreeError(impl_->device, "build the scene");
}

RayTracer::~RayTracer() = default;

BuildQuality RayTracer::buildQuality() const { return impl_->quality; }

void RayTracer::occludedFromPoint(const Vec3f& origin, const Vec3f* directions, std::size_t count, float tfar,
                                  std::uint8_t* occluded) const {
  traceOcclusion(
      impl_->scene, count, occluded, [&](std::size_t) -> const Vec3f& { return origin; },
      [&](std::size_t i) -> const Vec3f& { return directions[i]; }, [&](std::size_t) { return tfar; });
}

void RayTracer::occluded(const Vec3f* origins, const Vec3f* directions, std::size_t count, float tfar,
                         std::uint8_t* occluded) const {
  traceOcclusion(
      impl_->scene, count, occluded, [&](std::size_t i) -> const Vec3f& { return origins[i]; },
      [&](std::size_t i) -> const Vec3f& { return directions[i]; }, [&](std::size_t) { return tfar; });
}

void RayTracer::occluded(const Vec3f* origins, const Vec3f* directions, const float* tfar, std::size_t count,
                         std::uint8_t* occluded) const {
  traceOcclusion(
      impl_->scene, count, occluded, [&](std::size_t i) -> const Vec3f& { return origins[i]; },
      [&](std::size_t i) -> const Vec3f& { return directions[i]; }, [&](std::size_t i) { return tfar[i]; });
}

void RayTracer::firstHitsFromPoint(const Vec3f& origin, const Vec3f* directions, std::size_t count,
                                   std::int32_t* facet) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit16 packet;
  int valid[16];
  for (std::size_t first = 0; first < count; first += 16) {
    const std::size_t n = std::min<std::size_t>(16, count - first);
    for (std::size_t k = 0; k < 16; ++k) {
      valid[k] = k < n ? -1 : 0;
      setLane(packet.ray, k, origin, directions[first + std::min(k, n - 1)], std::numeric_limits<float>::infinity());
      packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &context, &packet);
    for (std::size_t k = 0; k < n; ++k) {
      facet[first + k] = packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                             ? -1
                             : static_cast<std::int32_t>(impl_->facetOfPrimitive[packet.hit.primID[k]]);
    }
  }
}

RayTracer::Hit RayTracer::firstHit(const Vec3f& origin, const Vec3f& direction, float tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit;
  rayhit.ray.org_x = origin.x;
  rayhit.ray.org_y = origin.y;
  rayhit.ray.org_z = origin.z;
  rayhit.ray.dir_x = direction.x;
  rayhit.ray.dir_y = direction.y;
  rayhit.ray.dir_z = direction.z;
  rayhit.ray.tnear = 0.f;
  rayhit.ray.tfar = tfar;
  rayhit.ray.mask = 0xFFFFFFFFu;
  rayhit.ray.time = 0.f;
  rayhit.ray.flags = 0;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rayhit);
  Hit hit;
  if (rayhit.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    hit.facet = impl_->facetOfPrimitive[rayhit.hit.primID];
    hit.distance_m = rayhit.ray.tfar;
  }
  return hit;
}

Vec3f rayOriginAbove(const FacetTable& facets, std::size_t f) {
  const Vec3f& c = facets.centroid_m[f];
  const float magnitude = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  const float offset = 2e-5f * (magnitude + std::sqrt(facets.area_m2[f]));
  return c + facets.normal[f] * offset;
}

void enableFlushToZeroForThisThread() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace plenoscene
