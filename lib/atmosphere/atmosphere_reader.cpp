#include "atmosphere/atmosphere_reader.h"

#include "atmosphere/table_atmosphere_reader.h"
#include "core/error.h"
#include "core/units.h"

namespace plenoscene {

Sun readSun(const JsonReader& s) {
  Sun sun;
  sun.zenith_rad = radiansFromDegrees(s.numberInRange("zenith_deg", 0, 180));
  sun.azimuth_rad = radiansFromDegrees(s.numberInRange("azimuth_deg", -360, 360, 0));
  s.finish();
  return sun;
}

std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                 const Sun& sun) {
  const std::string model = atmosphere.string("model");
  if (model != "table") atmosphere.fail("model", "\"table\"");
  auto table = readTableAtmosphere(atmosphere, grid);
  if (sun.zenith_rad < kPi / 2) {  // check the table's sun-zenith range now
    try {
      table->directTransmittance(sun.zenith_rad);
    } catch (const InputError& e) {
      throw InputError(atmosphere.where("tau_d") + ": " + e.what() + " (the sun's zenith, /sun/zenith_deg)");
    }
  }
  return table;
}

}  // namespace plenoscene
