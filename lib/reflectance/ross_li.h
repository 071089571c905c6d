// The Ross-Thick / Li-Sparse-Reciprocal kernel-driven BRF (the MODIS MCD43 model):
//   ρ = f_iso + f_vol K_vol + f_geo K_geo
//   K_vol = [(π/2 − ξ) cos ξ + sin ξ]·C/(μ_i + μ_o) − π/4,   cos ξ = μ_i μ_o + sin θ_i sin θ_o cos φ
//   C = 1 without the hot-spot factor, or 1 + 1/(1 + ξ/ξ0) with it (Maignan, Bréon & Lacaze
//       2004, Remote Sens. Environ. 90:210; ξ0 = 1.5°)
//   K_geo = O − sec θ_i' − sec θ_o' + ½(1 + cos ξ') sec θ_i' sec θ_o'
//   O = (1/π)(t − sin t cos t)(sec θ_i' + sec θ_o'),
//   cos t = (h/b) √(D² + (tan θ_i' tan θ_o' sin φ)²)/(sec θ_i' + sec θ_o'), t = 0 where |cos t| > 1
//   D² = tan²θ_i' + tan²θ_o' − 2 tan θ_i' tan θ_o' cos φ,  tan θ' = (b/r) tan θ
// Roujean et al. 1992; Wanner, Li & Strahler 1995 (J. Geophys. Res. 100:21077); Lucht,
// Schaaf & Strahler 2000 (IEEE TGRS 38:977), with h/b = 2, b/r = 1 for MODIS. φ = 0 on
// the backscatter side. Reciprocal: symmetric in i ↔ o. Shared read-only by every thread.
#pragma once

#include "io/file_source.h"

#include "core/spectral_grid.h"
#include "reflectance/directional_model.h"

namespace plenoscene {

class JsonReader;

struct RossLiParameters {
  double f_iso = 0;
  double f_vol = 0;
  double f_geo = 0;
};

struct RossLiShape {
  bool hotSpot = false;                       // Maignan et al. 2004 factor on the Ross-Thick kernel
  double hotSpotWidth_rad = 0.0261799387799;  // ξ0 = 1.5°
  double heightOverWidth = 2.0;               // h/b of the Li kernel
  double widthOverRadius = 1.0;               // b/r of the Li kernel
};

class RossLi final : public DirectionalModel {
 public:
  RossLi(std::vector<RossLiParameters> perChannel, RossLiShape shape);

  std::string name() const override { return "ross_li"; }
  const RossLiParameters& parameters(std::size_t channel) const { return parameters_[channel]; }

  // The kernels alone, for a geometry (used by the tests and by `plenoscene brf`).
  double volumetricKernel(const BrfGeometry& g) const;
  double geometricKernel(const BrfGeometry& g) const;

 protected:
  double evaluate(const BrfGeometry& g, std::size_t channel) const override;
  std::vector<double> parameterKey(std::size_t channel) const override;

 private:
  std::vector<RossLiParameters> parameters_;
  RossLiShape shape_;
};

// The material object's keys of the scene file (docs/scene-format.md §5; brf_models.h).
std::shared_ptr<const ReflectanceModel> readRossLi(const JsonReader& material, const SpectralGrid& grid,
                                                   const FileSource& files);

}  // namespace plenoscene
