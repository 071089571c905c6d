#include "query/stored_surface.h"

#include "core/error.h"
#include "core/local_frame.h"
#include "core/units.h"
#include "reflectance/embedded_materials.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

const SurfaceSheets& sheetsOf(const LightFieldStore& store, const std::string& path) {
  if (!store.sheets()) {
    throw InputError(
        fmt::format("{}: store format version {} keeps no surface sheets (format 3 on); run simulate "
                    "again to write one",
                    path, store.formatVersion()));
  }
  return *store.sheets();
}

// The store's triangles as a mesh of their own corners (local frame, origin 0): the same
// floats the simulation traced.
TriangleMesh meshOf(const SurfaceSheets& sheets) {
  TriangleMesh mesh;
  for (std::size_t t = 0; t < sheets.triangles.size(); ++t) {
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const Vec3f& v : sheets.triangles[t]) mesh.vertices.push_back(toDouble(v));
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.materialOfTriangle.push_back(sheets.material[sheets.sheetOfTriangle[t]]);
  }
  return mesh;
}

// Where the ray [0, maxDistance] lies inside the box; empty: lo > hi.
std::pair<double, double> clipToBox(const Vec3d& o, const Vec3d& d, const Vec3d& lower, const Vec3d& upper,
                                    double maxDistance) {
  double lo = 0, hi = maxDistance;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lower[a] || o[a] > upper[a]) return {1, 0};
      continue;
    }
    double t0 = (lower[a] - o[a]) / d[a], t1 = (upper[a] - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return {lo, hi};
}

}  // namespace

StoredSurface::StoredSurface(const LightFieldStore& store, const std::string& path)
    : sheets_(sheetsOf(store, path)),
      materials_(rebuildMaterials(store.description().materialsModel, store.description().grid, path)),
      sunBeam_(store.description().sunBeam),
      toSun_(directionFromAngles(radiansFromDegrees(store.description().sunZenith_deg),
                                 radiansFromDegrees(store.description().sunAzimuth_deg))),
      basis_(sheets_.order) {
  for (std::size_t s = 0; s < sheets_.size(); ++s) {
    if (sheets_.material[s] >= materials_.size()) {
      throw InputError(fmt::format("{}: sheet {} has material {}; the store carries {} materials", path, s,
                                   sheets_.material[s], materials_.size()));
    }
  }
  const TriangleMesh mesh = meshOf(sheets_);
  mesh_ = LocalMesh::build(mesh, Vec3d(0, 0, 0));
  facets_ = FacetTable::build(mesh, Vec3d(0, 0, 0));
  tracer_ = std::make_unique<RayTracer>(mesh_, facets_);
  lower_m_ = Vec3d(std::numeric_limits<double>::max());
  upper_m_ = -lower_m_;
  for (const Vec3f& v : mesh_.vertices_m) {
    for (int a = 0; a < 3; ++a) {
      lower_m_[a] = std::min(lower_m_[a], double(v[a]));
      upper_m_[a] = std::max(upper_m_[a], double(v[a]));
    }
  }
  const double margin = 1e-3 * std::max(1.0, (upper_m_ - lower_m_).length());
  lower_m_ -= Vec3d(margin);
  upper_m_ += Vec3d(margin);
}

StoredSurface::~StoredSurface() = default;

std::optional<StoredSurface::Hit> StoredSurface::firstHit(const Vec3d& origin, const Vec3d& direction,
                                                          double maxDistance_m) const {
  // Traced in float from where the ray enters the triangles' box, so that a sensor far away
  // loses no precision to its distance.
  const auto [lo, hi] = clipToBox(origin, direction, lower_m_, upper_m_, maxDistance_m);
  if (!(lo <= hi)) return std::nullopt;
  const RayTracer::Hit hit =
      tracer_->firstHit(toFloat(origin + direction * lo), toFloat(direction), static_cast<float>(hi - lo));
  if (hit.facet < 0) return std::nullopt;
  return Hit{static_cast<std::uint32_t>(hit.facet), lo + hit.distance_m};
}

bool StoredSurface::radiance(std::uint32_t t, const Vec3d& toViewer, const std::size_t* channels, std::size_t count,
                             double* L) const {
  const Vec3d n = toDouble(facets_.normal[t]);
  if ((n ^ toViewer) <= 0) return false;
  const std::uint32_t s = sheets_.sheetOfTriangle[t];
  const ReflectanceModel& model = *materials_[sheets_.material[s]].reflectance;
  thread_local std::vector<float> E, sun;
  thread_local std::vector<double> y;
  const std::size_t C = sheets_.channels;
  E.assign(C, 0.f);
  sun.assign(C, 0.f);
  const double cosSun = n ^ toSun_;
  if (sheets_.litFraction[s] > 0 && cosSun > 0) {  // formula (2) on this triangle, (13)'s sun term
    for (std::size_t c = 0; c < C; ++c) E[c] = static_cast<float>(sheets_.litFraction[s] * sunBeam_[c] * cosSun);
    const LocalFrame frame = LocalFrame::fromNormal(n);
    model.radianceFromDirectional(E.data(), frame.localFromWorld(toSun_), frame.localFromWorld(toViewer), sun.data());
  }
  y.resize(basis_.size());
  basis_.evaluateBasis(toViewer, y.data());
  for (std::size_t i = 0; i < count; ++i) {
    const float* d = sheets_.diffuseLobe(s, channels[i]);
    double diffuse = 0;
    for (std::size_t k = 0; k < y.size(); ++k) diffuse += d[k] * y[k];
    L[i] = std::max(0.0, sun[channels[i]] + diffuse);
  }
  return true;
}

}  // namespace plenoscene
