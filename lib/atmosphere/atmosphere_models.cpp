#include "atmosphere/atmosphere_models.h"

#include "atmosphere/clear_sky_atmosphere_reader.h"
#include "atmosphere/table_atmosphere_reader.h"

namespace plenoscene {

const Registry<AtmosphereReader>& atmosphereModels() {
  static const Registry<AtmosphereReader> models = [] {
    Registry<AtmosphereReader> r("atmosphere models", "scene file: /atmosphere/model");
    r.add("clear_sky", "built in: SPCTRAL2 with Bodhaine Rayleigh, CIE sky, single-scattering path radiance",
          readClearSkyAtmosphereModel);
    r.add("table", "tables inline, from CSV files or from libRadtran uvspec output", readTableAtmosphereModel);
    return r;
  }();
  return models;
}

}  // namespace plenoscene
