// Formula (13): the radiance a facet sends toward any direction, from what it receives —
//   Lo(ω_o) = ρ(ω_s, ω_o)/π · E_dir                                  (the sun, one direction)
//           + s · Σ_k V_k w_k Ls(ω_k) · ρ(ω_k, ω_o)/π               (the sky, quadrature nodes)
//           + Σ_e w_e L(s_e → t) · ρ(ω_e, ω_o)/π                    (the other facets, transport row)
// with s = E_sky / Σ_k V_k w_k Ls(ω_k) per channel, so that the sky part integrates to the
// facet's E_sky of formula (5) however that was computed (error control samples more
// directions than the nodes), and each background entry carried at the sky node nearest its direction ω_e (node
// spacing 90°/n_θ × 360°/n_φ), so that both diffuse terms share one BRF table.
// The incident distribution is kept per facet as the sky-visibility bits of the
// quadrature (24 bytes for 180 directions), its row of the transport matrix (4 bytes per
// entry from gathering, 8 from the exact pair sum) and the irradiance fields, so Lo toward any direction needs no ray.
// Shared read-only; toward() and towardSum() may be called from many threads.
#pragma once

#include "core/local_frame.h"
#include "core/spectral_field.h"
#include "core/work_range.h"
#include "irradiance/background_irradiance.h"
#include "irradiance/sky_quadrature.h"
#include "irradiance/sky_visibility.h"
#include "scene/scene.h"

#include <cstdint>
#include <vector>

namespace plenoscene {

// Which incident light formula (13) reflects: all of it, or all but the direct sun on the
// facet itself (the sky, the background, and the sun light the other facets reflect),
// which is smooth in the view direction and is what a store fits as a lobe.
enum class LightTerms { All, Diffuse };

class OutgoingRadiance {
 public:
  OutgoingRadiance(const Scene& scene, const SkyQuadrature& quadrature, const SkyVisibility& visibility,
                   const SpectralField& E_dir, const SpectralField& E_sky, const BackgroundResult& background);

  // L (W m-2 sr-1 nm-1) per channel toward each unit world direction, written to
  // L[d · channels + c]; 0 toward directions below the facet's horizon. With
  // `isotropicShortcut`, a target whose model is isotropic (Lambertian) takes ρ·E_in/π.
  void toward(std::size_t facet, const std::vector<Vec3d>& toViewer_world, float* L, bool isotropicShortcut = true,
              LightTerms terms = LightTerms::All) const;

  // Σ_i w_i·Lo_i toward each direction, for facets that share one normal and one material
  // (throws std::invalid_argument otherwise), written as toward() writes; invalid facets
  // add nothing. Formula (13) is linear in each facet's incident light, so the group costs
  // one BRF product, not one per facet: a voxel of the flat ground costs as one facet.
  void towardSum(const std::uint32_t* facets, const float* weights, std::size_t count,
                 const std::vector<Vec3d>& toViewer_world, float* L, bool isotropicShortcut = true,
                 LightTerms terms = LightTerms::All) const;

  // The irradiance fields formula (13) is evaluated from, W m-2 nm-1: E_dir, and
  // E_sky + E_bkg (what arrives as diffuse light).
  const SpectralField& directIrradiance() const { return E_dir_; }
  const SpectralField& diffuseIrradiance() const { return diffuse_; }

  // Memory that keeps the incident distribution, per facet, in bytes (fields excluded).
  double incidentBytesPerFacet() const;

 private:
  struct NodeTerms;
  // Adds weight · w_e·L(s_e → t) of each transport entry at the sky node nearest its direction.
  void addBackground(std::size_t facet, double weight, const LocalFrame& frame, NodeTerms& terms) const;

  const Scene& scene_;
  const SkyQuadrature& quadrature_;
  const SkyVisibility& visibility_;
  const SpectralField& E_dir_;
  const SpectralField& E_sky_;
  const BackgroundResult& background_;
  SpectralField diffuse_;  // E_sky + E_bkg: what the sources send as diffuse light
  std::uint64_t id_;       // unique per instance: per-thread tables are kept for one instance
};

// One zero field per view direction (zenith, azimuth in the world frame, radians) for
// every facet, named L_o with qualifier "_<zenith>_<azimuth>" (degrees).
std::vector<SpectralField> outgoingRadianceFieldsFor(const Scene& scene,
                                                     const std::vector<std::pair<double, double>>& views_rad);

// Lo toward each view direction on the facets of `facets`, into their rows of `fields`
// (from outgoingRadianceFieldsFor).
void computeOutgoingRadiance(const OutgoingRadiance& radiance, const std::vector<std::pair<double, double>>& views_rad,
                             WorkRange facets, std::vector<SpectralField>& fields);

// Both on every facet.
std::vector<SpectralField> outgoingRadianceFields(const Scene& scene, const OutgoingRadiance& radiance,
                                                  const std::vector<std::pair<double, double>>& views_rad);

}  // namespace plenoscene
