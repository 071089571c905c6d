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
#include "io/png_writer.h"
#include "reflectance/directional_model.h"
#include "reflectance/material_reader.h"
#include "scene/scene.h"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace plenoscene::cli {

namespace {

double brfAt(const ReflectanceModel& m, double zi_deg, double zo_deg, double phi_deg, std::size_t c) {
  const auto [in, out] = directionsFromAngles(radiansFromDegrees(zi_deg), radiansFromDegrees(zo_deg),
                                              radiansFromDegrees(phi_deg));
  return m.brf(in, out, c);
}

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
  material[key] = value == "true" ? nlohmann::json(true) : value == "false" ? nlohmann::json(false) : nlohmann::json(value);
}

void drawText(cairo_t* cr, double x, double y, const std::string& text, double size) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

void setViridis(cairo_t* cr, double t) {
  const auto rgb = viridis(t);
  cairo_set_source_rgb(cr, rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
}

void writeSurface(cairo_surface_t* surface, const std::string& path) {
  cairo_surface_flush(surface);
  try {
    writePngRgb24(path, cairo_image_surface_get_width(surface), cairo_image_surface_get_height(surface),
                  cairo_image_surface_get_data(surface), cairo_image_surface_get_stride(surface));
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

// BRF against signed view zenith in the principal plane: negative = forward (φ = 180°),
// positive = backscatter (φ = 0°, the sun's side), one curve per incidence zenith.
void writePrincipalPlane(const std::string& path, const ReflectanceModel& m, std::size_t c,
                         const std::vector<double>& incidences, const std::string& title) {
  const int width = 760, height = 520, left = 70, right = 170, top = 50, bottom = 60;
  const int plotW = width - left - right, plotH = height - top - bottom;
  std::vector<std::vector<double>> curves;
  double hi = 0;
  for (double zi : incidences) {
    std::vector<double> curve;
    for (int s = -180; s <= 180; ++s) {
      const double zo = std::abs(s) * 0.5;
      curve.push_back(brfAt(m, zi, zo, s < 0 ? 180 : 0, c));
      hi = std::max(hi, curve.back());
    }
    curves.push_back(curve);
  }
  hi = hi > 0 ? hi * 1.05 : 1;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawText(cr, 10, 22, title, 14);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left + 0.5, top + 0.5, plotW, plotH);
  cairo_stroke(cr);
  for (int tick = -90; tick <= 90; tick += 30) {
    const double x = left + plotW * (tick + 90) / 180.0;
    cairo_move_to(cr, x, top + plotH);
    cairo_line_to(cr, x, top + plotH + 5);
    cairo_stroke(cr);
    drawText(cr, x - 10, top + plotH + 18, fmt::format("{}", tick), 11);
  }
  drawText(cr, left, height - 18, "view zenith (deg): < 0 forward (phi 180), > 0 backscatter (phi 0)", 12);
  for (int tick = 0; tick <= 5; ++tick) {
    const double y = top + plotH - plotH * tick / 5.0;
    cairo_move_to(cr, left - 5, y);
    cairo_line_to(cr, left, y);
    cairo_stroke(cr);
    drawText(cr, 8, y + 4, fmt::format("{:.3g}", hi * tick / 5.0), 11);
  }
  drawText(cr, 8, top - 8, "BRF", 12);
  for (std::size_t k = 0; k < curves.size(); ++k) {
    setViridis(cr, curves.size() > 1 ? 0.9 * double(k) / (curves.size() - 1) : 0.0);
    cairo_set_line_width(cr, 2);
    for (std::size_t s = 0; s < curves[k].size(); ++s) {
      const double x = left + plotW * double(s) / (curves[k].size() - 1);
      const double y = top + plotH - plotH * curves[k][s] / hi;
      if (s == 0) cairo_move_to(cr, x, y);
      else cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    cairo_rectangle(cr, width - right + 15, top + 10 + 20 * k, 20, 4);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    drawText(cr, width - right + 42, top + 16 + 20 * k, fmt::format("theta_i = {:g} deg", incidences[k]), 11);
  }
  cairo_destroy(cr);
  writeSurface(surface, path);
}

// BRF over the view hemisphere for one incidence: radius ∝ view zenith, φ = 0
// (backscatter, toward the sun) to the right, counter-clockwise.
void writePolar(const std::string& path, const ReflectanceModel& m, std::size_t c, double zi, const std::string& title) {
  const int radius = 220, cx = 40 + radius, cy = 60 + radius, width = cx + radius + 150, height = cy + radius + 40;
  std::vector<double> values(std::size_t(2 * radius) * 2 * radius, -1);
  double lo = INFINITY, hi = -INFINITY;
  for (int y = -radius; y < radius; ++y) {
    for (int x = -radius; x < radius; ++x) {
      const double r = std::hypot(x + 0.5, y + 0.5) / radius;
      if (r > 1) continue;
      const double phi = degreesFromRadians(std::atan2(-(y + 0.5), x + 0.5));
      const double v = brfAt(m, zi, std::min(90.0, 90 * r), phi, c);
      values[std::size_t(y + radius) * 2 * radius + (x + radius)] = v;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!(hi > lo)) hi = lo + 1;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (int y = 0; y < 2 * radius; ++y) {
    for (int x = 0; x < 2 * radius; ++x) {
      const double v = values[std::size_t(y) * 2 * radius + x];
      if (v < 0) continue;
      setViridis(cr, (v - lo) / (hi - lo));
      cairo_rectangle(cr, cx - radius + x, cy - radius + y, 1, 1);
      cairo_fill(cr);
    }
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 0.7);
  for (int ring = 30; ring <= 90; ring += 30) {
    cairo_arc(cr, cx, cy, radius * ring / 90.0, 0, 2 * kPi);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 1, 0, 0);  // the sun's mirror position: the hot spot
  cairo_arc(cr, cx + radius * zi / 90.0, cy, 4, 0, 2 * kPi);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawText(cr, 10, 22, title, 14);
  drawText(cr, 10, 42, "radius: view zenith (rings 30, 60, 90 deg); right: phi = 0 (backscatter); red: hot spot", 11);
  drawText(cr, cx + radius + 4, cy + 4, "0", 11);
  drawText(cr, cx - radius - 28, cy + 4, "180", 11);
  drawText(cr, cx - 8, cy - radius - 4, "90", 11);
  const int barX = cx + radius + 40, barTop = cy - radius, barH = 2 * radius;
  for (int y = 0; y < barH; ++y) {
    setViridis(cr, 1.0 - double(y) / (barH - 1));
    cairo_rectangle(cr, barX, barTop + y, 18, 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (int tick = 0; tick <= 4; ++tick) {
    drawText(cr, barX + 24, barTop + (barH - 1) * tick / 4.0 + 4, fmt::format("{:.4g}", hi - (hi - lo) * tick / 4.0), 11);
  }
  drawText(cr, barX, barTop + barH + 16, "BRF", 11);
  cairo_destroy(cr);
  writeSurface(surface, path);
}

}  // namespace

std::function<void()> addBrfCommand(CLI::App& app) {
  struct Arguments {
    std::string scene;
    std::string material;
    std::string model;
    std::vector<std::string> params;
    std::vector<double> wavelengths_nm{550};
    std::vector<double> incidences_deg{0, 15, 30, 45, 60, 75};
    double viewStep_deg = 5;
    double azimuthStep_deg = 15;
    double polarIncidence_deg = 30;
    std::size_t channel = 0;
    std::string output = "brf";
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "brf", "Evaluate a reflectance model (BRF, formula 7) on an angle grid: CSV and PNG plots");
  command->add_option("scene", args->scene, "Scene file whose material to evaluate (with --material)");
  command->add_option("--material", args->material, "Name of the material in the scene file");
  command->add_option("--model", args->model, "Without a scene: lambertian, rpv, ross_li or tabulated");
  command->add_option("--param", args->params,
                      "Without a scene: a model parameter key=value as in the scene format, e.g. rho0=0.183 "
                      "(repeat the option)");
  command->add_option("--wavelengths-nm", args->wavelengths_nm, "Without a scene: wavelengths to evaluate")
      ->delimiter(',')->capture_default_str();
  command->add_option("--incidence-deg", args->incidences_deg, "Incidence zeniths (CSV and principal plane)")
      ->delimiter(',')->capture_default_str();
  command->add_option("--view-step-deg", args->viewStep_deg, "View zenith step of the CSV")->capture_default_str();
  command->add_option("--azimuth-step-deg", args->azimuthStep_deg, "Relative azimuth step of the CSV")
      ->capture_default_str();
  command->add_option("--polar-incidence-deg", args->polarIncidence_deg, "Incidence zenith of the polar plot")
      ->capture_default_str();
  command->add_option("--channel", args->channel, "Channel (index into the wavelengths) of the plots")
      ->capture_default_str();
  command->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  return [command, args] {
    if (!command->parsed()) return;
    const auto inRange = [](const char* what, double v, double lo, double hi) {
      if (!(v >= lo && v <= hi)) throw InputError(fmt::format("{}: expected a value in [{}, {}], got {}", what, lo, hi, v));
    };
    for (double zi : args->incidences_deg) inRange("--incidence-deg", zi, 0, 90);
    inRange("--polar-incidence-deg", args->polarIncidence_deg, 0, 90);
    inRange("--view-step-deg", args->viewStep_deg, 0.1, 90);
    inRange("--azimuth-step-deg", args->azimuthStep_deg, 0.1, 360);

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
      model = readReflectanceModel(reader, grid, std::filesystem::current_path().string());
      label = args->model;
    }
    if (args->channel >= grid.size()) {
      throw InputError(fmt::format("--channel {}: the spectral grid has {} channels", args->channel, grid.size()));
    }
    std::filesystem::create_directories(args->output);

    std::string csv = "# plenoscene brf: " + label + "; BRF = pi * BRDF; relative azimuth 0 = backscatter\n";
    csv += "incidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf\n";
    const int nView = static_cast<int>(std::floor(90 / args->viewStep_deg + 1e-9));
    const int nAzimuth = static_cast<int>(std::ceil(360 / args->azimuthStep_deg - 1e-9));
    for (double zi : args->incidences_deg) {
      for (int v = 0; v <= nView; ++v) {
        const double zo = std::min(90.0, v * args->viewStep_deg);
        for (int a = 0; a < nAzimuth; ++a) {
          const double phi = a * args->azimuthStep_deg;
          for (std::size_t c = 0; c < grid.size(); ++c) {
            csv += fmt::format("{:g},{:g},{:g},{:g},{:.6g}\n", zi, zo, phi, grid[c].centre_nm, brfAt(*model, zi, zo, phi, c));
          }
        }
      }
    }
    const std::string base = (std::filesystem::path(args->output) / "brf").string();
    writeTextFileAtomically(base + ".csv", csv);
    const std::string wl = grid.label(args->channel);
    writePrincipalPlane(base + "_principal_plane_" + wl + ".png", *model, args->channel, args->incidences_deg,
                        fmt::format("{} at {}: BRF in the principal plane", label, wl));
    writePolar(base + fmt::format("_polar_{:g}deg_", args->polarIncidence_deg) + wl + ".png", *model, args->channel,
               args->polarIncidence_deg,
               fmt::format("{} at {}: BRF over the view hemisphere, theta_i = {:g} deg", label, wl,
                           args->polarIncidence_deg));
    std::string albedo;
    for (std::size_t c = 0; c < grid.size(); ++c) {
      albedo += fmt::format(" {}: {:.4f}", grid.label(c), model->directionalAlbedo({0, 0, 1}, c));
    }
    fmt::print(stderr, "brf: {}; albedo at normal incidence{}; results in {}/\n", label, albedo, args->output);
  };
}

}  // namespace plenoscene::cli
