#include "commands.h"

#include "atmosphere/atmosphere_summary.h"
#include "atmosphere/sensor_above_surface.h"
#include "core/error.h"
#include "scene/scene.h"

#include <fmt/format.h>

#include <memory>

namespace plenoscene::cli {

std::function<void()> addAtmosphereCommand(CLI::App& app) {
  struct Arguments {
    std::string scene;
    std::string output = "atmosphere";
    std::vector<double> surface{0, 0, 0};
    std::vector<double> sensor{0, 0, 1000};
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "atmosphere", "E0, tau_d, direct and diffuse irradiance, tau_u and L_path of a scene's atmosphere (CSV, PNG)");
  command->add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  command->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  command->add_option("--surface", args->surface, "Surface point x y z of the path, world metres")
      ->expected(3)
      ->capture_default_str();
  command->add_option("--sensor", args->sensor, "Sensor position x y z, world metres")
      ->expected(3)
      ->capture_default_str();
  addQuietFlag(command, args->quiet);
  return [command, args] {
    if (!command->parsed()) return;
    const Scene scene = loadScene(args->scene);
    const Vec3d surface(args->surface[0], args->surface[1], args->surface[2]);
    const Vec3d sensor(args->sensor[0], args->sensor[1], args->sensor[2]);
    requireSensorAboveSurface("--sensor", sensor.z, surface.z, "the surface point (--surface)");
    const auto files = writeAtmosphereSummary(*scene.atmosphere, scene.grid, scene.sun, surface, sensor, args->output);
    if (args->quiet) return;
    fmt::print(stderr, "atmosphere: {}\n", scene.atmosphere->description());
    for (const auto& f : files) fmt::print(stderr, "  wrote {}\n", f);
  };
}

}  // namespace plenoscene::cli
