// The plotting layer of every figure the project draws (docs/design.md, "Pictures"; the
// at-sensor PNG preview, one pixel per image pixel, is encoded directly), on io/canvas.h:
// - figures: a title over rows of panels; a panel has a title, linear or logarithmic axes
//   with ticks at nice numbers (1, 2 or 5 × 10^k; decades on log axes, 2..9 between them
//   when the axis spans at most 6), axis labels with their units, line and marker series,
//   and a legend placed inside the axes where it covers no curve or marker (the y axis
//   extended above the data to make room when that keeps half the axes for them), else
//   beside the axes, or below them in a narrow panel;
// - raster figures: a picture (false colour, polar plot) under a title and subtitle lines,
//   with a viridis colour bar at its right;
// - the colour bar alone, the palette, and unit text with raised exponents.
// Every text is laid out with fitText (io/canvas.h): measured, wrapped and shrunk to stay
// inside the canvas. Font sizes are fixed pixel sizes for pictures 500 to 1000 px wide.
#pragma once

#include "io/canvas.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

inline constexpr double kTitleText_px = 18;
inline constexpr double kLabelText_px = 16;
inline constexpr double kTickText_px = 14;
inline constexpr double kLegendText_px = 14;

// Tableau 10, whose colours stay apart for most colour vision.
Rgb paletteColour(std::size_t k);
Rgb viridisColour(double t);  // io/colormap.h, t clamped to [0, 1]

// "W m-2 sr-1 nm-1" → "W m⁻² sr⁻¹ nm⁻¹": a signed integer that ends a word of letters is
// raised, and spaces become no-break spaces, so that a unit is never wrapped.
std::string unitText(const std::string& unit);

// Ticks of a linear axis: `step` is 1, 2 or 5 × 10^k; values run from `first` to `last`
// in steps; `decimals` is what labels need to show the step.
struct LinearTicks {
  double step = 1;
  double first = 0;
  double last = 1;
  std::vector<double> values;
  int decimals = 0;
};

// The smallest nice step for which [lo, hi], widened to whole steps (first ≤ lo, last ≥ hi),
// holds at most maxTicks ticks (at least 2 are allowed). An empty range (lo = hi) is widened
// by 10 % of |lo| (or by 1 around 0) on each side first.
LinearTicks niceTicks(double lo, double hi, int maxTicks);
// The same steps, with the ticks inside [lo, hi] only (first ≥ lo, last ≤ hi), at least 2
// of them where a step allows: for colour bars, whose range is the data's.
LinearTicks niceTicksWithin(double lo, double hi, int maxTicks);
// A tick's label with `decimals` decimals, "−" for negative numbers, no "−0".
std::string tickLabel(double value, int decimals);

// Whole decades [10^lo, 10^hi] that hold [lo, hi] (both > 0); at least one decade.
struct Decades {
  int lo = 0;
  int hi = 1;
};
Decades decadesOf(double lo, double hi);

enum class AxisScale { Linear, Log };

struct PlotAxis {
  std::string label = {};  // the quantity and its unit, e.g. "wall time (s)"
  AxisScale scale = AxisScale::Linear;
  bool includeZero = false;                               // linear: the range reaches 0
  double min = std::numeric_limits<double>::quiet_NaN();  // a fixed end where finite
  double max = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ticks = {};  // linear: fixed major ticks instead of nice numbers
};

struct PlotSeries {
  std::string name = {};                               // its legend entry; none when empty
  std::vector<std::pair<double, double>> points = {};  // (x, y) in this order; a point that cannot be
                                                       // drawn (not finite, ≤ 0 on a log axis) leaves a gap
  std::optional<Rgb> colour = std::nullopt;            // default: paletteColour(index of the series)
  bool joined = true;                                  // a line through the points
  Dash dash = Dash::Solid;
  double lineWidth_px = 2;
  std::optional<MarkerShape> marker = std::nullopt;  // default: a shape per series for up to 40 points, none beyond
};

struct PlotPanel {
  std::string title = {};
  PlotAxis x = {};
  PlotAxis y = {};
  std::vector<PlotSeries> series = {};  // a series with no point to draw is left out, legend included
  std::vector<std::string> notes = {};  // lines under the legend's entries, e.g. a fit's result
};

struct Figure {
  std::string title = {};
  int width_px = 960;
  int height_px = 600;
  std::vector<std::vector<PlotPanel>> rows = {};  // each row shares the height, its panels the width
};

// Where a figure's parts went, in pixels, for checks.
struct PanelLayout {
  Box cell;
  Box plotArea;
  Box legend;  // zero-sized without a legend
  bool legendInside = false;
  std::vector<std::vector<std::pair<double, double>>> curves;  // every drawn series' points
  double markerRadius_px = 0;
};
struct FigureLayout {
  int width = 0;
  int height = 0;
  std::vector<PanelLayout> panels;
  std::vector<Box> text;  // every text block drawn
};

// Draws the figure on a canvas of the figure's size.
FigureLayout drawFigure(Canvas& canvas, const Figure& figure);
// Draws and writes it as PNG, atomically; throws std::runtime_error when it cannot.
FigureLayout writeFigure(const std::string& path, const Figure& figure);

// The colours of a bar from its bottom (t = 0) to its top (t = 1): viridis, or black to
// one sRGB primary or to white with t sRGB-encoded (IEC 61966-2-1), as a pixel of linear
// value t is drawn.
enum class BarPalette { Viridis, Red, Green, Blue, Grey };
Rgb barColour(BarPalette palette, double t);  // t clamped to [0, 1]

// A vertical bar from lo (bottom) to hi (top), linear with ticks at nice numbers inside the
// range, or logarithmic (0 < lo < hi) with ticks at the powers of ten inside it; its label
// (quantity and unit) above it.
struct ColourBar {
  double lo = 0;
  double hi = 1;
  std::string label = {};
  BarPalette palette = BarPalette::Viridis;
  AxisScale scale = AxisScale::Linear;

  // Where `value` sits on the bar, 0 at the bottom to 1 at the top, clamped: the t of its colour.
  double position(double value) const;
};
// The width the bar, its tick labels and its label need when drawn `height` pixels tall.
double colourBarWidth(const ColourBar& bar, double height);
void drawColourBar(Canvas& canvas, const ColourBar& bar, const Box& area);

// A picture of imageWidth × imageHeight pixels under a title and subtitle lines, with its
// colour bars side by side at the right.
struct RasterFigure {
  std::string title = {};
  std::vector<std::string> subtitles = {};
  int imageWidth = 0;
  int imageHeight = 0;
  std::vector<ColourBar> bars = {};
};
struct RasterLayout {
  int width = 0;
  int height = 0;
  Box image;              // where the picture's pixels go
  std::vector<Box> bars;  // one per colour bar
  TextLayout title;
  std::vector<TextLayout> subtitles;
};
RasterLayout layoutRasterFigure(const RasterFigure& figure);
// The title, subtitles and colour bar; the caller draws the picture into layout.image.
void drawRasterFrame(Canvas& canvas, const RasterFigure& figure, const RasterLayout& layout);

// The longest of 1, 2 or 5 × 10^k m that is at most `most_m`.
double scaleBarLength_m(double most_m);
// A scale bar in the bottom-left corner of `picture`, whose pixels are `metresPerPixel`
// apart (an orthographic picture: true lengths in its plane): scaleBarLength_m of a quarter of
// the picture's width, on a white panel, labelled with its length. Returns the panel.
Box drawScaleBar(Canvas& canvas, const Box& picture, double metresPerPixel);
// An upward arrow marked "N" in the top-right corner of a North-up `picture`. Returns its panel.
Box drawNorthArrow(Canvas& canvas, const Box& picture);

}  // namespace plenoscene
