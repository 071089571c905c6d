#include "core/build_revision.h"

#include "plenoscene_revision.h"  // generated at every build by cmake/write_revision.cmake

namespace plenoscene {

const char* buildRevision() { return PLENOSCENE_GIT_REVISION; }

}  // namespace plenoscene
