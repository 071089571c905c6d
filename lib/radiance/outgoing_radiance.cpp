#include "radiance/outgoing_radiance.h"

#include "core/local_frame.h"
#include "core/units.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace plenoscene {
namespace {

std::atomic<std::uint64_t> instances{0};

}  // namespace

OutgoingRadiance::OutgoingRadiance(const Scene& scene, const SkyQuadrature& quadrature, const SkyVisibility& visibility,
                                   const SpectralField& E_dir, const SpectralField& E_sky,
                                   const BackgroundResult& background)
    : scene_(scene), quadrature_(quadrature), visibility_(visibility), E_dir_(E_dir), E_sky_(E_sky),
      background_(background), diffuse_(E_sky), id_(++instances) {
  if (background.E_bkg.facetCount == diffuse_.facetCount) {
    for (std::size_t i = 0; i < diffuse_.values.size(); ++i) diffuse_.values[i] += background.E_bkg.values[i];
  }
}

double OutgoingRadiance::incidentBytesPerFacet() const {
  const std::size_t n = std::max<std::size_t>(1, scene_.facets.size());
  return static_cast<double>(visibility_.bytesPerFacet()) +
         static_cast<double>(background_.transport.bytes()) / static_cast<double>(n);
}

namespace {

// What formula (13) needs of one facet frame (material, normal) and one set of outgoing
// directions, kept per thread for the last one seen: facets that share a normal and a
// material (a flat ground) share it, so the BRF is evaluated once for all of them rather
// than once per facet.
struct FrameTables {
  std::uint64_t owner = 0;  // the OutgoingRadiance they belong to
  std::uint32_t material = ~0u;
  Vec3f normal;
  std::uint64_t directionsKey = 0;
  std::size_t directions = 0;
  std::vector<std::uint32_t> visible;  // the directions d above the facet's horizon, j-th entry
  std::vector<float> brf;              // [(k · visible + j) · channels + c]: ρ(ω_k, ω_j)/π
  std::vector<double> sun;             // [j · channels + c]: ρ(ω_sun, ω_j)/π
  std::vector<char> covered;           // [k]: the sky model defines radiance toward node k
  std::vector<double> sky;             // [k · channels + c]: w_k·Ls(ω_k), 0 where not covered
  std::vector<double> skyTotal;        // [c]: Σ_k w_k·Ls(ω_k), a facet that sees every covered node
  std::vector<double> openSky;         // [j · channels + c]: Σ_k w_k Ls(ω_k) ρ(ω_k, ω_j)/π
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

void fillFrameTables(FrameTables& t, const Scene& scene, const SkyQuadrature& quadrature, const LocalFrame& frame,
                     const std::vector<Vec3d>& out) {
  const std::size_t channels = scene.grid.size(), K = quadrature.size();
  const ReflectanceModel& model = *scene.materials[t.material].reflectance;
  t.visible.clear();
  for (std::size_t d = 0; d < out.size(); ++d) {
    if (out[d].z > 0) t.visible.push_back(static_cast<std::uint32_t>(d));
  }
  const std::size_t J = t.visible.size();
  // ρ/π of every channel at once: formula (13)'s first term for a unit irradiance.
  const std::vector<float> unit(channels, 1.0f);
  t.brf.resize(K * J * channels);  // every entry is written below
  for (std::size_t k = 0; k < K; ++k) {
    for (std::size_t j = 0; j < J; ++j) {
      model.radianceFromDirectional(unit.data(), quadrature.localDirections[k], out[t.visible[j]],
                                    &t.brf[(k * J + j) * channels]);
    }
  }
  const Vec3d toSun = frame.localFromWorld(scene.sun.towardSun());
  t.sun.assign(J * channels, 0.0);
  for (std::size_t j = 0; j < J; ++j) {
    for (std::size_t c = 0; c < channels; ++c) t.sun[j * channels + c] = model.brf(toSun, out[t.visible[j]], c) / kPi;
  }
  const SkyRadiance& sky = scene.atmosphere->sky();
  t.covered.assign(K, 0);
  t.sky.assign(K * channels, 0.0);
  t.openSky.assign(J * channels, 0.0);
  t.skyTotal.assign(channels, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const Vec3d world = frame.worldFromLocal(quadrature.localDirections[k]);
    if (!sky.covers(world)) continue;
    t.covered[k] = 1;
    const std::vector<double> Ls = sky.radiance(world);
    for (std::size_t c = 0; c < channels; ++c) {
      t.sky[k * channels + c] = quadrature.weights[k] * Ls[c];
      t.skyTotal[c] += t.sky[k * channels + c];
    }
    for (std::size_t j = 0; j < J; ++j) {
      for (std::size_t c = 0; c < channels; ++c) {
        t.openSky[j * channels + c] += t.sky[k * channels + c] * t.brf[(k * J + j) * channels + c];
      }
    }
  }
}

// s_i(λ) = E_sky,i / Σ_k V_ik w_k Ls(ω_k): the sky of facet i's visible nodes, scaled to its
// E_sky (5), which error control computes with more directions than the nodes of (13).
// When the nodes see (almost) none of the sky E_sky came through, the node distribution
// says nothing: s = 0 and weight·E_sky is spread as diffuse light (`unresolved`).
void skyScale(const SkyVisibility& visibility, const SpectralField& E_sky, std::uint32_t f, const FrameTables& t,
              double* scale, double* unresolved, double weight) {
  const std::size_t channels = E_sky.channels(), K = t.covered.size();
  for (std::size_t c = 0; c < channels; ++c) scale[c] = t.skyTotal[c];
  for (std::size_t k = 0; k < K; ++k) {
    if (!t.covered[k] || visibility.visible(f, k)) continue;
    for (std::size_t c = 0; c < channels; ++c) scale[c] -= t.sky[k * channels + c];
  }
  for (std::size_t c = 0; c < channels; ++c) {
    const double seen = scale[c];
    if (seen > 1e-3 * t.skyTotal[c]) {
      scale[c] = E_sky.at(f, c) / seen;
    } else {
      scale[c] = 0;
      unresolved[c] += weight * E_sky.at(f, c);
    }
  }
}

}  // namespace

// δ_k(λ) of towardSum for the sky nodes k that need it, per-thread scratch: zero except at
// the touched nodes, and cleared there after use.
struct OutgoingRadiance::NodeTerms {
  std::vector<double> delta;   // [k · channels + c]
  std::vector<double> unseen;  // [k · channels + c]: Σ w_i s_i(λ) over the facets that do not see node k
  std::vector<char> touched;
  std::vector<std::uint32_t> nodes;  // the touched nodes

  void prepare(std::size_t K, std::size_t channels) {
    if (delta.size() != K * channels) {
      delta.assign(K * channels, 0.0);
      unseen.assign(K * channels, 0.0);
      touched.assign(K, 0);
      nodes.clear();
    }
  }
  double* touch(std::size_t k, std::size_t channels) {
    if (!touched[k]) {
      touched[k] = 1;
      nodes.push_back(static_cast<std::uint32_t>(k));
    }
    return &delta[k * channels];
  }
  void clear(std::size_t channels) {
    for (std::uint32_t k : nodes) {
      std::fill_n(&delta[k * channels], channels, 0.0);
      std::fill_n(&unseen[k * channels], channels, 0.0);
      touched[k] = 0;
    }
    nodes.clear();
  }
};

void OutgoingRadiance::addBackground(std::size_t t, double weight, const LocalFrame& frame, NodeTerms& terms) const {
  const TransportMatrix& m = background_.transport;
  if (m.rows() == 0) return;
  const std::size_t channels = scene_.grid.size();
  const FacetTable& facets = scene_.facets;
  std::vector<float> arriving(channels), part(channels);
  const Vec3d target = toDouble(facets.centroid_m[t]);
  for (std::uint64_t e = m.rowStart[t]; e < m.rowStart[t + 1]; ++e) {
    const std::uint32_t s = m.source[e];
    const Vec3d toSource_world = (toDouble(facets.centroid_m[s]) - target).normalized();
    const Vec3d in = frame.localFromWorld(toSource_world);
    if (in.z <= 0) continue;
    // What s sends toward t (formulas 6, 8): its sun part, and its sky and background as diffuse light.
    const LocalFrame sourceFrame = LocalFrame::fromNormal(toDouble(facets.normal[s]));
    const Vec3d toTarget_s = sourceFrame.localFromWorld(-toSource_world);
    const ReflectanceModel& sourceModel = *scene_.materials[facets.material[s]].reflectance;
    sourceModel.radianceFromDirectional(E_dir_.row(s), sourceFrame.localFromWorld(scene_.sun.towardSun()), toTarget_s,
                                        arriving.data());
    sourceModel.radianceFromDiffuse(diffuse_.row(s), toTarget_s, part.data());
    double* c_k = terms.touch(quadrature_.nearestNode(in), channels);
    const double w = weight * m.weightOf(t, e);
    for (std::size_t c = 0; c < channels; ++c) c_k[c] += w * (arriving[c] + part[c]);
  }
}

void OutgoingRadiance::toward(std::size_t f, const std::vector<Vec3d>& toViewer_world, float* L, bool isotropicShortcut,
                              LightTerms terms) const {
  const std::uint32_t facet = static_cast<std::uint32_t>(f);
  const float one = 1.f;
  towardSum(&facet, &one, 1, toViewer_world, L, isotropicShortcut, terms);
}

// Formula (13) summed over a group of facets i with weights w_i that share a frame:
//   Σ w_i Lo_i(ω) = ρ(ω_sun, ω)/π · Σ w_i E_dir,i
//                 + Σ_k [ (Σ w_i V_ik) w_k Ls(ω_k) + Σ w_i B_ik ] ρ(ω_k, ω)/π,
// B_ik being facet i's background entries carried at node k. With W = Σ w_i the sky part is
// W·S(ω) − Σ_k (Σ w_i (1 − V_ik)) w_k Ls(ω_k) ρ(ω_k, ω)/π, where S is the open-sky term of
// the frame (a facet that sees every covered node), so only the nodes some facet does not
// see, or that carry background, cost a product over the directions.
void OutgoingRadiance::towardSum(const std::uint32_t* group, const float* weights, std::size_t count,
                                 const std::vector<Vec3d>& toViewer_world, float* L, bool isotropicShortcut,
                                 LightTerms lightTerms) const {
  const std::size_t channels = scene_.grid.size(), K = quadrature_.size(), D = toViewer_world.size();
  const FacetTable& facets = scene_.facets;
  std::fill_n(L, D * channels, 0.f);
  if (count == 0) return;
  const std::uint32_t material = facets.material[group[0]];
  const Vec3f normal = facets.normal[group[0]];
  double W = 0;
  std::vector<double> E_sun(channels, 0.0), E_diffuse(channels, 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t f = group[i];
    if (facets.material[f] != material || facets.normal[f] != normal) {
      throw std::invalid_argument("OutgoingRadiance::towardSum: the facets must share a normal and a material");
    }
    if (!facets.valid[f]) continue;
    W += weights[i];
    for (std::size_t c = 0; c < channels; ++c) {
      if (lightTerms == LightTerms::All) E_sun[c] += weights[i] * double(E_dir_.at(f, c));
      E_diffuse[c] += weights[i] * double(diffuse_.at(f, c));
    }
  }
  if (W == 0) return;
  const LocalFrame frame = LocalFrame::fromNormal(toDouble(normal));
  std::vector<Vec3d> out;
  for (const Vec3d& d : toViewer_world) out.push_back(frame.localFromWorld(d));
  const ReflectanceModel& model = *scene_.materials[material].reflectance;
  if (isotropicShortcut && model.isotropic()) {  // Lambertian: ρ·E_in/π toward every direction above the horizon
    const std::vector<float> sun(E_sun.begin(), E_sun.end()), diffuse(E_diffuse.begin(), E_diffuse.end());
    std::vector<float> direct(channels), scattered(channels);
    model.radianceFromDirectional(sun.data(), frame.localFromWorld(scene_.sun.towardSun()), Vec3d(0, 0, 1),
                                  direct.data());
    model.radianceFromDiffuse(diffuse.data(), Vec3d(0, 0, 1), scattered.data());
    for (std::size_t d = 0; d < D; ++d) {
      if (out[d].z <= 0) continue;
      for (std::size_t c = 0; c < channels; ++c) L[d * channels + c] = direct[c] + scattered[c];
    }
    return;
  }
  thread_local FrameTables t;
  const std::uint64_t key = keyOf(out);
  if (t.owner != id_ || t.material != material || t.normal != normal || t.directionsKey != key || t.directions != D) {
    t.owner = id_;
    t.material = material;
    t.normal = normal;
    t.directionsKey = key;
    t.directions = D;
    fillFrameTables(t, scene_, quadrature_, frame, out);
  }
  // δ_k(λ): background carried at node k, less the sky of node k that facets do not see.
  thread_local NodeTerms terms;
  terms.prepare(K, channels);
  std::vector<double> W_sky(channels, 0.0), E_unresolved(channels, 0.0), scale(channels);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t f = group[i];
    if (!facets.valid[f]) continue;
    skyScale(visibility_, E_sky_, f, t, scale.data(), E_unresolved.data(), weights[i]);
    for (std::size_t c = 0; c < channels; ++c) W_sky[c] += weights[i] * scale[c];
    for (std::size_t k = 0; k < K; ++k) {
      if (t.covered[k] && !visibility_.visible(f, k)) {
        terms.touch(k, channels);
        for (std::size_t c = 0; c < channels; ++c) terms.unseen[k * channels + c] += weights[i] * scale[c];
      }
    }
    addBackground(f, weights[i], frame, terms);
  }
  const std::size_t J = t.visible.size();
  std::vector<double> sum(J * channels);
  std::vector<float> unresolved(E_unresolved.begin(), E_unresolved.end()), diffuseL(channels);
  for (std::size_t j = 0; j < J; ++j) {
    model.radianceFromDiffuse(unresolved.data(), out[t.visible[j]], diffuseL.data());
    for (std::size_t c = 0; c < channels; ++c) {
      sum[j * channels + c] = W_sky[c] * t.openSky[j * channels + c] + E_sun[c] * t.sun[j * channels + c] + diffuseL[c];
    }
  }
  for (std::uint32_t k : terms.nodes) {
    double* d_k = &terms.delta[k * channels];
    for (std::size_t c = 0; c < channels; ++c) d_k[c] -= terms.unseen[k * channels + c] * t.sky[k * channels + c];
    const float* rho = &t.brf[k * J * channels];
    for (std::size_t j = 0; j < J; ++j) {
      for (std::size_t c = 0; c < channels; ++c) sum[j * channels + c] += d_k[c] * rho[j * channels + c];
    }
  }
  terms.clear(channels);
  for (std::size_t j = 0; j < J; ++j) {
    for (std::size_t c = 0; c < channels; ++c)
      L[t.visible[j] * channels + c] = static_cast<float>(sum[j * channels + c]);
  }
}

std::vector<SpectralField> outgoingRadianceFieldsFor(const Scene& scene,
                                                     const std::vector<std::pair<double, double>>& views_rad) {
  std::vector<SpectralField> fields;
  for (const auto& [zenith, azimuth] : views_rad) {
    fields.emplace_back("L_o", "W m-2 sr-1 nm-1", scene.grid, scene.facets.size());
    fields.back().qualifier = fmt::format("_{:g}_{:g}", std::round(degreesFromRadians(zenith) * 100) / 100,
                                          std::round(degreesFromRadians(azimuth) * 100) / 100);
  }
  return fields;
}

void computeOutgoingRadiance(const OutgoingRadiance& radiance, const std::vector<std::pair<double, double>>& views_rad,
                             WorkRange facets, std::vector<SpectralField>& fields) {
  std::vector<Vec3d> directions;
  for (const auto& [zenith, azimuth] : views_rad) directions.push_back(directionFromAngles(zenith, azimuth));
  if (directions.empty()) return;
  const std::size_t channels = fields.front().channels();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(facets.begin, facets.end, 64), [&](const auto& range) {
    std::vector<float> L(directions.size() * channels);
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      radiance.toward(f, directions, L.data());
      for (std::size_t d = 0; d < directions.size(); ++d) std::copy_n(&L[d * channels], channels, fields[d].row(f));
    }
  });
}

std::vector<SpectralField> outgoingRadianceFields(const Scene& scene, const OutgoingRadiance& radiance,
                                                  const std::vector<std::pair<double, double>>& views_rad) {
  std::vector<SpectralField> fields = outgoingRadianceFieldsFor(scene, views_rad);
  computeOutgoingRadiance(radiance, views_rad, WorkRange::all(scene.facets.size()), fields);
  return fields;
}

}  // namespace plenoscene
