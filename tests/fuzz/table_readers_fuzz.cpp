// Fuzz target: the text tables (the CSV reader, libRadtran's uvspec output). Any input must
// give finite numbers or an InputError; anything else is a finding.
#include "atmosphere/libradtran_output.h"
#include "core/error.h"
#include "io/csv_table.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& row : plenoscene::parseCsvTable(text, "fuzz.csv").rows) {
      for (double v : row) {
        if (!std::isfinite(v)) std::abort();
      }
    }
  } catch (const plenoscene::InputError&) {
  }
  try {
    for (const auto& s : plenoscene::parseLibradtranOutput(text, "fuzz.out")) {
      if (!std::isfinite(s.edn) || !std::isfinite(s.edir) || !std::isfinite(s.eup)) std::abort();
    }
  } catch (const plenoscene::InputError&) {
  }
  return 0;
}
