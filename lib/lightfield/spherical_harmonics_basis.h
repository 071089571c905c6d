// Real spherical harmonics up to degree ℓ_max, (ℓ_max + 1)² coefficients, orthonormal on
// the sphere (the convention of Sloan, "Stupid Spherical Harmonics Tricks", 2008), fitted
// by least squares over the visible samples of an equal-area (HEALPix) direction set,
// with a small ridge term so that lobes seen from few directions stay bounded.
#pragma once

#include "lightfield/lobe_basis.h"

#include <cstdint>

namespace plenoscene {

class SphericalHarmonicsBasis final : public LobeBasis {
 public:
  explicit SphericalHarmonicsBasis(int degree);

  std::string name() const override { return "sh"; }
  int order() const override { return degree_; }
  std::size_t size() const override { return static_cast<std::size_t>((degree_ + 1) * (degree_ + 1)); }
  const std::vector<Vec3d>& sampleDirections() const override { return directions_; }
  using LobeBasis::fit;
  void fit(const float* values, std::size_t channels, const float* weights, float* coefficients) const override;
  using LobeBasis::evaluate;
  void evaluate(const float* coefficients, std::size_t channels, const float* areaCoefficients, const Vec3d& direction,
                double* out) const override;
  void formToward(const Vec3d& direction, LobeForm& form) const override;  // Y_k for every k
  bool weightsByArea() const override { return false; }

  // Y_ℓm at a unit direction, all ℓ ≤ ℓ_max, index ℓ(ℓ + 1) + m, to y[0 .. size()); the one
  // evaluation of the harmonics (fit, evaluate and formToward all use it); allocates nothing.
  void evaluateBasis(const Vec3d& direction, double* y) const;

 private:
  std::vector<double> normalEquations(const std::vector<std::uint32_t>& used) const;
  std::vector<float> projectionColumns(const std::vector<double>& factor,
                                        const std::vector<std::uint32_t>& used) const;

  int degree_;
  std::vector<Vec3d> directions_;
  std::vector<double> basisAtSamples_;  // [sample · size + index]
};

}  // namespace plenoscene
