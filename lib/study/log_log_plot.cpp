#include "study/log_log_plot.h"

#include "core/units.h"
#include "io/png_writer.h"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace plenoscene {
namespace {

constexpr int kWidth = 960, kHeight = 600;
constexpr double kLeft = 90, kRight = 690, kTop = 50, kBottom = 520;  // the plot area

// Tableau 10, whose colours stay apart for most colour vision.
constexpr double kPalette[10][3] = {
    {0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173}, {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741},
    {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133}, {0.090, 0.745, 0.812}};

// Whole decades [lo, hi] that hold every positive value of one axis.
struct Decades {
  int lo = 0, hi = 1;
  double toUnit(double v) const { return (std::log10(v) - lo) / (hi - lo); }
};

Decades decadesOf(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double v : values) {
    if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (hi <= 0) return {};
  Decades d{static_cast<int>(std::floor(std::log10(lo) + 1e-9)), static_cast<int>(std::ceil(std::log10(hi) - 1e-9))};
  if (d.hi <= d.lo) --d.lo, ++d.hi;
  return d;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double alignX = 0, double alignY = 0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - alignX * e.x_advance, y + alignY * e.height);
  cairo_show_text(cr, s.c_str());
}

// "10" with the exponent raised; (x, y) is where the label's anchor goes, aligned as for text().
void powerOfTen(cairo_t* cr, double x, double y, int exponent, double alignX, double alignY) {
  const std::string base = "10", power = std::to_string(exponent);
  cairo_text_extents_t b, p;
  cairo_set_font_size(cr, 14);
  cairo_text_extents(cr, base.c_str(), &b);
  cairo_set_font_size(cr, 10);
  cairo_text_extents(cr, power.c_str(), &p);
  const double width = b.x_advance + p.x_advance;
  const double left = x - alignX * width, baseline = y + alignY * b.height;
  text(cr, left, baseline, base, 14);
  text(cr, left + b.x_advance, baseline - 0.45 * b.height, power, 10);
}

void marker(cairo_t* cr, double x, double y, int shape) {
  const double r = 4;
  switch (shape % 4) {
    case 0:
      cairo_arc(cr, x, y, r, 0, 2 * kPi);
      break;
    case 1:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      break;
    case 2:
      cairo_move_to(cr, x, y - 1.2 * r);
      cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r);
      cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
      cairo_close_path(cr);
      break;
    default:
      cairo_move_to(cr, x, y - 1.3 * r);
      cairo_line_to(cr, x + 1.3 * r, y);
      cairo_line_to(cr, x, y + 1.3 * r);
      cairo_line_to(cr, x - 1.3 * r, y);
      cairo_close_path(cr);
  }
  cairo_fill(cr);
}

void drawAxes(cairo_t* cr, const Decades& xs, const Decades& ys) {
  cairo_set_line_width(cr, 1);
  const auto minor = [](const Decades& d) { return d.hi - d.lo <= 6; };
  for (int k = xs.lo; k <= xs.hi; ++k) {
    for (int m = 1; m <= (k < xs.hi && minor(xs) ? 9 : 1); ++m) {
      const double x = kLeft + xs.toUnit(m * std::pow(10.0, k)) * (kRight - kLeft);
      cairo_set_source_rgb(cr, m == 1 ? 0.85 : 0.94, m == 1 ? 0.85 : 0.94, m == 1 ? 0.85 : 0.94);
      cairo_move_to(cr, x, kTop);
      cairo_line_to(cr, x, kBottom);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, x, kBottom);
      cairo_line_to(cr, x, kBottom + (m == 1 ? 7 : 4));
      cairo_stroke(cr);
      if (m == 1) powerOfTen(cr, x, kBottom + 12, k, 0.5, 1.0);
    }
  }
  for (int k = ys.lo; k <= ys.hi; ++k) {
    for (int m = 1; m <= (k < ys.hi && minor(ys) ? 9 : 1); ++m) {
      const double y = kBottom - ys.toUnit(m * std::pow(10.0, k)) * (kBottom - kTop);
      cairo_set_source_rgb(cr, m == 1 ? 0.85 : 0.94, m == 1 ? 0.85 : 0.94, m == 1 ? 0.85 : 0.94);
      cairo_move_to(cr, kLeft, y);
      cairo_line_to(cr, kRight, y);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, kLeft, y);
      cairo_line_to(cr, kLeft - (m == 1 ? 7 : 4), y);
      cairo_stroke(cr);
      if (m == 1) powerOfTen(cr, kLeft - 10, y, k, 1.0, 0.5);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, kLeft, kTop, kRight - kLeft, kBottom - kTop);
  cairo_stroke(cr);
}

void drawLegend(cairo_t* cr, const std::vector<PlotSeries>& series) {
  double y = kTop + 10;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const double* rgb = kPalette[s % 10];
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, kRight + 15, y);
    cairo_line_to(cr, kRight + 45, y);
    cairo_stroke(cr);
    marker(cr, kRight + 30, y, static_cast<int>(s));
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kRight + 52, y, series[s].name, 12, 0, 0.5);
    y += 22;
  }
}

bool drawable(double x, double y) { return x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y); }

}  // namespace

void writeLogLogPlot(const std::string& path, const LogLogPlot& given) {
  // Series without a point to draw (e.g. errors that are all 0) are left out of the legend too.
  LogLogPlot plot = given;
  plot.series.clear();
  std::vector<double> xs, ys;
  for (const PlotSeries& s : given.series) {
    bool any = false;
    for (const auto& [x, y] : s.points) {
      if (!drawable(x, y)) continue;
      xs.push_back(x), ys.push_back(y);
      any = true;
    }
    if (any) plot.series.push_back(s);
  }
  const Decades dx = decadesOf(xs), dy = decadesOf(ys);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  drawAxes(cr, dx, dy);
  text(cr, 0.5 * (kLeft + kRight), 30, plot.title, 16, 0.5, 0);
  text(cr, 0.5 * (kLeft + kRight), kBottom + 55, plot.xLabel, 14, 0.5, 0);
  cairo_save(cr);
  cairo_translate(cr, 25, 0.5 * (kTop + kBottom));
  cairo_rotate(cr, -kPi / 2);
  text(cr, 0, 0, plot.yLabel, 14, 0.5, 0);
  cairo_restore(cr);
  if (xs.empty()) text(cr, 0.5 * (kLeft + kRight), 0.5 * (kTop + kBottom), "no positive values to draw", 14, 0.5, 0);

  cairo_save(cr);
  cairo_rectangle(cr, kLeft, kTop, kRight - kLeft, kBottom - kTop);
  cairo_clip(cr);
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const double* rgb = kPalette[s % 10];
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 2);
    bool drawing = false;
    std::vector<std::pair<double, double>> onCanvas;
    for (const auto& [x, y] : plot.series[s].points) {
      if (!drawable(x, y)) {
        drawing = false;  // a gap where a point cannot be drawn
        continue;
      }
      const double px = kLeft + dx.toUnit(x) * (kRight - kLeft), py = kBottom - dy.toUnit(y) * (kBottom - kTop);
      drawing ? cairo_line_to(cr, px, py) : cairo_move_to(cr, px, py);
      drawing = true;
      onCanvas.emplace_back(px, py);
    }
    cairo_stroke(cr);
    for (const auto& [px, py] : onCanvas) marker(cr, px, py, static_cast<int>(s));
  }
  cairo_restore(cr);
  drawLegend(cr, plot.series);
  cairo_surface_flush(surface.get());
  writePngRgb24(path, kWidth, kHeight, cairo_image_surface_get_data(surface.get()),
                cairo_image_surface_get_stride(surface.get()));
}

}  // namespace plenoscene
