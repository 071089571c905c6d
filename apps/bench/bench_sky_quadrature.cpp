// What sky accuracy costs in time (the paper's Table 1): the sky-quadrature sweep of
// `plenoscene study` (lib/study/sky_quadrature_sweep.h) alone — every rule and count on
// every facet, read at the probe facets against references from the same run — printed
// as markdown. Arguments: [scene.json] [--quick]. Not a test: times depend on the machine.
#include "core/freed_memory_reuse.h"
#include "study/study.h"

#include <fmt/format.h>

#include <filesystem>
#include <string>

using namespace plenoscene;

int main(int argc, char** argv) {
  plenoscene::keepFreedMemoryForReuse();
  std::string scenePath = "assets/scenes/sphere-over-ground/scene.json";
  StudyOptions options;
  options.showProgress = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      options.quick = true;
    } else {
      scenePath = arg;
    }
  }
  const StudySession session(scenePath, options, std::filesystem::temp_directory_path().string());
  const StudySection section = runSkyQuadratureSweep(session.context()).section();
  fmt::print("## {}\n\n{}", section.title, section.markdown);
  return 0;
}
