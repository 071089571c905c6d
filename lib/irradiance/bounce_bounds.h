// Rigorous bounds, from the transport matrix, on what the background's later terms can
// add: the effects planner's decisions on sky-via-background and on further bounces.
//
// Every bounce after the first, and the sky part of the first, carries the radiance a
// source sends from irradiance spread over its hemisphere (radianceFromDiffuse). By
// reciprocity of the BRF that radiance is at most A·E/π toward any target, A the source's
// largest albedo. So with the row factor r_t = Σ_e w_e·A(s_e)/π (per channel), the bounce
// that follows an irradiance field E adds at most r_t·max E at target t, and
// q = max_t r_t bounds the bounce operator's ∞-norm (Σ_k q^k = 1/(1 − q) for q < 1).
#pragma once

#include "core/effect_bound.h"
#include "core/spectral_field.h"
#include "irradiance/transport_matrix.h"
#include "scene/scene.h"

#include <vector>

namespace plenoscene {

// The most radiance a material sends toward any direction per unit irradiance from one
// direction, times π: ρ for a Lambertian model (rigorous); for a directional model the
// larger of its largest albedo and its largest BRF over 2 880 sampled direction pairs
// (then `rigorous` is set to false).
double largestRadianceFactor(const ReflectanceModel& model, std::size_t channel, bool& rigorous);

class BounceBounds {
 public:
  BounceBounds(const Scene& scene, const TransportMatrix& matrix);

  // What irradiance `delta` on the sources (from the sun when `fromSun`, else diffuse)
  // adds through every bounce: at most S_t + r_t·max S/(1 − q) at facet t, where
  // S_t = Σ_e w_e·F(s_e)/π·delta(s_e) is its first bounce, F = A for diffuse light and
  // the largest radiance factor for sunlight; plus delta itself when `withDelta`.
  // Relative to `received`.
  EffectBound throughBounces(const SpectralField& delta, bool fromSun, bool withDelta,
                             const SpectralField& received) const;

  // The sky part of (6) through every bounce.
  EffectBound skyViaBackground(const SpectralField& E_sky, const SpectralField& received) const {
    return throughBounces(E_sky, false, false, received);
  }

  // What all bounces after the one that brought latestSun + latestSky add at most:
  // r_t·max(latest)/(1 − q) at facet t; relative to `received`.
  EffectBound furtherBounces(const SpectralField& latestSun, const SpectralField& latestSky,
                             const SpectralField& received) const;

  const std::vector<double>& contraction() const { return q_; }  // q per channel

 private:
  // Σ_e w_e·F(s_e)·X(s_e) per row and channel (F per material and channel); X = 1 without a field.
  void rowSums(const std::vector<double>& F, const SpectralField* X, std::vector<float>& out) const;
  std::vector<double> largestPerChannel(const std::vector<float>& perRow) const;

  const Scene& scene_;
  const TransportMatrix& matrix_;
  std::size_t channels_;
  std::vector<double> albedoOverPi_;  // per material and channel
  std::vector<float> rowFactor_;      // r per row and channel
  std::vector<double> q_;
};

}  // namespace plenoscene
