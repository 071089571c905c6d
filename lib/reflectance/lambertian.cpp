#include "reflectance/lambertian.h"

#include "core/units.h"
#include "reflectance/material_reader.h"

namespace plenoscene {

Lambertian::Lambertian(std::vector<double> reflectance) : reflectance_(std::move(reflectance)) {
  for (double rho : reflectance_) reflectanceOverPi_.push_back(static_cast<float>(rho / kPi));
}

void Lambertian::radianceFromDirectional(const float* E, const Vec3d&, const Vec3d&, float* L) const {
  for (std::size_t c = 0; c < reflectanceOverPi_.size(); ++c) L[c] = reflectanceOverPi_[c] * E[c];
}

void Lambertian::radianceFromDiffuse(const float* E, const Vec3d&, float* L) const {
  for (std::size_t c = 0; c < reflectanceOverPi_.size(); ++c) L[c] = reflectanceOverPi_[c] * E[c];
}

std::shared_ptr<const ReflectanceModel> readLambertian(const JsonReader& item, const SpectralGrid& grid,
                                                       const FileSource&) {
  return std::make_shared<Lambertian>(readSpectrum(item, "reflectance", grid, 0, 1));
}

}  // namespace plenoscene
