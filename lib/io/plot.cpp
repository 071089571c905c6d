#include "io/plot.h"

#include "io/colormap.h"
#include "io/srgb.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

constexpr double kPad = 8;
constexpr double kTick = 6;
constexpr double kMinorTick = 3;
constexpr double kMarker = 4;
constexpr double kBarThickness = 18;
constexpr double kBarLabelWidth = 160;
constexpr double kSmallestBar = 180;
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kGrid{0.86, 0.86, 0.86};
constexpr Rgb kMinorGrid{0.94, 0.94, 0.94};
constexpr Rgb kLegendFrame{0.55, 0.55, 0.55};
constexpr Rgb kWhite{1, 1, 1};

const MarkerShape kShapes[] = {MarkerShape::Circle, MarkerShape::Square, MarkerShape::Triangle, MarkerShape::Diamond};

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

// "×10⁻³": what a factored axis' labels are multiplied by.
std::string factorText(int exponent) { return "×10" + superscript(exponent); }

int exponentOf(double step) { return static_cast<int>(std::floor(std::log10(step) + 1e-9)); }

LinearTicks ticksWithStep(double lo, double hi, double step, bool within) {
  LinearTicks t;
  t.step = step;
  t.decimals = std::max(0, -exponentOf(step));
  const double a = within ? std::ceil(lo / step - 1e-9) : std::floor(lo / step + 1e-9);
  const double b = within ? std::floor(hi / step + 1e-9) : std::ceil(hi / step - 1e-9);
  for (double i = a; i <= b + 0.5; ++i) t.values.push_back(i * step);
  t.first = a * step;
  t.last = b * step;
  return t;
}

LinearTicks chooseTicks(double lo, double hi, int maxTicks, bool within) {
  if (!(hi > lo)) {
    const double d = lo != 0 ? 0.1 * std::abs(lo) : 1;
    lo -= d, hi += d;
  }
  maxTicks = std::max(2, maxTicks);
  LinearTicks previous;
  for (int k = static_cast<int>(std::floor(std::log10((hi - lo) / maxTicks))) - 1;; ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * std::pow(10.0, k);
      LinearTicks t = ticksWithStep(lo, hi, step, within);
      if (static_cast<int>(t.values.size()) <= maxTicks) {
        if (within && t.values.size() < 2 && previous.values.size() >= 2) return previous;
        return t;
      }
      previous = std::move(t);
    }
  }
}

bool drawable(const PlotAxis& axis, double v) { return std::isfinite(v) && (axis.scale == AxisScale::Linear || v > 0); }

// One axis' ticks and range; on a log axis lo and hi are exponents.
struct AxisTicks {
  AxisScale scale = AxisScale::Linear;
  double lo = 0, hi = 1;
  std::vector<double> major;  // values
  std::vector<double> minor;
  std::vector<std::string> labels;  // linear: per major tick
  std::vector<int> exponents;       // log: per major tick
  std::vector<bool> labelled;
  int factor = 0;  // linear: labels show value / 10^factor

  double unit(double v) const {
    const double u = scale == AxisScale::Log ? std::log10(v) : v;
    return (u - lo) / (hi - lo);
  }
  double labelWidth(std::size_t i) const {
    return scale == AxisScale::Log ? Canvas::powerOfTenWidth(exponents[i], kTickText_px)
                                   : textWidth(labels[i], kTickText_px);
  }
  double widestLabel() const {
    double w = 0;
    for (std::size_t i = 0; i < major.size(); ++i) {
      if (labelled[i]) w = std::max(w, labelWidth(i));
    }
    return w;
  }
};

double tickLabelHeight(AxisScale scale) {
  return scale == AxisScale::Log ? Canvas::powerOfTenHeight(kTickText_px) : fitText("0", kTickText_px, 1e9).height;
}

// Labels of linear ticks, factored by a power of ten when they would be long.
void labelLinear(AxisTicks& a, const LinearTicks& t) {
  const double largest = std::max(std::abs(t.first), std::abs(t.last));
  const int k = exponentOf(t.step);
  a.factor = largest > 0 && (largest >= 1e5 || t.decimals > 3) ? static_cast<int>(std::floor(std::log10(largest))) : 0;
  const double scale = std::pow(10.0, a.factor);
  a.labels.clear();
  for (double v : a.major) a.labels.push_back(tickLabel(v / scale, std::max(0, a.factor - k)));
  a.labelled.assign(a.major.size(), true);
}

AxisTicks linearAxis(const PlotAxis& axis, double lo, double hi, double length, bool horizontal) {
  if (axis.includeZero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  const bool fixedLo = std::isfinite(axis.min), fixedHi = std::isfinite(axis.max);
  if (fixedLo) lo = axis.min;
  if (fixedHi) hi = axis.max;
  AxisTicks a;
  a.scale = AxisScale::Linear;
  if (!axis.ticks.empty()) {
    a.major = axis.ticks;
    a.lo = fixedLo ? lo : std::min(lo, *std::min_element(a.major.begin(), a.major.end()));
    a.hi = fixedHi ? hi : std::max(hi, *std::max_element(a.major.begin(), a.major.end()));
    double step = a.hi - a.lo;
    for (std::size_t i = 1; i < a.major.size(); ++i) step = std::min(step, std::abs(a.major[i] - a.major[i - 1]));
    LinearTicks t;
    t.step = step > 0 ? std::pow(10.0, exponentOf(step)) : 1;
    t.decimals = std::max(0, -exponentOf(t.step));
    t.first = a.lo, t.last = a.hi;
    labelLinear(a, t);
    return a;
  }
  const double lineHeight = tickLabelHeight(AxisScale::Linear);
  // A horizontal axis spans its data exactly; a vertical one ends at whole ticks.
  const bool within = fixedLo || fixedHi || (horizontal && hi > lo);
  int maxTicks = std::clamp(static_cast<int>(length / (horizontal ? 60 : 45)), 2, 11);
  while (true) {
    const LinearTicks t = within ? niceTicksWithin(lo, hi, maxTicks) : niceTicks(lo, hi, maxTicks);
    a.major = t.values;
    a.lo = within && hi > lo ? lo : std::min(lo, t.first);
    a.hi = within && hi > lo ? hi : std::max(hi, t.last);
    if (!(a.hi > a.lo)) a.lo = t.first, a.hi = t.last;
    labelLinear(a, t);
    const double spacing = length * t.step / (a.hi - a.lo);
    const double needed = horizontal ? a.widestLabel() + 12 : 1.5 * lineHeight;
    if (spacing >= needed || maxTicks == 2) return a;
    --maxTicks;
  }
}

AxisTicks logAxis(const PlotAxis& axis, double lo, double hi, double length, bool horizontal) {
  if (std::isfinite(axis.min) && axis.min > 0) lo = axis.min;
  if (std::isfinite(axis.max) && axis.max > 0) hi = axis.max;
  const Decades d = decadesOf(lo, hi);
  AxisTicks a;
  a.scale = AxisScale::Log;
  a.lo = d.lo, a.hi = d.hi;
  const int span = d.hi - d.lo;
  for (int k = d.lo; k <= d.hi; ++k) {
    a.major.push_back(std::pow(10.0, k));
    a.exponents.push_back(k);
    if (k < d.hi && span <= 6) {
      for (int m = 2; m <= 9; ++m) a.minor.push_back(m * std::pow(10.0, k));
    }
  }
  double widest = 0;
  for (int k : a.exponents) widest = std::max(widest, Canvas::powerOfTenWidth(k, kTickText_px));
  const double needed = horizontal ? widest + 12 : 1.5 * Canvas::powerOfTenHeight(kTickText_px);
  int stride = 1;
  while (length * stride / span < needed && stride < span) ++stride;
  for (std::size_t i = 0; i < a.major.size(); ++i) a.labelled.push_back((a.exponents[i] - d.lo) % stride == 0);
  return a;
}

AxisTicks axisTicks(const PlotAxis& axis, double lo, double hi, double length, bool horizontal) {
  return axis.scale == AxisScale::Log ? logAxis(axis, lo, hi, length, horizontal)
                                      : linearAxis(axis, lo, hi, length, horizontal);
}

// The series of a panel that have a point to draw, as runs of drawable points.
struct DrawnSeries {
  const PlotSeries* series;
  Rgb colour;
  MarkerShape marker;
  std::vector<std::vector<std::pair<double, double>>> runs;  // data values
};

struct Legend {
  std::vector<std::size_t> entries;  // indices into the drawn series
  std::vector<TextLayout> names;
  std::vector<TextLayout> notes;
  double width = 0, height = 0;
  bool empty() const { return entries.empty() && notes.empty(); }
};

constexpr double kLegendPad = 6, kSample = 34, kSampleGap = 6, kRowGap = 3;

Legend legendOf(const std::vector<DrawnSeries>& drawn, const std::vector<std::string>& notes, double maxTextWidth) {
  Legend l;
  double textWidth = 0, noteWidth = 0;
  for (std::size_t s = 0; s < drawn.size(); ++s) {
    if (drawn[s].series->name.empty()) continue;
    l.entries.push_back(s);
    l.names.push_back(fitText(drawn[s].series->name, kLegendText_px, maxTextWidth, 2));
    textWidth = std::max(textWidth, l.names.back().width);
    l.height += l.names.back().height + kRowGap;
  }
  for (const std::string& note : notes) {
    l.notes.push_back(fitText(note, kLegendText_px, maxTextWidth + kSample + kSampleGap, 2));
    noteWidth = std::max(noteWidth, l.notes.back().width);
    l.height += l.notes.back().height + kRowGap;
  }
  if (l.empty()) return l;
  l.width = 2 * kLegendPad + std::max(l.entries.empty() ? 0 : kSample + kSampleGap + textWidth, noteWidth);
  l.height += 2 * kLegendPad - kRowGap;
  return l;
}

// Whether `box` covers a curve or a marker (in pixels).
bool coversData(const Box& box, const std::vector<std::vector<std::pair<double, double>>>& curves,
                const std::vector<bool>& joined) {
  for (std::size_t s = 0; s < curves.size(); ++s) {
    const auto& c = curves[s];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Box mark{c[i].first - kMarker - 1, c[i].second - kMarker - 1, c[i].first + kMarker + 1,
                     c[i].second + kMarker + 1};
      if (mark.intersects(box)) return true;
      if (joined[s] && i + 1 < c.size() && !std::isnan(c[i + 1].first) && !std::isnan(c[i].first) &&
          segmentMeetsBox(c[i].first, c[i].second, c[i + 1].first, c[i + 1].second, box)) {
        return true;
      }
    }
  }
  return false;
}

void drawLegend(Canvas& canvas, const Legend& legend, const std::vector<DrawnSeries>& drawn, const Box& box) {
  canvas.fill(box, kWhite);
  canvas.frame(box, kLegendFrame, 1);
  double y = box.y0 + kLegendPad;
  for (std::size_t e = 0; e < legend.entries.size(); ++e) {
    const DrawnSeries& d = drawn[legend.entries[e]];
    const TextLayout& name = legend.names[e];
    const double mid = y + 0.5 * name.lineHeight, x = box.x0 + kLegendPad;
    if (d.series->joined) canvas.line(x, mid, x + kSample, mid, d.colour, d.series->lineWidth_px, d.series->dash);
    canvas.marker(x + 0.5 * kSample, mid, d.marker, d.colour, kMarker);
    canvas.text(name, x + kSample + kSampleGap, y, Align::Start);
    y += name.height + kRowGap;
  }
  for (const TextLayout& note : legend.notes) {
    canvas.text(note, box.x0 + kLegendPad, y, Align::Start);
    y += note.height + kRowGap;
  }
}

void drawPanel(Canvas& canvas, const PlotPanel& panel, const Box& cell, std::size_t firstColour, PanelLayout& out) {
  out.cell = cell;
  out.markerRadius_px = kMarker;
  std::vector<DrawnSeries> drawn;
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const PlotSeries& series = panel.series[s];
    DrawnSeries d{&series, series.colour.value_or(paletteColour(firstColour + s)), MarkerShape::None, {}};
    std::size_t count = 0;
    bool gap = true;
    for (const auto& [x, y] : series.points) {
      if (!drawable(panel.x, x) || !drawable(panel.y, y)) {
        gap = true;
        continue;
      }
      if (gap) d.runs.emplace_back();
      gap = false;
      d.runs.back().emplace_back(x, y);
      ++count;
      xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    }
    if (count == 0) continue;
    d.marker = series.marker.value_or(count <= 40 ? kShapes[drawn.size() % 4] : MarkerShape::None);
    drawn.push_back(std::move(d));
  }
  const bool empty = drawn.empty();
  if (empty) {
    xlo = panel.x.scale == AxisScale::Log ? 1 : 0, xhi = panel.x.scale == AxisScale::Log ? 10 : 1;
    ylo = panel.y.scale == AxisScale::Log ? 1 : 0, yhi = panel.y.scale == AxisScale::Log ? 10 : 1;
  }

  const TextLayout title = fitText(panel.title, kLabelText_px, cell.width() - 2 * kPad, 2);
  const double top = cell.y0 + kPad + (title.lines.empty() ? 0 : title.height + kPad);
  double reserveRight = 0, reserveBelow = 0;  // for a legend beside or below the axes
  Legend legend;
  Box plot{cell.x0 + 90, top + 10, cell.x1 - 30, cell.y1 - 80};
  AxisTicks xt, yt;
  TextLayout xLabel, yLabel, yFactor;
  bool inside = true;
  const auto layout = [&] {
    for (int pass = 0; pass < 2; ++pass) {
      xt = axisTicks(panel.x, xlo, xhi, plot.width(), true);
      yt = axisTicks(panel.y, ylo, yhi, plot.height(), false);
      const std::string xText = xt.factor ? panel.x.label + "  " + factorText(xt.factor) : panel.x.label;
      xLabel = fitText(xText, kLabelText_px, plot.width(), 2);
      yLabel = fitText(panel.y.label, kLabelText_px, plot.height(), 2);
      yFactor = fitText(yt.factor ? factorText(yt.factor) : "", kTickText_px, cell.width());
      const double yLabelWidth = yLabel.lines.empty() ? 0 : yLabel.height + kPad;
      const double lastHalf = xt.labelled.empty() || !xt.labelled.back() ? 0 : 0.5 * xt.labelWidth(xt.major.size() - 1);
      plot.x0 = cell.x0 + kPad + yLabelWidth + yt.widestLabel() + kTick + 4;
      plot.x1 = cell.x1 - kPad - std::max(lastHalf, reserveRight > 0 ? 0.0 : 4.0) - reserveRight;
      plot.y0 = top + (yFactor.lines.empty() ? 0.5 * tickLabelHeight(yt.scale) : yFactor.height + 4);
      plot.y1 = cell.y1 - kPad - reserveBelow - (xLabel.lines.empty() ? 0 : xLabel.height + kPad) -
                tickLabelHeight(xt.scale) - kTick - 4;
      if (plot.width() < 40) plot.x1 = plot.x0 + 40;
      if (plot.height() < 40) plot.y1 = plot.y0 + 40;
    }
  };
  const auto toPixels = [&] {
    out.curves.clear();
    std::vector<bool> joined;
    for (const DrawnSeries& d : drawn) {
      std::vector<std::pair<double, double>> pixels;
      for (std::size_t r = 0; r < d.runs.size(); ++r) {
        if (r > 0) pixels.emplace_back(NAN, NAN);  // a gap
        for (const auto& [x, y] : d.runs[r]) {
          pixels.emplace_back(plot.x0 + xt.unit(x) * plot.width(), plot.y1 - yt.unit(y) * plot.height());
        }
      }
      out.curves.push_back(std::move(pixels));
      joined.push_back(d.series->joined);
    }
    return joined;
  };
  layout();
  std::vector<bool> joined = toPixels();
  legend = legendOf(drawn, panel.notes, std::max(160.0, 0.5 * cell.width() - kSample - kSampleGap));
  Box legendBox;
  constexpr double inset = 6;
  // The first of eight places inside the axes where the legend covers no data.
  const auto placeInside = [&] {
    const double w = legend.width, h = legend.height;
    if (w > plot.width() - 2 * inset || h > plot.height() - 2 * inset) return false;
    const double left = plot.x0 + inset, right = plot.x1 - inset - w, centreX = 0.5 * (plot.x0 + plot.x1 - w);
    const double upper = plot.y0 + inset, lower = plot.y1 - inset - h, centreY = 0.5 * (plot.y0 + plot.y1 - h);
    const std::pair<double, double> places[] = {{right, upper},   {left, upper},    {right, lower},   {left, lower},
                                                {centreX, upper}, {centreX, lower}, {right, centreY}, {left, centreY}};
    for (const auto& [x, y] : places) {
      const Box candidate{x, y, x + w, y + h};
      if (!coversData(candidate.inflated(3), out.curves, joined)) {
        legendBox = candidate;
        return true;
      }
    }
    return false;
  };
  if (!legend.empty() && !(inside = placeInside())) {
    // Room above the data: the y axis extended so that the data stay below the legend's
    // height, when that keeps at least half the axes' height for them.
    const double share = 1 - (legend.height + 2 * inset + 4) / plot.height();
    if (!empty && share >= 0.5 && !std::isfinite(panel.y.max)) {
      const double savedHi = yhi;
      const double dataTop = yt.scale == AxisScale::Log ? std::log10(yhi) : yhi;
      const double extended = yt.lo + (dataTop - yt.lo) / share;
      yhi = yt.scale == AxisScale::Log ? std::pow(10.0, extended) : extended;
      layout();
      joined = toPixels();
      if (!(inside = placeInside())) {
        yhi = savedHi;
        layout();
        joined = toPixels();
      }
    }
  }
  if (!legend.empty() && !inside) {
    // Beside the axes when that leaves them 70 % of the panel's width, else below them.
    if (legend.width + kPad <= 0.3 * cell.width()) {
      reserveRight = legend.width + kPad;
      layout();
      joined = toPixels();
      legendBox = {plot.x1 + kPad, plot.y0, plot.x1 + kPad + legend.width, plot.y0 + legend.height};
    } else {
      reserveBelow = legend.height + kPad;
      layout();
      joined = toPixels();
      const double x = std::clamp(0.5 * (plot.x0 + plot.x1 - legend.width), cell.x0 + kPad,
                                  std::max(cell.x0 + kPad, cell.x1 - kPad - legend.width));
      const double y = cell.y1 - kPad - legend.height;
      legendBox = {x, y, x + legend.width, y + legend.height};
    }
  }
  out.plotArea = plot;
  out.legend = legendBox;
  out.legendInside = inside && !legend.empty();

  // Grid, then the curves over it, then the frame and the ticks.
  for (double v : xt.minor) {
    const double x = plot.x0 + xt.unit(v) * plot.width();
    canvas.line(x, plot.y0, x, plot.y1, kMinorGrid, 1);
  }
  for (double v : yt.minor) {
    const double y = plot.y1 - yt.unit(v) * plot.height();
    canvas.line(plot.x0, y, plot.x1, y, kMinorGrid, 1);
  }
  for (double v : xt.major) {
    const double x = plot.x0 + xt.unit(v) * plot.width();
    canvas.line(x, plot.y0, x, plot.y1, kGrid, 1);
  }
  for (double v : yt.major) {
    const double y = plot.y1 - yt.unit(v) * plot.height();
    canvas.line(plot.x0, y, plot.x1, y, kGrid, 1);
  }
  canvas.clip(plot.inflated(kMarker + 1));
  for (std::size_t s = 0; s < drawn.size(); ++s) {
    const DrawnSeries& d = drawn[s];
    std::vector<std::pair<double, double>> run;
    const auto flush = [&] {
      if (d.series->joined) canvas.polyline(run, d.colour, d.series->lineWidth_px, d.series->dash);
      for (const auto& [x, y] : run) canvas.marker(x, y, d.marker, d.colour, kMarker);
      run.clear();
    };
    for (const auto& p : out.curves[s]) {
      if (std::isnan(p.first)) {
        flush();
      } else {
        run.push_back(p);
      }
    }
    flush();
  }
  canvas.unclip();
  canvas.frame(plot, kBlack, 1);
  for (std::size_t i = 0; i < xt.major.size(); ++i) {
    const double x = plot.x0 + xt.unit(xt.major[i]) * plot.width();
    canvas.line(x, plot.y1, x, plot.y1 + kTick, kBlack, 1);
    if (!xt.labelled[i]) continue;
    if (xt.scale == AxisScale::Log) {
      canvas.powerOfTen(xt.exponents[i], kTickText_px, x, plot.y1 + kTick + 4, Align::Centre);
    } else {
      canvas.text(fitText(xt.labels[i], kTickText_px, 1e9), x, plot.y1 + kTick + 4, Align::Centre);
    }
  }
  for (double v : xt.minor) {
    const double x = plot.x0 + xt.unit(v) * plot.width();
    canvas.line(x, plot.y1, x, plot.y1 + kMinorTick, kBlack, 1);
  }
  const double labelHeight = tickLabelHeight(yt.scale);
  for (std::size_t i = 0; i < yt.major.size(); ++i) {
    const double y = plot.y1 - yt.unit(yt.major[i]) * plot.height();
    canvas.line(plot.x0 - kTick, y, plot.x0, y, kBlack, 1);
    if (!yt.labelled[i]) continue;
    if (yt.scale == AxisScale::Log) {
      canvas.powerOfTen(yt.exponents[i], kTickText_px, plot.x0 - kTick - 3, y - 0.5 * labelHeight, Align::End);
    } else {
      canvas.text(fitText(yt.labels[i], kTickText_px, 1e9), plot.x0 - kTick - 3, y - 0.5 * labelHeight, Align::End);
    }
  }
  for (double v : yt.minor) {
    const double y = plot.y1 - yt.unit(v) * plot.height();
    canvas.line(plot.x0 - kMinorTick, y, plot.x0, y, kBlack, 1);
  }
  if (!yFactor.lines.empty()) canvas.text(yFactor, plot.x0, plot.y0 - yFactor.height - 4, Align::Start);
  const auto centred = [&](double centre, double width) {  // a centre that keeps `width` inside the cell
    return std::clamp(centre, cell.x0 + kPad + 0.5 * width, cell.x1 - kPad - 0.5 * width);
  };
  if (!xLabel.lines.empty()) {
    canvas.text(xLabel, centred(0.5 * (plot.x0 + plot.x1), xLabel.width),
                plot.y1 + kTick + 4 + tickLabelHeight(xt.scale) + kPad, Align::Centre);
  }
  if (!yLabel.lines.empty()) {
    canvas.verticalText(yLabel, cell.x0 + kPad + 0.5 * yLabel.height, 0.5 * (plot.y0 + plot.y1));
  }
  if (!title.lines.empty()) {
    canvas.text(title, centred(0.5 * (plot.x0 + plot.x1), title.width), cell.y0 + kPad, Align::Centre);
  }
  if (!legend.empty()) drawLegend(canvas, legend, drawn, legendBox);
  if (empty) {
    const bool log = panel.x.scale == AxisScale::Log || panel.y.scale == AxisScale::Log;
    const TextLayout note =
        fitText(log ? "no positive values to draw" : "no values to draw", kLabelText_px, plot.width() - 2 * kPad);
    canvas.text(note, 0.5 * (plot.x0 + plot.x1), 0.5 * (plot.y0 + plot.y1 - note.height), Align::Centre);
  }
}

// Ticks at the powers of ten of a logarithmic bar, minor ticks at their multiples.
AxisTicks logBarTicks(const ColourBar& bar, double length) {
  AxisTicks a;
  a.scale = AxisScale::Log;
  a.lo = std::log10(bar.lo), a.hi = std::log10(bar.hi);
  for (int k = static_cast<int>(std::floor(a.lo)); k <= static_cast<int>(std::ceil(a.hi)); ++k) {
    const double decade = std::pow(10.0, k);
    if (k >= a.lo - 1e-9 && k <= a.hi + 1e-9) a.major.push_back(decade), a.exponents.push_back(k);
    for (int m = 2; m <= 9; ++m) {
      if (m * decade > bar.lo && m * decade < bar.hi) a.minor.push_back(m * decade);
    }
  }
  const double needed = 1.5 * Canvas::powerOfTenHeight(kTickText_px);
  const double span = std::max(1.0, a.hi - a.lo);
  int stride = 1;
  while (length * stride / span < needed && stride < span) ++stride;
  for (int k : a.exponents) a.labelled.push_back((k - a.exponents.front()) % stride == 0);
  return a;
}

// Colour-bar ticks for a bar `length` pixels long.
AxisTicks barTicks(const ColourBar& bar, double length) {
  if (bar.scale == AxisScale::Log && bar.lo > 0 && bar.hi > bar.lo) return logBarTicks(bar, length);
  AxisTicks a;
  const int maxTicks = std::clamp(static_cast<int>(length / 45), 2, 8);
  const LinearTicks t = niceTicksWithin(bar.lo, bar.hi, maxTicks);
  a.lo = bar.lo, a.hi = bar.hi;
  a.major = t.values;
  labelLinear(a, t);
  return a;
}

TextLayout barLabel(const ColourBar& bar, const AxisTicks& ticks) {
  const std::string text = ticks.factor ? bar.label + " " + factorText(ticks.factor) : bar.label;
  return fitText(text, kTickText_px, kBarLabelWidth, 3);
}

}  // namespace

Rgb paletteColour(std::size_t k) {
  static constexpr Rgb kPalette[10] = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                                       {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                                       {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                                       {0.090, 0.745, 0.812}};
  return kPalette[k % 10];
}

Rgb viridisColour(double t) {
  const auto rgb = viridis(t);
  return {rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0};
}

Rgb barColour(BarPalette palette, double t) {
  const double v = srgbByte(std::clamp(t, 0.0, 1.0)) / 255.0;
  switch (palette) {
    case BarPalette::Viridis: return viridisColour(t);
    case BarPalette::Red: return {v, 0, 0};
    case BarPalette::Green: return {0, v, 0};
    case BarPalette::Blue: return {0, 0, v};
    case BarPalette::Grey: return {v, v, v};
  }
  return viridisColour(t);
}

std::string unitText(const std::string& unit) {
  std::string out;
  std::size_t i = 0;
  while (i < unit.size()) {
    const bool afterLetter = i > 0 && std::isalpha(static_cast<unsigned char>(unit[i - 1]));
    std::size_t j = i;
    if (afterLetter && unit[j] == '-') ++j;
    const std::size_t digits = j;
    while (j < unit.size() && std::isdigit(static_cast<unsigned char>(unit[j]))) ++j;
    const bool ends = j == unit.size() || unit[j] == ' ' || unit[j] == ')' || unit[j] == ',' || unit[j] == '/';
    if (afterLetter && j > digits && ends) {
      out += superscript(std::stoi(unit.substr(i, j - i)));
      i = j;
    } else if (unit[i] == ' ') {
      out += kNoBreakSpace;
      ++i;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

LinearTicks niceTicks(double lo, double hi, int maxTicks) { return chooseTicks(lo, hi, maxTicks, false); }

LinearTicks niceTicksWithin(double lo, double hi, int maxTicks) { return chooseTicks(lo, hi, maxTicks, true); }

std::string tickLabel(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, std::max(0, decimals));
  if (s[0] == '-') {
    const bool zero = s.find_first_not_of("-0.") == std::string::npos;
    s = zero ? s.substr(1) : "−" + s.substr(1);
  }
  return s;
}

Decades decadesOf(double lo, double hi) {
  if (!(lo > 0) || !(hi >= lo)) return {};
  Decades d{static_cast<int>(std::floor(std::log10(lo) + 1e-9)), static_cast<int>(std::ceil(std::log10(hi) - 1e-9))};
  if (d.hi <= d.lo) --d.lo, ++d.hi;
  return d;
}

FigureLayout drawFigure(Canvas& canvas, const Figure& figure) {
  FigureLayout out;
  out.width = canvas.width();
  out.height = canvas.height();
  const TextLayout title = fitText(figure.title, kTitleText_px, canvas.width() - 2 * kPad, 3);
  double top = kPad;
  if (!title.lines.empty()) {
    canvas.text(title, 0.5 * canvas.width(), top, Align::Centre);
    top += title.height + 4;
  }
  const double rowHeight = (canvas.height() - top) / std::max<std::size_t>(1, figure.rows.size());
  std::size_t colour = 0;
  for (std::size_t r = 0; r < figure.rows.size(); ++r) {
    const auto& row = figure.rows[r];
    const double cellWidth = static_cast<double>(canvas.width()) / std::max<std::size_t>(1, row.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      const Box cell{c * cellWidth, top + r * rowHeight, (c + 1) * cellWidth, top + (r + 1) * rowHeight};
      out.panels.emplace_back();
      drawPanel(canvas, row[c], cell, colour, out.panels.back());
      colour += row[c].series.size();
    }
  }
  out.text = canvas.textBoxes();
  return out;
}

FigureLayout writeFigure(const std::string& path, const Figure& figure) {
  Canvas canvas(figure.width_px, figure.height_px);
  FigureLayout layout = drawFigure(canvas, figure);
  canvas.writePng(path);
  return layout;
}

double colourBarWidth(const ColourBar& bar, double height) {
  const double lineHeight = tickLabelHeight(AxisScale::Linear);
  AxisTicks ticks = barTicks(bar, height - 3 * lineHeight);
  const TextLayout label = barLabel(bar, ticks);
  ticks = barTicks(bar, height - label.height - kPad - lineHeight);
  return std::max(label.width, kBarThickness + kTick + 3 + ticks.widestLabel()) + 2;
}

void drawColourBar(Canvas& canvas, const ColourBar& bar, const Box& area) {
  const double lineHeight = tickLabelHeight(AxisScale::Linear);
  AxisTicks ticks = barTicks(bar, area.height() - 3 * lineHeight);
  const TextLayout label = barLabel(bar, ticks);
  const Box strip{area.x0, area.y0 + label.height + kPad + 0.5 * lineHeight, area.x0 + kBarThickness,
                  area.y1 - 0.5 * lineHeight};
  ticks = barTicks(bar, strip.height());
  const TextLayout fitted = barLabel(bar, ticks);
  canvas.text(fitted, area.x0, area.y0, Align::Start);
  const int rows = std::max(2, static_cast<int>(std::round(strip.height())));
  for (int i = 0; i < rows; ++i) {
    const double y = strip.y0 + strip.height() * i / rows;
    canvas.fill({strip.x0, y, strip.x1, y + strip.height() / rows + 0.5},
                barColour(bar.palette, 1.0 - (i + 0.5) / rows));
  }
  canvas.frame(strip, kBlack, 1);
  for (double v : ticks.minor) {
    const double y = strip.y1 - bar.position(v) * strip.height();
    canvas.line(strip.x1, y, strip.x1 + kMinorTick, y, kBlack, 1);
  }
  for (std::size_t i = 0; i < ticks.major.size(); ++i) {
    const double y = strip.y1 - bar.position(ticks.major[i]) * strip.height();
    canvas.line(strip.x1, y, strip.x1 + kTick, y, kBlack, 1);
    if (!ticks.labelled[i]) continue;
    if (ticks.scale == AxisScale::Log) {
      const double h = Canvas::powerOfTenHeight(kTickText_px);
      canvas.powerOfTen(ticks.exponents[i], kTickText_px, strip.x1 + kTick + 3, y - 0.5 * h, Align::Start);
    } else {
      canvas.text(fitText(ticks.labels[i], kTickText_px, 1e9), strip.x1 + kTick + 3, y - 0.5 * lineHeight,
                  Align::Start);
    }
  }
}

double ColourBar::position(double value) const {
  if (scale == AxisScale::Log && lo > 0 && hi > lo) {
    return value > 0 ? std::clamp(std::log10(value / lo) / std::log10(hi / lo), 0.0, 1.0) : 0.0;
  }
  return hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
}

RasterLayout layoutRasterFigure(const RasterFigure& figure) {
  constexpr double pad = 10;
  RasterLayout l;
  const double barHeight = std::max<double>(figure.imageHeight, kSmallestBar);
  std::vector<double> barWidths;
  double barsWidth = 0;
  for (const ColourBar& bar : figure.bars) {
    barWidths.push_back(colourBarWidth(bar, barHeight));
    barsWidth += 2 * pad + barWidths.back();
  }
  l.width = static_cast<int>(std::ceil(pad + figure.imageWidth + barsWidth + pad));
  const double textWidth = l.width - 2 * pad;
  l.title = fitText(figure.title, kLabelText_px, textWidth, 3);
  double y = pad + l.title.height;
  for (const std::string& s : figure.subtitles) {
    l.subtitles.push_back(fitText(s, kTickText_px, textWidth, 3));
    y += 4 + l.subtitles.back().height;
  }
  y = std::ceil(y + pad);
  l.image = {pad, y, pad + figure.imageWidth, y + figure.imageHeight};
  double x = l.image.x1;
  for (double w : barWidths) {
    l.bars.push_back({x + 2 * pad, y, x + 2 * pad + w, y + barHeight});
    x += 2 * pad + w;
  }
  l.height = static_cast<int>(std::ceil(y + barHeight + pad));
  return l;
}

void drawRasterFrame(Canvas& canvas, const RasterFigure& figure, const RasterLayout& layout) {
  constexpr double pad = 10;
  canvas.text(layout.title, pad, pad, Align::Start);
  double y = pad + layout.title.height;
  for (const TextLayout& s : layout.subtitles) {
    canvas.text(s, pad, y + 4, Align::Start);
    y += 4 + s.height;
  }
  for (std::size_t b = 0; b < figure.bars.size(); ++b) drawColourBar(canvas, figure.bars[b], layout.bars[b]);
}

double scaleBarLength_m(double most_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(most_m)));
  for (const double mantissa : {5.0, 2.0, 1.0}) {
    if (mantissa * decade <= most_m * (1 + 1e-12)) return mantissa * decade;
  }
  return decade;
}

Box drawScaleBar(Canvas& canvas, const Box& picture, double metresPerPixel) {
  const double length_m = scaleBarLength_m(0.25 * (picture.x1 - picture.x0) * metresPerPixel);
  const double length_px = length_m / metresPerPixel;
  const TextLayout label = fitText(length_m >= 1000 ? fmt::format("{:g} km", length_m / 1000)
                                   : length_m >= 1  ? fmt::format("{:g} m", length_m)
                                                    : fmt::format("{:g} cm", length_m * 100),
                                   kSmallestText_px, 200);
  const double x = picture.x0 + kPad, bottom = picture.y1 - kPad;
  const Box panel{x - 4, bottom - label.height - kTick - 10, x + std::max(length_px, label.width) + 4, bottom};
  canvas.fill(panel, {255, 255, 255});
  const double y = bottom - 5;
  canvas.line(x, y, x + length_px, y, {}, 3);
  canvas.line(x, y - kTick, x, y, {}, 1.5);
  canvas.line(x + length_px, y - kTick, x + length_px, y, {}, 1.5);
  canvas.text(label, x + 0.5 * length_px, panel.y0 + 2, Align::Centre);
  return panel;
}

Box drawNorthArrow(Canvas& canvas, const Box& picture) {
  const TextLayout label = fitText("N", kSmallestText_px + 2, 40);
  constexpr double arrow = 24;
  const double cx = picture.x1 - kPad - 10, top = picture.y0 + kPad;
  const Box panel{cx - 10, top, cx + 10, top + label.height + arrow + 6};
  canvas.fill(panel, {255, 255, 255});
  canvas.text(label, cx, top + 1, Align::Centre);
  const double tip = top + label.height + 3, tail = tip + arrow;
  canvas.line(cx, tail, cx, tip, {}, 2);
  canvas.line(cx - 5, tip + 8, cx, tip, {}, 2);
  canvas.line(cx + 5, tip + 8, cx, tip, {}, 2);
  return panel;
}

}  // namespace plenoscene
