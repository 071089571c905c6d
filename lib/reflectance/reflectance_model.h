// The reflectance of a material: its BRF ρ = π·BRDF (formula 7), per channel of the
// scene's spectral grid, in the facet frame (z = normal). Every stage that needs the
// radiance leaving a facet asks the model, never ρE/π inlined, so that directional
// models (RPV, Ross–Li, tabulated) drop in. Shared read-only by every thread.
#pragma once

#include "core/direction.h"

#include <memory>
#include <string>
#include <vector>

namespace plenoscene {

class ReflectanceModel {
 public:
  virtual ~ReflectanceModel() = default;
  virtual std::string name() const = 0;
  virtual std::size_t channels() const = 0;

  // ρ(ω_i, ω_o, λ) for unit directions toward the source and toward the viewer.
  virtual double brf(const Vec3d& toIncident_local, const Vec3d& toOutgoing_local, std::size_t channel) const = 0;

  // True when the radiance leaving a facet is the same toward every direction for any
  // incident light (Lambertian): callers may evaluate it once per facet.
  virtual bool isotropic() const { return false; }

  // The largest directional-hemispherical reflectance over incidence directions: the
  // most a facet can send back of what it receives (bounds for bounces use it).
  virtual double largestAlbedo(std::size_t channel) const = 0;

  // The directional-hemispherical reflectance (black-sky albedo) for light arriving from
  // ω_i: A(ω_i) = ∫ρ(ω_i, ω) cos θ dω/π over the facet's upper hemisphere; 0 when ω_i is
  // below the horizon. Energy checks use it: a facet sends back A·E of the E it receives.
  // The default integrates brf() by quadrature (Gauss–Legendre in cos θ, 48 × 96 nodes);
  // models override it with something cheaper.
  virtual double directionalAlbedo(const Vec3d& toIncident_local, std::size_t channel) const;

  // Radiance toward ω_o (W m⁻² sr⁻¹ nm⁻¹) from irradiance E (W m⁻² nm⁻¹) arriving along
  // one direction ω_i: L = ρ(ω_i, ω_o)/π · E (the first term of formula 13).
  virtual void radianceFromDirectional(const float* E, const Vec3d& toIncident_local, const Vec3d& toOutgoing_local,
                                       float* L) const = 0;

  // Radiance toward ω_o from irradiance E spread over the hemisphere as a uniform
  // radiance field would spread it (cosine law): L = (1/π)·∫ρ(ω, ω_o) cos θ dω/π · E.
  virtual void radianceFromDiffuse(const float* E, const Vec3d& toOutgoing_local, float* L) const = 0;
};

}  // namespace plenoscene
