// The sources a binary was built from: plenoscene's version and the git revision, for
// `plenoscene --version` and report.json.
#pragma once

namespace plenoscene {

// `git describe --always --dirty` of the source tree at build time, e.g. "1ba5ce8a2f31-dirty";
// "unknown" when it was built outside a git checkout.
const char* buildRevision();

}  // namespace plenoscene
