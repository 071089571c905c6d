// `plenoscene brf`: evaluates a reflectance model on an angle grid so users can see a
// material before they use it (docs/reflectance.md §5): a CSV in the tabulated-BRF format,
// BRF against view zenith in the principal plane for several incidence zeniths (like the
// paper's Fig. 5), and a polar plot of BRF over the view hemisphere for one incidence.
#include "commands.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/colormap.h"
#include "io/plot.h"
#include "reflectance/brf_table.h"
#include "reflectance/material_reader.h"
#include "scene/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace plenoscene::cli {

namespace {

// "key=value": a number, a JSON object/array, or else a string.
void addParameter(nlohmann::json& material, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("--param {}: expected key=value, e.g. rho0=0.183", text));
  }
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  try {
    std::size_t used = 0;
    const double number = std::stod(value, &used);
    if (used == value.size()) {
      material[key] = number;
      return;
    }
  } catch (const std::exception&) {
  }
  if (!value.empty() && (value[0] == '{' || value[0] == '[')) {
    try {
      material[key] = nlohmann::json::parse(value);
      return;
    } catch (const std::exception& e) {
      throw InputError(fmt::format("--param {}: not valid JSON: {}", text, e.what()));
    }
  }
  material[key] = value == "true"    ? nlohmann::json(true)
                  : value == "false" ? nlohmann::json(false)
                                     : nlohmann::json(value);
}

// BRF against signed view zenith in the principal plane: negative = forward (φ = 180°),
// positive = backscatter (φ = 0°, the sun's side), one curve per incidence zenith.
void writePrincipalPlane(const std::string& path, const ReflectanceModel& m, std::size_t c,
                         const std::vector<double>& incidences, const std::string& title) {
  PlotPanel panel;
  panel.x = {"view zenith (°): < 0 forward (φ = 180°), > 0 backscatter (φ = 0°)"};
  panel.x.min = -90, panel.x.max = 90;
  panel.x.ticks = {-90, -60, -30, 0, 30, 60, 90};
  panel.y = {"BRF (dimensionless)"};
  panel.y.includeZero = true;
  for (std::size_t k = 0; k < incidences.size(); ++k) {
    if (incidences[k] >= 90) continue;  // grazing light: no curve to read
    PlotSeries s{fmt::format("θi = {:g}°", incidences[k]), {}};
    for (int step = -180; step <= 180; ++step) {
      s.points.emplace_back(0.5 * step, brfAt(m, incidences[k], std::abs(step) * 0.5, step < 0 ? 180 : 0, c));
    }
    s.colour = viridisColour(incidences.size() > 1 ? 0.9 * double(k) / double(incidences.size() - 1) : 0.0);
    s.marker = MarkerShape::None;
    panel.series.push_back(std::move(s));
  }
  writeFigure(path, Figure{title, 860, 560, {{panel}}});
}

// BRF over the view hemisphere for one incidence: radius ∝ view zenith, φ = 0
// (backscatter, toward the sun) to the right, counter-clockwise.
void writePolar(const std::string& path, const ReflectanceModel& m, std::size_t c, double zi,
                const std::string& title) {
  const int radius = 220, margin = 40, side = 2 * (radius + margin), centre = radius + margin;
  std::vector<double> values(std::size_t(side) * side, -1);
  double lo = INFINITY, hi = -INFINITY;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const double dx = x + 0.5 - centre, dy = y + 0.5 - centre;
      const double r = std::hypot(dx, dy) / radius;
      if (r > 1) continue;
      const double v = brfAt(m, zi, std::min(90.0, 90 * r), degreesFromRadians(std::atan2(-dy, dx)), c);
      values[std::size_t(y) * side + x] = v;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!(hi > lo)) hi = lo + 1;
  constexpr std::uint32_t kOutside = 0xFF000000u;
  std::vector<std::uint32_t> pixels(values.size(), kOutside);
  for (std::size_t p = 0; p < values.size(); ++p) {
    if (values[p] < 0) continue;
    const auto rgb = viridis((values[p] - lo) / (hi - lo));
    pixels[p] = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
  }
  const RasterFigure figure{title,
                            {"radius: view zenith (rings at 30°, 60°, 90°); around: relative azimuth φ, "
                             "0° (backscatter) to the right; red circle: the hot spot"},
                            side,
                            side,
                            {{lo, hi, "BRF (dimensionless)"}}};
  const RasterLayout layout = layoutRasterFigure(figure);
  Canvas canvas(layout.width, layout.height);
  const double cx = layout.image.x0 + centre, cy = layout.image.y0 + centre;
  canvas.pixels(int(layout.image.x0), int(layout.image.y0), side, side, pixels.data(), kOutside);
  for (int ring = 30; ring <= 90; ring += 30) canvas.circle(cx, cy, radius * ring / 90.0, {1, 1, 1}, 0.8);
  canvas.circle(cx + radius * zi / 90.0, cy, 5, {1, 0, 0}, 2);  // the sun's mirror position: the hot spot
  const auto label = [&](const char* text, double x, double y, Align align) {
    const TextLayout t = fitText(text, kTickText_px, margin * 2);
    canvas.text(t, x, y - 0.5 * t.height, align);
  };
  label("0°", cx + radius + 6, cy, Align::Start);
  label("180°", cx - radius - 6, cy, Align::End);
  label("90°", cx, cy - radius - 12, Align::Centre);
  label("270°", cx, cy + radius + 12, Align::Centre);
  drawRasterFrame(canvas, figure, layout);
  canvas.writePng(path);
}

}  // namespace

std::function<void()> addBrfCommand(CLI::App& app) {
  struct Arguments {
    std::string scene;
    std::string material;
    std::string model;
    std::vector<std::string> params;
    std::vector<double> wavelengths_nm{550};
    BrfTableAngles angles;
    double polarIncidence_deg = 30;
    std::size_t channel = 0;
    std::string output = "brf";
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command =
      app.add_subcommand("brf", "Evaluate a reflectance model (BRF, formula 7) on an angle grid: CSV and PNG plots");
  command->add_option("scene", args->scene, "Scene file whose material to evaluate (with --material)");
  command->add_option("--material", args->material, "Name of the material in the scene file");
  command->add_option("--model", args->model, "Without a scene: lambertian, rpv, ross_li or tabulated");
  command->add_option("--param", args->params,
                      "Without a scene: a model parameter key=value as in the scene format, e.g. rho0=0.183 "
                      "(repeat the option)");
  command->add_option("--wavelengths-nm", args->wavelengths_nm, "Without a scene: wavelengths to evaluate")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--incidence-deg", args->angles.incidence_deg, "Incidence zeniths (CSV and principal plane)")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--view-step-deg", args->angles.viewStep_deg, "View zenith step of the CSV")
      ->capture_default_str();
  command->add_option("--azimuth-step-deg", args->angles.azimuthStep_deg, "Relative azimuth step of the CSV")
      ->capture_default_str();
  command->add_option("--polar-incidence-deg", args->polarIncidence_deg, "Incidence zenith of the polar plot")
      ->capture_default_str();
  command->add_option("--channel", args->channel, "Channel (index into the wavelengths) of the plots")
      ->capture_default_str();
  command->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  addQuietFlag(command, args->quiet);
  return [command, args] {
    if (!command->parsed()) return;
    const auto inRange = [](const char* what, double v, double lo, double hi) {
      if (!(v >= lo && v <= hi))
        throw InputError(fmt::format("{}: expected a value in [{}, {}], got {}", what, lo, hi, v));
    };
    for (double zi : args->angles.incidence_deg) inRange("--incidence-deg", zi, 0, 90);
    inRange("--polar-incidence-deg", args->polarIncidence_deg, 0, 90);
    inRange("--view-step-deg", args->angles.viewStep_deg, 0.1, 90);
    inRange("--azimuth-step-deg", args->angles.azimuthStep_deg, 0.1, 360);

    SpectralGrid grid;
    std::shared_ptr<const ReflectanceModel> model;
    std::string label;
    if (!args->scene.empty()) {
      if (args->material.empty()) throw InputError("brf: name the scene's material to evaluate with --material");
      if (!args->model.empty() || !args->params.empty()) {
        throw InputError("brf: give either a scene file and --material, or --model and --param, not both");
      }
      Scene scene = loadScene(args->scene);
      grid = scene.grid;
      std::vector<std::string> names;
      for (const Material& m : scene.materials) {
        names.push_back(m.name);
        if (m.name == args->material) model = m.reflectance;
      }
      if (!model) {
        throw InputError(fmt::format("{}: no material \"{}\"; the scene defines: {}", args->scene, args->material,
                                     fmt::join(names, ", ")));
      }
      label = fmt::format("{} ({})", args->material, model->name());
    } else {
      if (args->model.empty()) throw InputError("brf: give a scene file and --material, or --model and --param");
      nlohmann::json material = {{"model", args->model}};
      for (const std::string& p : args->params) addParameter(material, p);
      grid = SpectralGrid::fromList(args->wavelengths_nm);
      const JsonReader reader(material, "command line", "/material");
      model = readReflectanceModel(reader, grid, DiskFiles::inFolder(std::filesystem::current_path().string()));
      label = args->model;
    }
    if (args->channel >= grid.size()) {
      throw InputError(fmt::format("--channel {}: the spectral grid has {} channels", args->channel, grid.size()));
    }
    std::filesystem::create_directories(args->output);

    const std::string base = (std::filesystem::path(args->output) / "brf").string();
    writeTextFileAtomically(base + ".csv", brfTableText(*model, grid, args->angles, label));
    const std::string wl = grid.label(args->channel);
    writePrincipalPlane(base + "_principal_plane_" + wl + ".png", *model, args->channel, args->angles.incidence_deg,
                        fmt::format("{} at {}: BRF in the principal plane", label, wl));
    writePolar(base + fmt::format("_polar_{:g}deg_", args->polarIncidence_deg) + wl + ".png", *model, args->channel,
               args->polarIncidence_deg,
               fmt::format("{} at {}: BRF over the view hemisphere, θi = {:g}°", label, wl, args->polarIncidence_deg));
    if (args->quiet) return;
    std::string albedo;
    for (std::size_t c = 0; c < grid.size(); ++c) {
      albedo += fmt::format(" {}: {:.4f}", grid.label(c), model->directionalAlbedo({0, 0, 1}, c));
    }
    fmt::print(stderr, "brf: {}; albedo at normal incidence{}; results in {}/\n", label, albedo, args->output);
  };
}

}  // namespace plenoscene::cli
