// The Rahman–Pinty–Verstraete (RPV) BRF with its hot-spot term:
//   ρ = ρ0 · [μ_i μ_o (μ_i + μ_o)]^(k−1) · F(g) · [1 + (1 − ρ_c)/(1 + G)]
//   F(g) = (1 − Θ²)/(1 + 2Θ cos g + Θ²)^(3/2),   cos g = μ_i μ_o + sin θ_i sin θ_o cos φ
//   G = √(tan²θ_i + tan²θ_o − 2 tan θ_i tan θ_o cos φ)
// with φ = 0 on the backscatter side (g = 0 and G = 0 at the hot spot). ρ_c = ρ0 gives
// the 3-parameter RPV of Rahman, Pinty & Verstraete (1993), J. Geophys. Res. 98(D11),
// 20791–20801; a separate ρ_c is the 4-parameter form of DISORT 3 (Lin et al. 2015,
// JQSRT 157:119, BRDF_RPV) and of the RAMI/Eradiate RPV. Reciprocal: symmetric in i ↔ o.
// Shared read-only by every thread.
#pragma once

#include "io/file_source.h"

#include "core/spectral_grid.h"
#include "reflectance/directional_model.h"

namespace plenoscene {

class JsonReader;

struct RpvParameters {
  double rho0 = 0;
  double k = 1;
  double theta = 0;  // Θ, Henyey–Greenstein asymmetry; < 0: backward scattering
  double rho_c = 0;  // hot-spot parameter
};

class Rpv final : public DirectionalModel {
 public:
  explicit Rpv(std::vector<RpvParameters> perChannel);

  std::string name() const override { return "rpv"; }
  const RpvParameters& parameters(std::size_t channel) const { return parameters_[channel]; }

 protected:
  double evaluate(const BrfGeometry& g, std::size_t channel) const override;
  std::vector<double> parameterKey(std::size_t channel) const override;
  // ρ = ρ0·M·F + ρ0(1 − ρ_c)·M·F/(1 + G): the tables are shared by every channel with the
  // same k and Θ (components M·F and M·F/(1 + G), weights ρ0 and ρ0(1 − ρ_c)).
  TableGroups tableGroups() const override;
  void evaluateComponents(const BrfGeometry& g, std::size_t representative, double* components) const override;

 private:
  std::vector<RpvParameters> parameters_;
};

// The material object's keys of the scene file (docs/scene-format.md §5; brf_models.h).
std::shared_ptr<const ReflectanceModel> readRpv(const JsonReader& material, const SpectralGrid& grid,
                                                const FileSource& files);

}  // namespace plenoscene
