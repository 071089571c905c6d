# Writes REVISION_FILE, a header defining PLENOSCENE_GIT_REVISION: the source tree's
# `git describe --always --dirty`, or "unknown" outside a git checkout. The file is rewritten
# only when the revision changes, so an unchanged tree recompiles nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR revision STREQUAL "")
  set(revision "unknown")
endif()
file(CONFIGURE OUTPUT "${REVISION_FILE}" CONTENT "#define PLENOSCENE_GIT_REVISION \"@revision@\"\n" @ONLY)
