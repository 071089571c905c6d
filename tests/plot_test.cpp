// The plotting layer (io/plot.h): nice ticks against hand-computed cases, tick labels and
// units, figures whose every text stays inside the canvas without overlapping, legends
// that cover no data, raster figures whose titles fit.
#include "io/plot.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace plenoscene;

namespace {

std::vector<double> approxValues(const LinearTicks& t) {
  std::vector<double> v;
  for (double x : t.values) v.push_back(std::round(x * 1e9) / 1e9);
  return v;
}

// Whether the legend box covers a drawn curve or marker.
bool legendCoversData(const PanelLayout& p) {
  for (const auto& curve : p.curves) {
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const auto [x, y] = curve[i];
      if (std::isnan(x)) continue;
      const Box mark{x - p.markerRadius_px, y - p.markerRadius_px, x + p.markerRadius_px, y + p.markerRadius_px};
      if (mark.intersects(p.legend)) return true;
      if (i + 1 < curve.size() && !std::isnan(curve[i + 1].first) &&
          segmentMeetsBox(x, y, curve[i + 1].first, curve[i + 1].second, p.legend)) {
        return true;
      }
    }
  }
  return false;
}

void checkTextInsideAndApart(const FigureLayout& layout) {
  const Box canvas{0, 0, double(layout.width), double(layout.height)};
  for (std::size_t i = 0; i < layout.text.size(); ++i) {
    const Box& a = layout.text[i];
    CAPTURE(i, a.x0, a.y0, a.x1, a.y1);
    CHECK(canvas.contains(a));
    for (std::size_t j = 0; j < i; ++j) {
      const Box& b = layout.text[j];
      CAPTURE(j, b.x0, b.y0, b.x1, b.y1);
      CHECK_FALSE(a.inflated(-0.5).intersects(b.inflated(-0.5)));
    }
  }
}

PlotSeries line(const std::string& name, std::vector<std::pair<double, double>> points) {
  PlotSeries s{name, std::move(points)};
  return s;
}

}  // namespace

TEST_CASE("Plot: nice ticks of 1, 2 or 5 × 10^k, by hand", "[plot]") {
  // [0, 1], at most 6 ticks: 0.1 gives 11, 0.2 gives 6.
  LinearTicks t = niceTicks(0, 1, 6);
  CHECK(t.step == Approx(0.2));
  CHECK(approxValues(t) == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1});
  CHECK(t.decimals == 1);
  // [0.013, 0.087], at most 5: 0.02 widens to [0, 0.1] with 6 ticks, 0.05 to 3.
  t = niceTicks(0.013, 0.087, 5);
  CHECK(t.step == Approx(0.05));
  CHECK(approxValues(t) == std::vector<double>{0, 0.05, 0.1});
  CHECK(t.decimals == 2);
  // [300, 1100], at most 10: 50 gives 17, 100 gives 9.
  t = niceTicks(300, 1100, 10);
  CHECK(t.step == 100);
  CHECK(t.first == 300);
  CHECK(t.last == 1100);
  CHECK(t.values.size() == 9);
  CHECK(t.decimals == 0);
  // [−3.7, 12.2], at most 6: 2 widens to [−4, 14] (10 ticks), 5 to [−5, 15] (5).
  t = niceTicks(-3.7, 12.2, 6);
  CHECK(t.step == 5);
  CHECK(approxValues(t) == std::vector<double>{-5, 0, 5, 10, 15});
  // An empty range is widened by 10 %: [1110.6, 1357.4]; 50 gives 7 ticks, 100 gives 4.
  t = niceTicks(1234, 1234, 5);
  CHECK(t.step == 100);
  CHECK(approxValues(t) == std::vector<double>{1100, 1200, 1300, 1400});
  t = niceTicks(0, 0, 5);  // widened by 1: [−1, 1]
  CHECK(t.step == Approx(0.5));
  CHECK(approxValues(t) == std::vector<double>{-1, -0.5, 0, 0.5, 1});
  // Within the range only: [450, 650] at most 5 → 50; [0, 1.505] at most 8 → 0.2 (0.1 gives 16).
  t = niceTicksWithin(450, 650, 5);
  CHECK(approxValues(t) == std::vector<double>{450, 500, 550, 600, 650});
  t = niceTicksWithin(0, 1.505, 8);
  CHECK(t.step == Approx(0.2));
  CHECK(approxValues(t) == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1, 1.2, 1.4});
  t = niceTicksWithin(0.0123, 0.0187, 4);  // 0.002 gives 3: 0.014, 0.016, 0.018
  CHECK(t.step == Approx(0.002));
  CHECK(approxValues(t) == std::vector<double>{0.014, 0.016, 0.018});
}

TEST_CASE("Plot: tick labels, decades and units", "[plot]") {
  CHECK(tickLabel(0.30000000000000004, 1) == "0.3");
  CHECK(tickLabel(-1.5, 1) == "−1.5");
  CHECK(tickLabel(-0.0001, 2) == "0.00");
  CHECK(tickLabel(1500, 0) == "1500");
  CHECK(decadesOf(0.03, 2.5).lo == -2);
  CHECK(decadesOf(0.03, 2.5).hi == 1);
  CHECK(decadesOf(1, 1000).lo == 0);
  CHECK(decadesOf(1, 1000).hi == 3);
  CHECK(decadesOf(10, 10).lo == 0);  // one value: a decade on each side
  CHECK(decadesOf(10, 10).hi == 2);
  const std::string nbsp = kNoBreakSpace;
  CHECK(unitText("W m-2 sr-1 nm-1") == "W" + nbsp + "m⁻²" + nbsp + "sr⁻¹" + nbsp + "nm⁻¹");
  CHECK(unitText("m2") == "m²");
  CHECK(unitText("MiB") == "MiB");
  CHECK(unitText("10") == "10");
}

TEST_CASE("Plot: a figure's text stays inside the canvas and apart, whatever its length", "[plot]") {
  PlotPanel left{"a panel title long enough to need more than the width of its own panel, so it wraps",
                 {"wavelength of the channel, centre of its Gaussian response (nm)"},
                 {"irradiance (" + unitText("W m-2 nm-1") + ")"},
                 {line("E0", {{400, 1.8}, {550, 1.9}, {700, 1.4}}),
                  line("direct", {{400, 1.2}, {550, 1.5}, {700, 1.2}})},
                 {"a note under the entries"}};
  left.y.includeZero = true;
  PlotPanel right{"log axes",
                  {"rays (count)", AxisScale::Log},
                  {"|relative error| (dimensionless)", AxisScale::Log},
                  {line("rectangle", {{10, 0.3}, {100, 0.03}, {1000, 0.003}, {1e4, 3e-4}}),
                   line("not drawable", {{0, 1}, {-1, 2}})},
                  {}};
  PlotPanel small{"tiny values",
                  {"x (m)"},
                  {"L (" + unitText("W m-2 sr-1 nm-1") + ")"},
                  {line("L", {{0, 1.2e-5}, {1, 3.4e-5}, {2, 2.2e-5}})},
                  {}};
  const Figure figure{
      "plenoscene atmosphere: a description of the atmosphere that goes on and on, naming every "
      "part of the model, its sources and its parameters, far longer than the figure is wide",
      960,
      760,
      {{left, right}, {small}}};
  Canvas canvas(figure.width_px, figure.height_px);
  const FigureLayout layout = drawFigure(canvas, figure);
  REQUIRE(layout.panels.size() == 3);
  checkTextInsideAndApart(layout);
  for (const PanelLayout& p : layout.panels) {
    CHECK(p.cell.contains(p.plotArea));
    if (p.legend.width() > 0) {
      CHECK(p.cell.contains(p.legend));
      CHECK_FALSE(legendCoversData(p));
    }
  }
  // The series with no positive point is left out of the log panel.
  CHECK(layout.panels[1].curves.size() == 1);
  // Written as PNG.
  const auto path = std::filesystem::temp_directory_path() / "plenoscene_plot_test.png";
  writeFigure(path.string(), figure);
  CHECK(std::filesystem::file_size(path) > 1000);
  std::filesystem::remove(path);
}

TEST_CASE("Plot: the legend goes where it covers no data", "[plot]") {
  // A curve rising into the top-right corner: the legend goes to the top-left, inside.
  PlotPanel rising{"",
                   {"x (m)"},
                   {"y (m)"},
                   {line("rising", {{0, 0}, {0.5, 0.1}, {1, 1}}), line("flat", {{0, 0.2}, {1, 0.25}})},
                   {}};
  FigureLayout layout;
  {
    Canvas canvas(700, 450);
    layout = drawFigure(canvas, Figure{"", 700, 450, {{rising}}});
  }
  const PanelLayout& p = layout.panels[0];
  REQUIRE(p.legend.width() > 0);
  CHECK(p.legendInside);
  CHECK(p.plotArea.contains(p.legend));
  CHECK_FALSE(legendCoversData(p));
  CHECK(p.legend.x0 < 0.5 * (p.plotArea.x0 + p.plotArea.x1));  // not the top-right corner the curve takes

  // A zigzag over the whole axes leaves no room inside: the legend goes beside them.
  PlotSeries zigzag{"zigzag", {}};
  for (int i = 0; i <= 60; ++i) zigzag.points.emplace_back(i, i % 2 ? 1.0 : 0.0);
  PlotPanel full{"", {"x (m)"}, {"y (m)"}, {zigzag}, {}};
  full.y.max = 1;  // no room above the data either
  Canvas canvas(700, 450);
  layout = drawFigure(canvas, Figure{"", 700, 450, {{full}}});
  const PanelLayout& q = layout.panels[0];
  CHECK_FALSE(q.legendInside);
  CHECK_FALSE(q.legend.intersects(q.plotArea));
  CHECK(q.cell.contains(q.legend));
  checkTextInsideAndApart(layout);

  // In a narrow panel a wide legend goes below the axes, under the x label.
  full.series[0].name = "a zigzag with a long name, over every part of the axes";
  Canvas narrow(700, 450);
  layout = drawFigure(narrow, Figure{"", 700, 450, {{full, full}}});
  for (const PanelLayout& n : layout.panels) {
    CHECK_FALSE(n.legendInside);
    CHECK(n.legend.y0 > n.plotArea.y1);
    CHECK(n.cell.contains(n.legend));
  }
  checkTextInsideAndApart(layout);

  // Curves near the top with a free y range: the axis makes room above them.
  PlotPanel high{"",
                 {"x (m)"},
                 {"y (m)"},
                 {line("a", {{0, 1}, {0.5, 0.95}, {1, 1}}), line("b", {{0, 0.9}, {1, 0.92}}),
                  line("c", {{0, 0.1}, {0.5, 0.5}, {1, 0.1}}), line("d", {{0, 0.5}, {0.5, 0.1}, {1, 0.5}})},
                 {}};
  Canvas other(700, 450);
  layout = drawFigure(other, Figure{"", 700, 450, {{high}}});
  CHECK(layout.panels[0].legendInside);
  CHECK_FALSE(legendCoversData(layout.panels[0]));
}

TEST_CASE("Plot: a raster figure's title fits a narrow picture, its colour bar has nice ticks", "[plot]") {
  const RasterFigure figure{"E_dir at 550nm — side view (from the South, 30° up) — a scene with a long name",
                            {"range 0 to 1.505" + std::string(kNoBreakSpace) + unitText("W m-2 nm-1")},
                            80,
                            60,
                            {{0, 1.505, "E_dir (" + unitText("W m-2 nm-1") + ")"},
                             {0, 2, "a second bar", BarPalette::Red},
                             {1.5e-4, 0.0177, "a log bar", BarPalette::Viridis, AxisScale::Log}}};
  const RasterLayout layout = layoutRasterFigure(figure);
  CHECK(layout.title.width <= layout.width - 20);
  for (const std::string& l : layout.title.lines) CHECK(textWidth(l, layout.title.size_px) <= layout.width - 20);
  CHECK(layout.image.width() == 80);
  CHECK(layout.image.height() == 60);
  Canvas canvas(layout.width, layout.height);
  drawRasterFrame(canvas, figure, layout);
  const Box all{0, 0, double(layout.width), double(layout.height)};
  CHECK(all.contains(layout.image));
  REQUIRE(layout.bars.size() == 3);
  for (const Box& bar : layout.bars) {
    CHECK(all.contains(bar));
    CHECK_FALSE(layout.image.intersects(bar));
  }
  CHECK_FALSE(layout.bars[0].intersects(layout.bars[1]));
  CHECK_FALSE(layout.bars[1].intersects(layout.bars[2]));
  for (const Box& b : canvas.textBoxes()) {
    CAPTURE(b.x0, b.y0, b.x1, b.y1);
    CHECK(all.contains(b));
    CHECK_FALSE(b.intersects(layout.image));
  }
  CHECK(colourBarWidth(figure.bars[0], 300) < 200);
}

TEST_CASE("Plot: a scale bar of 1, 2 or 5 × 10^k m and a north arrow stay inside the picture", "[plot]") {
  // Reference: the nice lengths by hand; the panels and texts inside the picture's box.
  CHECK(scaleBarLength_m(0.93) == Approx(0.5));
  CHECK(scaleBarLength_m(2.5) == Approx(2));
  CHECK(scaleBarLength_m(10) == Approx(10));
  CHECK(scaleBarLength_m(0.07) == Approx(0.05));
  CHECK(scaleBarLength_m(1999) == Approx(1000));
  for (const double metresPerPixel : {0.0004, 0.017, 2.5, 40.0}) {
    Canvas canvas(400, 300);
    const Box picture{20, 30, 380, 290};
    const Box bar = drawScaleBar(canvas, picture, metresPerPixel);
    const Box north = drawNorthArrow(canvas, picture);
    CAPTURE(metresPerPixel);
    for (const Box& b : {bar, north}) {
      CHECK(b.x0 >= picture.x0);
      CHECK(b.x1 <= picture.x1);
      CHECK(b.y0 >= picture.y0);
      CHECK(b.y1 <= picture.y1);
    }
    CHECK(bar.x1 <= north.x0);  // apart: bottom-left and top-right
    for (const Box& text : canvas.textBoxes()) {
      CHECK(text.x0 >= bar.x0 - 1e-9);
      CHECK(text.x1 <= std::max(bar.x1, north.x1) + 1e-9);
    }
  }
}
