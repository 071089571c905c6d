#include "reflectance/material_reader.h"

#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "reflectance/lambertian.h"

#include <fmt/format.h>

namespace plenoscene {

std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid,
                                 double lo, double hi) {
  if (parent.isNumber(key)) {
    return std::vector<double>(grid.size(), parent.numberInRange(key, lo, hi));
  }
  const JsonReader s = parent.object(key);
  const std::vector<double> wavelengths = s.numbers("wavelengths_nm");
  const std::vector<double> values = s.nonNegativeNumbers("values", wavelengths.size());
  for (double v : values) {
    if (v < lo || v > hi) s.fail("values", fmt::format("numbers in [{}, {}]", lo, hi));
  }
  s.finish();
  return TabulatedSpectrum(parent.where(key), wavelengths, values).sampledOn(grid);
}

std::vector<Material> readMaterials(const JsonReader& m, const SpectralGrid& grid) {
  std::vector<Material> materials;
  for (const std::string& name : m.keys()) {
    const JsonReader item = m.object(name);
    Material material;
    material.name = name;
    const std::string model = item.string("model", "lambertian");
    if (model != "lambertian") item.fail("model", "\"lambertian\"");
    material.reflectance = std::make_shared<Lambertian>(readSpectrum(item, "reflectance", grid, 0, 1));
    item.finish();
    materials.push_back(std::move(material));
  }
  if (materials.empty()) throw InputError(m.whereSelf() + ": define at least one material");
  m.finish();
  return materials;
}

}  // namespace plenoscene
