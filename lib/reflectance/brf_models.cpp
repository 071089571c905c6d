#include "reflectance/brf_models.h"

#include "reflectance/lambertian.h"
#include "reflectance/ross_li.h"
#include "reflectance/rpv.h"
#include "reflectance/tabulated_brf.h"

namespace plenoscene {

const Registry<BrfReader>& brfModels() {
  static const Registry<BrfReader> models = [] {
    Registry<BrfReader> r("BRF models", "scene file: /materials/<name>/model");
    r.add("lambertian", "the same reflectance toward every direction (reflectance)", readLambertian);
    r.add("rpv", "Rahman–Pinty–Verstraete with hot spot (rho0, k, theta, rho_c)", readRpv);
    r.add("ross_li", "Ross-Thick/Li-Sparse-Reciprocal kernels, MODIS (f_iso, f_vol, f_geo)", readRossLi);
    r.add("tabulated", "a measured BRF table from a CSV file (file)", readTabulatedBrf);
    return r;
  }();
  return models;
}

}  // namespace plenoscene
