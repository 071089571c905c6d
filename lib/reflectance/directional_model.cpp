#include "reflectance/directional_model.h"

#include "core/quadrature.h"
#include "core/units.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace plenoscene {

namespace {

// Nodes and weights of ∫₀¹ f(μ) dμ: Gauss–Legendre on three panels, finer toward the
// horizon where the parametric models change fastest.
const Quadrature1D& cosineQuadrature() {
  static const Quadrature1D rule = [] {
    Quadrature1D all;
    const double edges[] = {0.0, 0.05, 0.3, 1.0};
    for (int p = 0; p < 3; ++p) {
      const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, 16, edges[p], edges[p + 1]);
      all.nodes.insert(all.nodes.end(), q.nodes.begin(), q.nodes.end());
      all.weights.insert(all.weights.end(), q.weights.begin(), q.weights.end());
    }
    return all;
  }();
  return rule;
}

const Quadrature1D& azimuthQuadrature() {
  static const Quadrature1D rule = makePeriodicQuadrature(96, 0.0, 2 * kPi);
  return rule;
}

void raiseToGrazing(double& cosine, double& sine) {
  if (cosine < kGrazingCosine) {
    cosine = kGrazingCosine;
    sine = std::sqrt(1 - kGrazingCosine * kGrazingCosine);
  }
}

}  // namespace

BrfGeometry brfGeometry(const Vec3d& in, const Vec3d& out) {
  BrfGeometry g;
  g.cos_in = std::min(in.z, 1.0);
  g.cos_out = std::min(out.z, 1.0);
  const double tIn = std::hypot(in.x, in.y), tOut = std::hypot(out.x, out.y);
  g.sin_in = tIn;
  g.sin_out = tOut;
  if (tIn > 0 && tOut > 0) {
    // φ = φ_out − φ_in: cos from the dot product, sin from the cross product of the
    // tangential parts (0 when the viewer is on the sun's side: backscatter).
    g.cos_phi = std::clamp((in.x * out.x + in.y * out.y) / (tIn * tOut), -1.0, 1.0);
    g.sin_phi = std::clamp((in.x * out.y - in.y * out.x) / (tIn * tOut), -1.0, 1.0);
  }
  raiseToGrazing(g.cos_in, g.sin_in);
  raiseToGrazing(g.cos_out, g.sin_out);
  return g;
}

BrfGeometry brfGeometryFromAngles(double zenithIn, double zenithOut, double phi) {
  BrfGeometry g;
  g.cos_in = std::cos(zenithIn), g.sin_in = std::sin(zenithIn);
  g.cos_out = std::cos(zenithOut), g.sin_out = std::sin(zenithOut);
  g.cos_phi = std::cos(phi), g.sin_phi = std::sin(phi);
  raiseToGrazing(g.cos_in, g.sin_in);
  raiseToGrazing(g.cos_out, g.sin_out);
  return g;
}

std::pair<Vec3d, Vec3d> directionsFromAngles(double zenithIn, double zenithOut, double phi) {
  return {Vec3d(std::sin(zenithIn), 0, std::cos(zenithIn)),
          Vec3d(std::sin(zenithOut) * std::cos(phi), std::sin(zenithOut) * std::sin(phi), std::cos(zenithOut))};
}

double DirectionalModel::brf(const BrfGeometry& g, std::size_t channel) const {
  const double rho = evaluate(g, channel);
  return rho > 0 ? rho : 0.0;  // kernel sums can dip below 0 at grazing angles (as DISORT 3 clips)
}

double DirectionalModel::brf(const Vec3d& in, const Vec3d& out, std::size_t channel) const {
  if (!(in.z > 0) || !(out.z > 0)) return 0.0;
  return brf(brfGeometry(in, out), channel);
}

// First term of formula (13): L = ρ(ω_i, ω_o)/π · E.
void DirectionalModel::radianceFromDirectional(const float* E, const Vec3d& in, const Vec3d& out, float* L) const {
  if (!(in.z > 0) || !(out.z > 0)) {
    std::fill(L, L + channels_, 0.0f);
    return;
  }
  const BrfGeometry g = brfGeometry(in, out);
  const std::size_t J = groups_.componentsPerGroup, G = groups_.representative.size();
  if (G * J > kSharedComponents) {
    for (std::size_t c = 0; c < channels_; ++c) L[c] = static_cast<float>(brf(g, c) / kPi * E[c]);
    return;
  }
  // The components once per group of channels that share them (one RPV or Ross–Li
  // evaluation for all the channels of equal shape parameters), then ρ_c = Σ_j w_cj·b_j,
  // in single precision like L (the loop over channels vectorises).
  std::array<double, kSharedComponents> components;
  for (std::size_t group = 0; group < G; ++group) {
    evaluateComponents(g, groups_.representative[group], &components[group * J]);
  }
  std::array<float, kSharedComponents> b;
  std::copy_n(components.begin(), G * J, b.begin());
  const float* w = weightsOverPi_.data();
  if (G == 1 && J == 1) {
    for (std::size_t c = 0; c < channels_; ++c) L[c] = std::max(0.0f, w[c] * b[0]) * E[c];  // brf's clip at 0
    return;
  }
  for (std::size_t c = 0; c < channels_; ++c) {
    const float* bc = &b[groups_.groupOfChannel[c] * J];
    float rhoOverPi = 0;
    for (std::size_t j = 0; j < J; ++j) rhoOverPi += w[c * J + j] * bc[j];
    L[c] = std::max(0.0f, rhoOverPi) * E[c];
  }
}

double DirectionalModel::tableValue(const std::vector<float>& table, double cosZenith, std::size_t c) const {
  const double t = std::acos(std::min(cosZenith, 1.0)) * (kTableIntervals / (0.5 * kPi));
  const int j = std::min(static_cast<int>(t), kTableIntervals - 1);
  const double w = t - j;
  return (1 - w) * table[std::size_t(j) * channels_ + c] + w * table[std::size_t(j + 1) * channels_ + c];
}

// L = (1/π)·D(θ_o)·E for a diffuse irradiance E (sky and background terms of formula 13).
void DirectionalModel::radianceFromDiffuse(const float* E, const Vec3d& out, float* L) const {
  if (!(out.z > 0)) {
    std::fill(L, L + channels_, 0.0f);
    return;
  }
  const double t = std::acos(std::min(out.z, 1.0)) * (kTableIntervals / (0.5 * kPi));
  const int j = std::min(static_cast<int>(t), kTableIntervals - 1);
  const float w = static_cast<float>(t - j);
  const float* lo = &diffuseOverPi_[std::size_t(j) * channels_];
  const float* hi = lo + channels_;
  for (std::size_t c = 0; c < channels_; ++c) L[c] = ((1 - w) * lo[c] + w * hi[c]) * E[c];
}

double DirectionalModel::directionalAlbedo(const Vec3d& in, std::size_t channel) const {
  if (!(in.z > 0)) return 0.0;
  return tableValue(albedo_, in.z, channel);
}

// (1/π)·∫ρ·cos θ dω over the hemisphere of the free direction, the other one held at
// `fixedZenith`: the directional albedo (incidence fixed) or the diffuse factor (view
// fixed). The two differ for a non-reciprocal (tabulated) BRF.
double DirectionalModel::hemisphericalIntegral(double fixedZenith, bool incidenceFixed, std::size_t channel) const {
  const Quadrature1D& mu = cosineQuadrature();
  const Quadrature1D& phi = azimuthQuadrature();
  double sum = 0;
  for (std::size_t a = 0; a < mu.nodes.size(); ++a) {
    const double freeZenith = std::acos(mu.nodes[a]);
    const double zenithIn = incidenceFixed ? fixedZenith : freeZenith;
    const double zenithOut = incidenceFixed ? freeZenith : fixedZenith;
    for (std::size_t b = 0; b < phi.nodes.size(); ++b) {
      sum += mu.weights[a] * phi.weights[b] * mu.nodes[a] *
             brf(brfGeometryFromAngles(zenithIn, zenithOut, phi.nodes[b]), channel);
    }
  }
  return sum / kPi;
}

double DirectionalModel::albedoByQuadrature(double zenithIn, std::size_t channel) const {
  return hemisphericalIntegral(zenithIn, true, channel);
}

double DirectionalModel::diffuseFactorByQuadrature(double zenithOut, std::size_t channel) const {
  return hemisphericalIntegral(zenithOut, false, channel);
}

DirectionalModel::TableGroups DirectionalModel::tableGroups() const {
  // Channels with the same parameters share one computation (constant spectra are common).
  TableGroups groups;
  std::map<std::vector<double>, std::size_t> groupOfKey;
  for (std::size_t c = 0; c < channels_; ++c) {
    const auto [it, inserted] = groupOfKey.emplace(parameterKey(c), groups.representative.size());
    if (inserted) groups.representative.push_back(c);
    groups.groupOfChannel.push_back(it->second);
  }
  groups.weights.assign(channels_, 1.0);
  return groups;
}

void DirectionalModel::evaluateComponents(const BrfGeometry& g, std::size_t representative, double* components) const {
  components[0] = brf(g, representative);
}

// The integrals of hemisphericalIntegral() for every component of every group at once: the
// same nodes, weights and order of summation, with each geometry built once for all groups.
void DirectionalModel::tabulate() {
  const std::size_t nodes = kTableIntervals + 1;
  groups_ = tableGroups();
  const TableGroups& groups = groups_;
  weightsOverPi_.resize(groups.weights.size());
  for (std::size_t i = 0; i < groups.weights.size(); ++i) weightsOverPi_[i] = static_cast<float>(groups.weights[i] / kPi);
  const std::size_t perGroup = groups.componentsPerGroup;
  const std::size_t components = groups.representative.size() * perGroup;
  std::vector<double> albedoOfComponent(nodes * components), diffuseOfComponent(nodes * components);
  const Quadrature1D& mu = cosineQuadrature();
  const Quadrature1D& phi = azimuthQuadrature();
  tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
    const double fixedZenith = 0.5 * kPi * double(node) / kTableIntervals;
    double* albedoSum = &albedoOfComponent[node * components];
    double* diffuseSum = &diffuseOfComponent[node * components];
    std::vector<double> value(perGroup);
    for (std::size_t a = 0; a < mu.nodes.size(); ++a) {
      const double freeZenith = std::acos(mu.nodes[a]);
      for (std::size_t b = 0; b < phi.nodes.size(); ++b) {
        const double weight = mu.weights[a] * phi.weights[b] * mu.nodes[a];
        const BrfGeometry incidenceFixed = brfGeometryFromAngles(fixedZenith, freeZenith, phi.nodes[b]);
        const BrfGeometry viewFixed = brfGeometryFromAngles(freeZenith, fixedZenith, phi.nodes[b]);
        for (std::size_t group = 0; group < groups.representative.size(); ++group) {
          evaluateComponents(incidenceFixed, groups.representative[group], value.data());
          for (std::size_t j = 0; j < perGroup; ++j) albedoSum[group * perGroup + j] += weight * value[j];
          evaluateComponents(viewFixed, groups.representative[group], value.data());
          for (std::size_t j = 0; j < perGroup; ++j) diffuseSum[group * perGroup + j] += weight * value[j];
        }
      }
    }
  });
  albedo_.assign(nodes * channels_, 0.0f);
  diffuseOverPi_.assign(nodes * channels_, 0.0f);
  largestAlbedo_.assign(channels_, 0.0);
  for (std::size_t c = 0; c < channels_; ++c) {
    const std::size_t first = groups.groupOfChannel[c] * perGroup;
    const double* w = &groups.weights[c * perGroup];
    for (std::size_t node = 0; node < nodes; ++node) {
      double albedo = 0, diffuse = 0;
      for (std::size_t j = 0; j < perGroup; ++j) {
        albedo += w[j] * albedoOfComponent[node * components + first + j];
        diffuse += w[j] * diffuseOfComponent[node * components + first + j];
      }
      albedo_[node * channels_ + c] = static_cast<float>(albedo / kPi);
      diffuseOverPi_[node * channels_ + c] = static_cast<float>(diffuse / kPi / kPi);
      largestAlbedo_[c] = std::max(largestAlbedo_[c], double(albedo_[node * channels_ + c]));
    }
  }
}

}  // namespace plenoscene
