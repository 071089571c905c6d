// A directional lobe: radiance over the sphere of world directions, as a few
// coefficients. The store keeps one lobe per voxel and channel, fitted to samples of the
// voxel's aggregated outgoing radiance; directions from which nothing of the voxel can be
// seen carry zero weight and lie outside the fit. Shared read-only by every thread.
#pragma once

#include "core/direction.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace plenoscene {

// A lobe toward one direction as a sparse linear form of its coefficients,
// value = Σ_j weight[j]·coefficients[index[j]]: one basis evaluation serves every lobe of
// a voxel (all channels and the area lobe), where evaluate() pays it per lobe.
struct LobeForm {
  std::vector<std::uint32_t> index;
  std::vector<double> weight;
};

class LobeBasis {
 public:
  virtual ~LobeBasis() = default;
  virtual std::string name() const = 0;  // "sh" or "healpix"
  virtual int order() const = 0;         // SH degree ℓ_max, or HEALPix N_side
  virtual std::size_t size() const = 0;  // coefficients per lobe

  // The directions at which lobes are sampled to be fitted (unit, world frame).
  virtual const std::vector<Vec3d>& sampleDirections() const = 0;

  // Coefficients of the lobe that best matches values[j] at sampleDirections()[j], where
  // weights[j] > 0 (the voxel's projected area toward direction j); samples of weight 0
  // are outside the fit.
  void fit(const float* values, const float* weights, float* coefficients) const {
    fit(values, 1, weights, coefficients);
  }

  // The same for `channels` lobes that share the weights (a voxel's channels) at once:
  // values[j · channels + c], coefficients[c · size() + k]. The fit is linear in the
  // values, so the channels cost one projection; each channel's coefficients equal a
  // single-channel fit of its values.
  virtual void fit(const float* values, std::size_t channels, const float* weights, float* coefficients) const = 0;

  // The lobe toward a unit direction. `areaCoefficients`, the lobe of the projected
  // area fitted with the same basis, lets a basis weight its interpolation by what can be
  // seen (the HEALPix basis does; SH ignores it).
  double evaluate(const float* coefficients, const float* areaCoefficients, const Vec3d& direction) const {
    double value;
    evaluate(coefficients, 1, areaCoefficients, direction, &value);
    return value;
  }

  // The same for `channels` lobes at once (coefficients[c · size() + k], as fit() writes
  // them), to out[c]: the basis is evaluated toward the direction once for all channels.
  virtual void evaluate(const float* coefficients, std::size_t channels, const float* areaCoefficients,
                        const Vec3d& direction, double* out) const = 0;

  // The form of the area lobe toward a unit direction: A(ω) = Σ weight·A_coefficients.
  virtual void formToward(const Vec3d& direction, LobeForm& form) const = 0;
  // True when a radiance lobe is interpolated with the form's weights times the area
  // coefficients, normalised (HEALPix); false when radiance uses the area form as it is (SH).
  virtual bool weightsByArea() const = 0;
};

// "sh" with degree ℓ_max ≥ 0, or "healpix" with N_side a power of two (lobe_bases.h).
// Throws InputError.
std::unique_ptr<LobeBasis> makeLobeBasis(const std::string& name, int order);

}  // namespace plenoscene
