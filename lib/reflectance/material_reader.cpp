#include "reflectance/material_reader.h"

#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "reflectance/brf_models.h"

#include <fmt/format.h>

namespace plenoscene {

std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid, double lo,
                                 double hi) {
  if (parent.isNumber(key)) {
    return std::vector<double>(grid.size(), parent.numberInRange(key, lo, hi));
  }
  const JsonReader s = parent.object(key);
  const std::vector<double> wavelengths = s.numbers("wavelengths_nm");
  const std::vector<double> values = s.numbers("values", wavelengths.size());
  for (double v : values) {
    if (v < lo || v > hi) s.fail("values", fmt::format("numbers in [{}, {}]", lo, hi));
  }
  s.finish();
  return TabulatedSpectrum(parent.where(key), wavelengths, values).sampledOn(grid);
}

std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid, double lo,
                                 double hi, double fallback) {
  if (!parent.has(key)) return std::vector<double>(grid.size(), fallback);
  return readSpectrum(parent, key, grid, lo, hi);
}

std::shared_ptr<const ReflectanceModel> readReflectanceModel(const JsonReader& item, const SpectralGrid& grid,
                                                             const FileSource& files) {
  const BrfReader read = brfModels().get(item, "model", "lambertian");
  std::shared_ptr<const ReflectanceModel> reflectance = read(item, grid, files);
  item.finish();
  return reflectance;
}

std::vector<Material> readMaterials(const JsonReader& m, const SpectralGrid& grid, const FileSource& files) {
  std::vector<Material> materials;
  for (const std::string& name : m.keys()) {
    Material material;
    material.name = name;
    material.reflectance = readReflectanceModel(m.object(name), grid, files);
    materials.push_back(std::move(material));
  }
  if (materials.empty()) throw InputError(m.whereSelf() + ": define at least one material");
  m.finish();
  return materials;
}

std::vector<Material> readMaterials(const JsonReader& m, const SpectralGrid& grid) {
  return readMaterials(m, grid, DiskFiles(m.file()));
}

}  // namespace plenoscene
