// Fuzz target: the scene reader. Any input must give a scene whose facets are finite, or an
// InputError; anything else (another exception, a crash, a sanitizer report) is a finding.
#include "core/error.h"
#include "core/json_reader.h"
#include "core/memory_budget.h"
#include "scene/scene.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  plenoscene::capMemoryBudget(std::uint64_t{256} << 20);  // meshes beyond 256 MiB are refused, not built
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const plenoscene::Scene scene =
        plenoscene::sceneFromJson(plenoscene::JsonReader::parseText(text, "fuzz.json"), "fuzz.json", PLENOSCENE_CORPUS);
    for (std::size_t f = 0; f < scene.facets.size(); ++f) {
      if (scene.facets.valid[f] && !std::isfinite(scene.facets.area_m2[f])) std::abort();
    }
  } catch (const plenoscene::InputError&) {
  }
  return 0;
}
