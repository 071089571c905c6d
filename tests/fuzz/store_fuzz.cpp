// Fuzz target: opening a light-field store. Any file must open as a store whose lobes are
// finite or give an InputError; anything else is a finding. Inputs are written as a file, as
// a store on disk is read.
#include "core/error.h"
#include "lightfield/lightfield_store.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/plenoscene_fuzz_" + std::to_string(::getpid()) + ".vdb";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const plenoscene::LightFieldStore store = plenoscene::LightFieldStore::open(path);
    for (float v : store.lobes().radiance) {
      if (!std::isfinite(v)) std::abort();
    }
  } catch (const plenoscene::InputError&) {
  }
  return 0;
}
