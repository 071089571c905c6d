#include "reflectance/material_reader.h"

#include "core/error.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"
#include "reflectance/lambertian.h"
#include "reflectance/ross_li.h"
#include "reflectance/rpv.h"
#include "reflectance/tabulated_brf.h"

#include <fmt/format.h>

#include <filesystem>

namespace plenoscene {

std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid,
                                 double lo, double hi) {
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

std::vector<double> readSpectrum(const JsonReader& parent, const std::string& key, const SpectralGrid& grid,
                                 double lo, double hi, double fallback) {
  if (!parent.has(key)) return std::vector<double>(grid.size(), fallback);
  return readSpectrum(parent, key, grid, lo, hi);
}

namespace {

std::shared_ptr<const ReflectanceModel> readRpv(const JsonReader& item, const SpectralGrid& grid) {
  const std::vector<double> rho0 = readSpectrum(item, "rho0", grid, 0, 1);
  const std::vector<double> k = readSpectrum(item, "k", grid, 0, 2);
  const std::vector<double> theta = readSpectrum(item, "theta", grid, -0.99, 0.99);
  const bool hasRhoC = item.has("rho_c");
  const std::vector<double> rhoC = hasRhoC ? readSpectrum(item, "rho_c", grid, 0, 1) : rho0;
  std::vector<RpvParameters> p(grid.size());
  for (std::size_t c = 0; c < grid.size(); ++c) {
    if (k[c] <= 0) item.fail("k", fmt::format("k > 0 at {}", grid.label(c)));
    p[c] = {rho0[c], k[c], theta[c], rhoC[c]};
  }
  return std::make_shared<Rpv>(std::move(p));
}

std::shared_ptr<const ReflectanceModel> readRossLi(const JsonReader& item, const SpectralGrid& grid) {
  const std::vector<double> fIso = readSpectrum(item, "f_iso", grid, 0, 1);
  const std::vector<double> fVol = readSpectrum(item, "f_vol", grid, 0, 1, 0.0);
  const std::vector<double> fGeo = readSpectrum(item, "f_geo", grid, 0, 1, 0.0);
  RossLiShape shape;
  shape.hotSpot = item.boolean("hotspot", false);
  shape.hotSpotWidth_rad = radiansFromDegrees(item.numberInRange("hotspot_width_deg", 0.01, 90, 1.5));
  shape.heightOverWidth = item.numberInRange("h_over_b", 0.01, 100, 2.0);
  shape.widthOverRadius = item.numberInRange("b_over_r", 0.01, 100, 1.0);
  std::vector<RossLiParameters> p(grid.size());
  for (std::size_t c = 0; c < grid.size(); ++c) p[c] = {fIso[c], fVol[c], fGeo[c]};
  return std::make_shared<RossLi>(std::move(p), shape);
}

std::shared_ptr<const ReflectanceModel> readTabulated(const JsonReader& item, const SpectralGrid& grid,
                                                      const std::string& baseDirectory) {
  std::filesystem::path file(item.string("file"));
  if (file.is_relative()) file = std::filesystem::path(baseDirectory) / file;
  const std::string beyond = item.string("zenith_beyond_table", "error");
  if (beyond != "error" && beyond != "clamp") item.fail("zenith_beyond_table", "\"error\" or \"clamp\"");
  try {
    return TabulatedBrf::fromCsv(file.string(), grid, beyond == "clamp");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", item.where("file"), e.what()));
  }
}

}  // namespace

std::shared_ptr<const ReflectanceModel> readReflectanceModel(const JsonReader& item, const SpectralGrid& grid,
                                                             const std::string& baseDirectory) {
  const std::string model = item.string("model", "lambertian");
  std::shared_ptr<const ReflectanceModel> reflectance;
  if (model == "lambertian") {
    reflectance = std::make_shared<Lambertian>(readSpectrum(item, "reflectance", grid, 0, 1));
  } else if (model == "rpv") {
    reflectance = readRpv(item, grid);
  } else if (model == "ross_li") {
    reflectance = readRossLi(item, grid);
  } else if (model == "tabulated") {
    reflectance = readTabulated(item, grid, baseDirectory);
  } else {
    item.fail("model", "one of \"lambertian\", \"rpv\", \"ross_li\", \"tabulated\"");
  }
  item.finish();
  return reflectance;
}

std::vector<Material> readMaterials(const JsonReader& m, const SpectralGrid& grid, const std::string& baseDirectory) {
  std::vector<Material> materials;
  for (const std::string& name : m.keys()) {
    Material material;
    material.name = name;
    material.reflectance = readReflectanceModel(m.object(name), grid, baseDirectory);
    materials.push_back(std::move(material));
  }
  if (materials.empty()) throw InputError(m.whereSelf() + ": define at least one material");
  m.finish();
  return materials;
}

std::vector<Material> readMaterials(const JsonReader& m, const SpectralGrid& grid) {
  return readMaterials(m, grid, std::filesystem::path(m.file()).parent_path().string());
}

}  // namespace plenoscene
