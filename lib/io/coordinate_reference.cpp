#include "io/coordinate_reference.h"

#include "core/error.h"
#include "core/units.h"
#include "io/gdal_error_scope.h"

#include <cpl_conv.h>
#include <fmt/format.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

namespace plenoscene {

namespace {

void importCrs(const std::string& crs, OGRSpatialReference& reference, const GdalErrorScope& errors) {
  const char* inputOptions[] = {"ALLOW_NETWORK_ACCESS=NO", "ALLOW_FILE_ACCESS=NO", nullptr};
  if (reference.SetFromUserInput(crs.c_str(), inputOptions) != OGRERR_NONE) {
    throw InputError("geo-reference crs \"" + crs + "\": not a coordinate reference system GDAL/PROJ knows (" +
                     errors.lastMessage() + "); expected e.g. \"EPSG:32631\", a WKT or a PROJ string");
  }
  reference.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting or longitude
}

}  // namespace

std::string crsAsWkt(const std::string& crs) {
  GdalErrorScope errors;
  OGRSpatialReference reference;
  importCrs(crs, reference, errors);
  char* text = nullptr;
  const char* exportOptions[] = {"FORMAT=WKT2_2018", nullptr};
  const OGRErr exported = reference.exportToWkt(&text, exportOptions);
  const std::unique_ptr<char, decltype(&CPLFree)> owned(text, &CPLFree);
  if (exported != OGRERR_NONE || !text) {
    throw InputError("geo-reference crs \"" + crs + "\": GDAL cannot express it as WKT (" + errors.lastMessage() + ")");
  }
  return text;
}

double meridianConvergence_deg(const std::string& crs, double latitude_deg, double longitude_deg) {
  GdalErrorScope errors;
  OGRSpatialReference grid;
  importCrs(crs, grid, errors);
  if (!grid.IsProjected()) return 0;
  const std::unique_ptr<OGRSpatialReference, decltype(&OSRRelease)> geographic(grid.CloneGeogCS(), &OSRRelease);
  geographic->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const std::unique_ptr<OGRCoordinateTransformation, decltype(&OCTDestroyCoordinateTransformation)> toGrid(
      OGRCreateCoordinateTransformation(geographic.get(), &grid), &OCTDestroyCoordinateTransformation);
  const double northward_deg = 10.0 / 111'000;  // about 10 m of latitude
  double x[2] = {longitude_deg, longitude_deg}, y[2] = {latitude_deg, latitude_deg + northward_deg};
  if (!toGrid || !toGrid->Transform(2, x, y)) {
    throw InputError(
        fmt::format("geo-reference crs \"{}\": GDAL/PROJ cannot place latitude {}°, longitude {}° in it ({})", crs,
                    latitude_deg, longitude_deg, errors.lastMessage()));
  }
  // True north in grid coordinates is (−sin γ, cos γ).
  return degreesFromRadians(std::atan2(-(x[1] - x[0]), y[1] - y[0]));
}

}  // namespace plenoscene
