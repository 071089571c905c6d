#include "radiance/outgoing_radiance.h"

#include "core/local_frame.h"
#include "core/units.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>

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

namespace {

// ρ(ω_k, ω_d, λ)/π for every sky node k and outgoing direction d of one facet frame, kept
// per thread for the last (material, normal, directions) seen: facets that share a normal
// and a material (a flat ground) share the table, so the BRF is evaluated once for all of
// them rather than once per facet.
struct BrfTable {
  std::uint32_t material = ~0u;
  Vec3f normal;
  std::uint64_t directionsKey = 0;
  std::vector<float> values;           // [(k · directions + d) · channels + c]
  std::vector<std::uint32_t> visible;  // the directions d above the facet's horizon
};

std::uint64_t keyOf(const std::vector<Vec3d>& directions) {
  std::uint64_t h = directions.size();
  for (const Vec3d& d : directions) {
    for (double x : {d.x, d.y, d.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 0x100000001b3ull;  // FNV-1a over the coordinates' bits
    }
  }
  return h;
}

}  // namespace

// The sky and background terms of (13) as Σ_k c_k(λ)·ρ(ω_k, ω_o, λ)/π over the sky
// quadrature's nodes: c_k = V_k w_k Ls(ω_k) for the sky; each background entry adds
// w_e·L(s_e → t) at the node nearest its direction. The BRF table comes from a
// per-thread cache, so a flat ground evaluates its BRF once for all its facets.
void OutgoingRadiance::addDiffuse(std::size_t f, const LocalFrame& frame, const std::vector<Vec3d>& out,
                                  float* L) const {
  const std::size_t channels = scene_.grid.size(), K = quadrature_.size(), D = out.size();
  const std::uint32_t material = scene_.facets.material[f];
  const ReflectanceModel& model = *scene_.materials[material].reflectance;
  thread_local BrfTable table;
  const std::uint64_t key = keyOf(out);
  if (table.material != material || table.normal != scene_.facets.normal[f] || table.directionsKey != key ||
      table.values.size() != K * D * channels) {
    table.material = material;
    table.normal = scene_.facets.normal[f];
    table.directionsKey = key;
    table.values.assign(K * D * channels, 0.f);
    table.visible.clear();
    for (std::size_t d = 0; d < D; ++d) {
      if (out[d].z > 0) table.visible.push_back(static_cast<std::uint32_t>(d));
    }
    for (std::size_t k = 0; k < K; ++k) {
      for (std::uint32_t d : table.visible) {
        for (std::size_t c = 0; c < channels; ++c) {
          table.values[(k * D + d) * channels + c] =
              static_cast<float>(model.brf(quadrature_.localDirections[k], out[d], c) / kPi);
        }
      }
    }
  }
  std::vector<double> incident(K * channels, 0.0);  // c_k(λ), W m-2 nm-1
  const SkyRadiance& sky = scene_.atmosphere->sky();
  for (std::size_t k = 0; k < K; ++k) {
    if (!visibility_.visible(f, k)) continue;
    const std::vector<double> Ls = sky.radiance(frame.worldFromLocal(quadrature_.localDirections[k]));
    for (std::size_t c = 0; c < channels; ++c) incident[k * channels + c] += quadrature_.weights[k] * Ls[c];
  }
  addBackground(f, frame, incident);
  for (std::size_t k = 0; k < K; ++k) {
    const double* c_k = &incident[k * channels];
    bool any = false;
    for (std::size_t c = 0; c < channels; ++c) any |= c_k[c] != 0;
    if (!any) continue;
    const float* rho = &table.values[k * D * channels];
    for (std::uint32_t d : table.visible) {
      for (std::size_t c = 0; c < channels; ++c) L[d * channels + c] += static_cast<float>(c_k[c]) * rho[d * channels + c];
    }
  }
}

void OutgoingRadiance::addBackground(std::size_t t, const LocalFrame& frame, std::vector<double>& incident) const {
  const TransportMatrix& m = background_.transport;
  if (m.rows() == 0) return;
  const std::size_t channels = scene_.grid.size();
  const FacetTable& facets = scene_.facets;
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
    if (in.z <= 0) continue;
    double* c_k = &incident[quadrature_.nearestNode(in) * channels];
    for (std::size_t c = 0; c < channels; ++c) c_k[c] += m.weightOf(e) * (arriving[c] + part[c]);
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
  addDiffuse(f, frame, out, L);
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
