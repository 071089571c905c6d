#include "io/io_library_versions.h"

#include <OpenEXR/OpenEXRConfig.h>
#include <cairo.h>
#include <gdal.h>
#include <png.h>

namespace plenoscene {

std::vector<std::pair<std::string, std::string>> ioLibraryVersions() {
  return {{"cairo", cairo_version_string()},
          {"libpng", png_get_libpng_ver(nullptr)},
          {"OpenEXR", OPENEXR_VERSION_STRING},
          {"GDAL", GDALVersionInfo("RELEASE_NAME")}};
}

}  // namespace plenoscene
