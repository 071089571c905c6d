#include "atmosphere/atmosphere_reader.h"

#include "atmosphere/atmosphere_models.h"
#include "atmosphere/solar_geometry.h"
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
    // In the world frame, whose +y is the CRS's grid north: a true bearing β is the grid
    // bearing β − γ, so the azimuth from East counter-clockwise grows by γ.
    sun.meridianConvergence_deg = s.numberInRange("meridian_convergence_deg", -10, 10, 0);
    sun.azimuth_rad = position.azimuth_rad + radiansFromDegrees(sun.meridianConvergence_deg);
    sun.dayOfYear = dayOfYear(t);
    sun.hasLocation = true;
  } else {
    for (const char* key : {"latitude_deg", "longitude_deg", "meridian_convergence_deg"}) {
      if (s.has(key)) s.fail(key, "latitude_deg, longitude_deg and meridian_convergence_deg only with date_time_utc");
    }
    sun.zenith_rad = radiansFromDegrees(s.numberInRange("zenith_deg", 0, 180));
    sun.azimuth_rad = radiansFromDegrees(s.numberInRange("azimuth_deg", -360, 360, 0));
  }
  s.finish();
  return sun;
}

std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid,
                                                 const Sun& sun) {
  return readAtmosphere(atmosphere, grid, sun, DiskFiles(atmosphere.file()));
}

std::shared_ptr<const Atmosphere> readAtmosphere(const JsonReader& atmosphere, const SpectralGrid& grid, const Sun& sun,
                                                 const FileSource& files) {
  return atmosphereModels().get(atmosphere, "model")(atmosphere, grid, sun, files);
}

}  // namespace plenoscene
