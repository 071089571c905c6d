#include "radiance/outgoing_radiance.h"

#include "core/local_frame.h"
#include "core/units.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace plenoscene {
namespace {

Vec3d toDouble(const Vec3f& v) { return Vec3d(v.x, v.y, v.z); }

}  // namespace

OutgoingRadiance::OutgoingRadiance(const Scene& scene, const SkyQuadrature& quadrature,
                                   const SkyVisibility& visibility, const SpectralField& E_dir,
                                   const SpectralField& E_sky, const BackgroundResult& background)
    : scene_(scene), quadrature_(quadrature), visibility_(visibility), E_dir_(E_dir), E_sky_(E_sky),
      background_(background), diffuse_(E_sky) {
  if (background.E_bkg.facetCount == diffuse_.facetCount) {
    for (std::size_t i = 0; i < diffuse_.values.size(); ++i) diffuse_.values[i] += background.E_bkg.values[i];
  }
}

double OutgoingRadiance::incidentBytesPerFacet() const {
  const std::size_t n = std::max<std::size_t>(1, scene_.facets.size());
  return static_cast<double>(visibility_.bytesPerFacet()) +
         static_cast<double>(background_.transport.bytes()) / static_cast<double>(n);
}

void OutgoingRadiance::addSun(std::size_t f, const LocalFrame& frame, const std::vector<Vec3d>& out,
                              float* L) const {
  const std::size_t channels = scene_.grid.size();
  const ReflectanceModel& model = *scene_.materials[scene_.facets.material[f]].reflectance;
  const Vec3d toSun = frame.localFromWorld(scene_.sun.towardSun());
  std::vector<float> term(channels);
  for (std::size_t d = 0; d < out.size(); ++d) {
    if (out[d].z <= 0) continue;
    model.radianceFromDirectional(E_dir_.row(f), toSun, out[d], term.data());  // (13), first term
    for (std::size_t c = 0; c < channels; ++c) L[d * channels + c] += term[c];
  }
}

void OutgoingRadiance::addSky(std::size_t f, const LocalFrame& frame, const std::vector<Vec3d>& out,
                              float* L) const {
  const std::size_t channels = scene_.grid.size();
  const ReflectanceModel& model = *scene_.materials[scene_.facets.material[f]].reflectance;
  const SkyRadiance& sky = scene_.atmosphere->sky();
  for (std::size_t k = 0; k < quadrature_.size(); ++k) {
    if (!visibility_.visible(f, k)) continue;
    const Vec3d& in = quadrature_.localDirections[k];
    const std::vector<double> Ls = sky.radiance(frame.worldFromLocal(in));
    for (std::size_t d = 0; d < out.size(); ++d) {
      if (out[d].z <= 0) continue;
      for (std::size_t c = 0; c < channels; ++c) {
        L[d * channels + c] += static_cast<float>(quadrature_.weights[k] * Ls[c] * model.brf(in, out[d], c) / kPi);
      }
    }
  }
}

void OutgoingRadiance::addBackground(std::size_t t, const LocalFrame& frame, const std::vector<Vec3d>& out,
                                     float* L) const {
  const TransportMatrix& m = background_.transport;
  if (m.rows() == 0) return;
  const std::size_t channels = scene_.grid.size();
  const FacetTable& facets = scene_.facets;
  const ReflectanceModel& model = *scene_.materials[facets.material[t]].reflectance;
  std::vector<float> arriving(channels), part(channels);
  const Vec3d target = toDouble(facets.centroid_m[t]);
  for (std::uint64_t e = m.rowStart[t]; e < m.rowStart[t + 1]; ++e) {
    const std::uint32_t s = m.source[e];
    const Vec3d toSource_world = (toDouble(facets.centroid_m[s]) - target).normalized();
    // What s sends toward t (formulas 6, 8): its sun part, and its sky and background as diffuse light.
    const LocalFrame sourceFrame = LocalFrame::fromNormal(toDouble(facets.normal[s]));
    const Vec3d toTarget_s = sourceFrame.localFromWorld(-toSource_world);
    const ReflectanceModel& sourceModel = *scene_.materials[facets.material[s]].reflectance;
    sourceModel.radianceFromDirectional(E_dir_.row(s), sourceFrame.localFromWorld(scene_.sun.towardSun()), toTarget_s,
                                        arriving.data());
    sourceModel.radianceFromDiffuse(diffuse_.row(s), toTarget_s, part.data());
    const Vec3d in = frame.localFromWorld(toSource_world);
    for (std::size_t d = 0; d < out.size(); ++d) {
      if (out[d].z <= 0) continue;
      for (std::size_t c = 0; c < channels; ++c) {
        L[d * channels + c] +=
            static_cast<float>(m.weight[e] * (arriving[c] + part[c]) * model.brf(in, out[d], c) / kPi);
      }
    }
  }
}

void OutgoingRadiance::toward(std::size_t f, const std::vector<Vec3d>& toViewer_world, float* L,
                              bool isotropicShortcut) const {
  const std::size_t channels = scene_.grid.size();
  std::fill_n(L, toViewer_world.size() * channels, 0.f);
  if (!scene_.facets.valid[f]) return;
  const LocalFrame frame = LocalFrame::fromNormal(toDouble(scene_.facets.normal[f]));
  std::vector<Vec3d> out;
  for (const Vec3d& d : toViewer_world) out.push_back(frame.localFromWorld(d));
  const ReflectanceModel& model = *scene_.materials[scene_.facets.material[f]].reflectance;
  if (isotropicShortcut && model.isotropic()) {  // Lambertian: ρ·E_in/π toward every direction above the horizon
    std::vector<float> direct(channels), diffuse(channels);
    model.radianceFromDirectional(E_dir_.row(f), frame.localFromWorld(scene_.sun.towardSun()), Vec3d(0, 0, 1),
                                  direct.data());
    model.radianceFromDiffuse(diffuse_.row(f), Vec3d(0, 0, 1), diffuse.data());
    for (std::size_t d = 0; d < out.size(); ++d) {
      if (out[d].z <= 0) continue;
      for (std::size_t c = 0; c < channels; ++c) L[d * channels + c] = direct[c] + diffuse[c];
    }
    return;
  }
  addSun(f, frame, out, L);
  addSky(f, frame, out, L);
  addBackground(f, frame, out, L);
}

std::vector<SpectralField> outgoingRadianceFields(const Scene& scene, const OutgoingRadiance& radiance,
                                                  const std::vector<std::pair<double, double>>& views_rad) {
  std::vector<Vec3d> directions;
  std::vector<SpectralField> fields;
  for (const auto& [zenith, azimuth] : views_rad) {
    directions.push_back(directionFromAngles(zenith, azimuth));
    fields.emplace_back("L_o", "W m-2 sr-1 nm-1", scene.grid, scene.facets.size());
    fields.back().qualifier = fmt::format("_{:g}_{:g}", std::round(degreesFromRadians(zenith) * 100) / 100,
                                          std::round(degreesFromRadians(azimuth) * 100) / 100);
  }
  const std::size_t channels = scene.grid.size();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.facets.size(), 64), [&](const auto& range) {
    std::vector<float> L(directions.size() * channels);
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      radiance.toward(f, directions, L.data());
      for (std::size_t d = 0; d < directions.size(); ++d) std::copy_n(&L[d * channels], channels, fields[d].row(f));
    }
  });
  return fields;
}

}  // namespace plenoscene
