// Shared machinery of the directional reflectance models (RPV, Ross–Li, tabulated): the
// angles of a pair of directions in the facet frame, the horizon and grazing-angle rules,
// and per-channel tables of the two hemispherical integrals of ρ, so that the diffuse
// radiance and the albedo cost one table look-up (docs/reflectance.md §2).
//
// Conventions (docs/reflectance.md §1): directions in the facet frame (z = normal);
// toIncident points toward the source, toOutgoing toward the viewer; the relative azimuth
// φ = φ_out − φ_in is 0 when the viewer is on the sun's side (backscatter; the hot spot is
// θ_out = θ_in, φ = 0) and 180° in the forward direction.
//
// Thread safety: every model is immutable after construction and shared read-only by all
// threads; no method keeps per-call state.
#pragma once

#include "reflectance/reflectance_model.h"

#include <cstddef>
#include <vector>

namespace plenoscene {

// Cosines of the zenith angles and of the relative azimuth of a pair of directions, with
// each zenith cosine raised to at least kGrazingCosine.
struct BrfGeometry {
  double cos_in = 1, sin_in = 0;
  double cos_out = 1, sin_out = 0;
  double cos_phi = 1, sin_phi = 0;  // relative azimuth; (1, 0) when either direction is the normal
};

// Zenith cosines below this (θ > 89.43°) are evaluated as this: the parametric models
// diverge or turn negative at the horizon (RPV's (μ_i μ_o (μ_i + μ_o))^(k−1), Li's sec θ),
// and with it ρ stays finite and continuous up to and including 90° (a choice of ours;
// with 0.01 the grass and plowed-field RPV sets keep their albedo below 1 at every
// incidence, which 0.001 does not).
inline constexpr double kGrazingCosine = 0.01;

// Geometry of a pair of unit directions, both with z > 0 (callers check).
BrfGeometry brfGeometry(const Vec3d& toIncident_local, const Vec3d& toOutgoing_local);

// The same from angles: zeniths in radians, relative azimuth φ in radians (0 = backscatter).
BrfGeometry brfGeometryFromAngles(double zenithIn_rad, double zenithOut_rad, double relativeAzimuth_rad);

// Unit directions (toIncident, toOutgoing) in the facet frame for zenith angles and a
// relative azimuth (0 = backscatter), the incident direction in the x–z half plane x ≥ 0.
std::pair<Vec3d, Vec3d> directionsFromAngles(double zenithIn_rad, double zenithOut_rad, double relativeAzimuth_rad);

class DirectionalModel : public ReflectanceModel {
 public:
  std::size_t channels() const final { return channels_; }
  bool isotropic() const final { return false; }

  // ρ ≥ 0; 0 when either direction is at or below the horizon (z ≤ 0).
  double brf(const Vec3d& toIncident_local, const Vec3d& toOutgoing_local, std::size_t channel) const final;
  double brf(const BrfGeometry& g, std::size_t channel) const;

  void radianceFromDirectional(const float* E, const Vec3d& toIncident_local, const Vec3d& toOutgoing_local,
                               float* L) const final;
  // Interpolated linearly in the outgoing zenith between table nodes 0.5° apart.
  void radianceFromDiffuse(const float* E, const Vec3d& toOutgoing_local, float* L) const final;

  // Interpolated in the incidence zenith from the table (nodes 0.5° apart).
  double directionalAlbedo(const Vec3d& toIncident_local, std::size_t channel) const final;
  double largestAlbedo(std::size_t channel) const final { return largestAlbedo_[channel]; }

  // The hemispherical integrals by quadrature, without the tables (for tests and checks):
  //   albedo:  A(θ_in)  = ∫ρ(ω_in, ω) cos θ dω/π
  //   diffuse: D(θ_out) = ∫ρ(ω, ω_out) cos θ dω/π
  double hemisphericalIntegral(double fixedZenith, bool incidenceFixed, std::size_t channel) const;
  double albedoByQuadrature(double zenithIn_rad, std::size_t channel) const;
  double diffuseFactorByQuadrature(double zenithOut_rad, std::size_t channel) const;

  static constexpr int kTableIntervals = 180;  // zenith nodes 0, 0.5°, ..., 90°

 protected:
  explicit DirectionalModel(std::size_t channels) : channels_(channels) {}

  // ρ of the model before the clip at 0, for a geometry whose cosines are ≥ kGrazingCosine.
  virtual double evaluate(const BrfGeometry& g, std::size_t channel) const = 0;

  // The model's parameters of a channel: channels with equal keys share their tables.
  virtual std::vector<double> parameterKey(std::size_t channel) const = 0;

  // The tables are built from shared components: channel c's ρ is Σ_j w_cj·b_j(g) over the
  // components b_j of its group, so the integrals of the b_j are computed once per group
  // and each channel's tables are the w-weighted sums of them. The default makes every
  // set of equal parameterKey()s a group with one component, the clipped ρ itself
  // (weight 1); a model whose ρ is linear in some parameters overrides both methods.
  struct TableGroups {
    std::size_t componentsPerGroup = 1;
    std::vector<std::size_t> representative;  // a channel of each group
    std::vector<std::size_t> groupOfChannel;  // [channel]
    std::vector<double> weights;              // [channel * componentsPerGroup + j]: w_cj
  };
  virtual TableGroups tableGroups() const;
  // The components b_j(g) of the group of `representative` (componentsPerGroup values).
  virtual void evaluateComponents(const BrfGeometry& g, std::size_t representative, double* components) const;

  // Fills the tables; every derived constructor calls it last.
  void tabulate();

 private:
  double tableValue(const std::vector<float>& table, double cosZenith, std::size_t channel) const;

  // radianceFromDirectional shares components across channels up to this many in all.
  static constexpr std::size_t kSharedComponents = 32;
  std::size_t channels_;
  TableGroups groups_;
  std::vector<float> weightsOverPi_;  // [channel * componentsPerGroup + j]: w_cj/π
  std::vector<float> albedo_;         // [node * channels + channel]: A(θ_node)
  std::vector<float> diffuseOverPi_;  // [node * channels + channel]: D(θ_node)/π
  std::vector<double> largestAlbedo_;
};

}  // namespace plenoscene
