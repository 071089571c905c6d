#include "atmosphere/atmosphere_reader.h"

#include "atmosphere/clear_sky_atmosphere_reader.h"
#include "atmosphere/solar_geometry.h"
#include "atmosphere/table_atmosphere_reader.h"
#include "core/error.h"
#include "core/units.h"

namespace plenoscene {

Sun readSun(const JsonReader& s) {
  Sun sun;
  if (s.has("date_time_utc")) {
    // The position from date, time and place (solar_geometry.h: NOAA, about 0.01°).
    if (s.has("zenith_deg")) s.fail("zenith_deg", "either zenith_deg/azimuth_deg or date_time_utc, not both");
    if (s.has("azimuth_deg")) s.fail("azimuth_deg", "either zenith_deg/azimuth_deg or date_time_utc, not both");
    const UtcTime t = parseUtcTime(s.string("date_time_utc"), s.where("date_time_utc"));
    sun.latitude_deg = s.numberInRange("latitude_deg", -90, 90);
    sun.longitude_deg = s.numberInRange("longitude_deg", -180, 360);
    const Sun position = sunPosition(t, sun.latitude_deg, sun.longitude_deg);
    sun.zenith_rad = position.zenith_rad;
    sun.azimuth_rad = position.azimuth_rad;
    sun.dayOfYear = dayOfYear(t);
    sun.hasLocation = true;
  } else {
    for (const char* key : {"latitude_deg", "longitude_deg"}) {
      if (s.has(key)) s.fail(key, "latitude_deg and longitude_deg only with date_time_utc");
    }
    sun.zenith_rad = radiansFromDegrees(s.numberInRange("zenith_deg", 0, 180));
    sun.azimuth_rad = radiansFromDegrees(s.numberInRange("azimuth_deg", -360, 360, 0));
  }
  s.finish();
  return sun;
}

std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                 const Sun& sun) {
  const std::string model = atmosphere.string("model");
  if (model == "clear_sky") return readClearSkyAtmosphere(atmosphere, grid, sun);
  if (model != "table") atmosphere.fail("model", "\"clear_sky\" or \"table\"");
  auto table = readTableAtmosphere(atmosphere, grid, sun);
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
