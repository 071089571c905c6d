// Error against cost on log–log axes, drawn with cairo and encoded with the project's
// libpng writer (io/png_writer.h): decade ticks with labels (minor ticks at 2..9
// when the axis spans few decades), axis titles, one line with markers per series, and a
// legend. Points with a value ≤ 0 on either axis cannot be drawn and are left out, and
// so is a series with no point left.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn joined in this order
};

struct LogLogPlot {
  std::string file;  // PNG file name, e.g. "sky_below_occluder.png"
  std::string title;
  std::string xLabel;
  std::string yLabel;
  std::vector<PlotSeries> series;
};

// Writes the PNG atomically; throws std::runtime_error when it cannot.
void writeLogLogPlot(const std::string& path, const LogLogPlot& plot);

}  // namespace plenoscene
