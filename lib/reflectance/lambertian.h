// A Lambertian reflector: ρ(ω_i, ω_o, λ) = ρ(λ) in every direction, so the radiance it
// sends toward any direction is ρ·E/π whatever the incident distribution.
#pragma once

#include "io/file_source.h"

#include "core/spectral_grid.h"
#include "reflectance/reflectance_model.h"

namespace plenoscene {

class JsonReader;

class Lambertian final : public ReflectanceModel {
 public:
  explicit Lambertian(std::vector<double> reflectance);  // per channel, in [0, 1]

  std::string name() const override { return "lambertian"; }
  std::size_t channels() const override { return reflectance_.size(); }
  double brf(const Vec3d&, const Vec3d&, std::size_t channel) const override { return reflectance_[channel]; }
  bool isotropic() const override { return true; }
  double largestAlbedo(std::size_t channel) const override { return reflectance_[channel]; }
  double directionalAlbedo(const Vec3d& toIncident_local, std::size_t channel) const override {
    return toIncident_local.z > 0 ? reflectance_[channel] : 0.0;
  }
  void radianceFromDirectional(const float* E, const Vec3d&, const Vec3d&, float* L) const override;
  void radianceFromDiffuse(const float* E, const Vec3d&, float* L) const override;

  const std::vector<double>& reflectance() const { return reflectance_; }

 private:
  std::vector<double> reflectance_;
  std::vector<float> reflectanceOverPi_;
};

// The material object's keys of the scene file (docs/scene-format.md §5; brf_models.h).
std::shared_ptr<const ReflectanceModel> readLambertian(const JsonReader& material, const SpectralGrid& grid,
                                                       const FileSource& files);

}  // namespace plenoscene
