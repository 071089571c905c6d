// Radiance at the centres of the 12·N_side² equal-area HEALPix pixels (Górski et al. 2005,
// ApJ 622:759; libhealpix-cxx), interpolated between the four nearest pixel centres by
// HEALPix's own bilinear rule, weighted by the projected area at each node so that a node
// from which nothing is seen does not pull the lobe toward zero. Reproduces its nodes
// exactly.
#pragma once

#include "lightfield/lobe_basis.h"

#include <memory>

namespace plenoscene {

class HealpixBasis final : public LobeBasis {
 public:
  explicit HealpixBasis(int nside);
  ~HealpixBasis() override;

  std::string name() const override { return "healpix"; }
  int order() const override { return nside_; }
  std::size_t size() const override { return directions_.size(); }
  const std::vector<Vec3d>& sampleDirections() const override { return directions_; }
  using LobeBasis::fit;
  void fit(const float* values, std::size_t channels, const float* weights, float* coefficients) const override;
  using LobeBasis::evaluate;
  void evaluate(const float* coefficients, std::size_t channels, const float* areaCoefficients, const Vec3d& direction,
                double* out) const override;
  void formToward(const Vec3d& direction, LobeForm& form) const override;  // the four bilinear weights
  bool weightsByArea() const override { return true; }

  // The HEALPix pixel centres, unit vectors (z = world Up), in RING order.
  static std::vector<Vec3d> pixelCentres(int nside);

 private:
  struct Impl;
  int nside_;
  std::unique_ptr<Impl> impl_;
  std::vector<Vec3d> directions_;
};

}  // namespace plenoscene
