#include "io/coordinate_reference.h"

#include "core/error.h"
#include "io/gdal_error_scope.h"

#include <cpl_conv.h>
#include <ogr_spatialref.h>

#include <memory>

namespace plenoscene {

std::string crsAsWkt(const std::string& crs) {
  GdalErrorScope errors;
  OGRSpatialReference reference;
  const char* inputOptions[] = {"ALLOW_NETWORK_ACCESS=NO", "ALLOW_FILE_ACCESS=NO", nullptr};
  if (reference.SetFromUserInput(crs.c_str(), inputOptions) != OGRERR_NONE) {
    throw InputError("geo-reference crs \"" + crs + "\": not a coordinate reference system GDAL/PROJ knows (" +
                     errors.lastMessage() + "); expected e.g. \"EPSG:32631\", a WKT or a PROJ string");
  }
  char* text = nullptr;
  const char* exportOptions[] = {"FORMAT=WKT2_2018", nullptr};
  const OGRErr exported = reference.exportToWkt(&text, exportOptions);
  const std::unique_ptr<char, decltype(&CPLFree)> owned(text, &CPLFree);
  if (exported != OGRERR_NONE || !text) {
    throw InputError("geo-reference crs \"" + crs + "\": GDAL cannot express it as WKT (" + errors.lastMessage() + ")");
  }
  return text;
}

}  // namespace plenoscene
