#include "io/gdal_error_scope.h"

#include <cpl_error.h>

namespace plenoscene {

GdalErrorScope::GdalErrorScope() {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

GdalErrorScope::~GdalErrorScope() { CPLPopErrorHandler(); }

bool GdalErrorScope::failed() const { return CPLGetLastErrorType() >= CE_Failure; }

std::string GdalErrorScope::lastMessage() const {
  const char* message = CPLGetLastErrorMsg();
  return message && *message ? message : "no message from GDAL";
}

}  // namespace plenoscene
