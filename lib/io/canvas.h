// The drawing surface of every picture the project writes (io/plot.h draws figures on it):
// an RGB raster drawn with cairo, which stays inside lib/io, and encoded by
// io/png_writer.h. Text is DejaVu Sans (Debian package fonts-dejavu-core). Text is laid out
// before it is drawn (fitText): measured with cairo's text extents and kept within the width
// it is given, by wrapping at spaces, then by shrinking down to kSmallestText_px, then by
// breaking words; the canvas records the box of every text it draws, so tests can check
// that nothing leaves the canvas or overlaps.
// A Canvas is used by one thread at a time; separate canvases may be drawn in parallel.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

// The smallest font size the pictures use: text is wrapped before it gets smaller.
inline constexpr double kSmallestText_px = 12;

// U+00A0: text is wrapped at ASCII spaces only; this one joins a number to its unit.
inline constexpr const char* kNoBreakSpace = "\u00a0";

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

// An axis-aligned box in pixels, y down.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool intersects(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const Box& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1; }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  Box inflated(double d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
};

// Whether the segment (ax, ay)–(bx, by) meets the box.
bool segmentMeetsBox(double ax, double ay, double bx, double by, const Box& box);

// Text laid out into lines at one font size; width and height are the block's measured
// extents (widest line; lines × lineHeight).
struct TextLayout {
  std::vector<std::string> lines;
  double size_px = 0;
  double width = 0;
  double height = 0;
  double lineHeight = 0;
  double ascent = 0;  // from a line's top to its baseline
};

// Measured width of one line of text at a font size (the larger of cairo's advance and ink
// extent).
double textWidth(const std::string& text, double size_px);

// Lays `text` out within `maxWidth` pixels: on one line at size_px if it fits, else wrapped
// at spaces into at most `maxLines` lines, shrinking the font by steps down to
// max(kSmallestText_px, 0.8·size_px) where that avoids a further line; at the smallest size,
// as many lines as it takes, breaking words that are wider than `maxWidth` by characters.
// The result is never wider than maxWidth (unless one character is).
TextLayout fitText(const std::string& text, double size_px, double maxWidth, int maxLines = 3);

enum class Align { Start, Centre, End };

enum class Dash { Solid, Dashed, Dotted };

enum class MarkerShape { None, Circle, Square, Triangle, Diamond, Cross };

class Canvas {
 public:
  Canvas(int width_px, int height_px);  // white
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;

  int width() const;
  int height() const;

  // Draws a laid-out text whose block's top edge is at y and whose lines are aligned at x
  // (Start: x is the left edge; Centre: the middle; End: the right edge); returns the block.
  Box text(const TextLayout& layout, double x, double y, Align align, Rgb colour = {});
  // The same, turned a quarter counter-clockwise (reading upward), centred at (cx, cy).
  Box verticalText(const TextLayout& layout, double cx, double cy, Rgb colour = {});
  // "10" with `exponent` raised, at size_px (the exponent at 0.7 of it), its top edge at y.
  Box powerOfTen(int exponent, double size_px, double x, double y, Align align, Rgb colour = {});
  static double powerOfTenWidth(int exponent, double size_px);
  static double powerOfTenHeight(double size_px);

  void line(double x0, double y0, double x1, double y1, Rgb colour, double width_px, Dash dash = Dash::Solid);
  void polyline(const std::vector<std::pair<double, double>>& points, Rgb colour, double width_px,
                Dash dash = Dash::Solid);
  void fill(const Box& box, Rgb colour);
  void frame(const Box& box, Rgb colour, double width_px);
  void circle(double cx, double cy, double radius, Rgb colour, double width_px);  // width 0: filled
  void marker(double x, double y, MarkerShape shape, Rgb colour, double radius);
  // Rows of 0x00RRGGBB words, `width` of them per row, placed with their top-left at (x, y);
  // words equal to `skip` are left as they are.
  void pixels(int x, int y, int width, int height, const std::uint32_t* words, std::uint32_t skip = 0xFF000000u);

  // Drawing outside `box` is left out until unclip().
  void clip(const Box& box);
  void unclip();

  // Every text block drawn so far, in order.
  const std::vector<Box>& textBoxes() const { return textBoxes_; }

  // Writes the canvas as PNG, atomically; throws std::runtime_error when it cannot.
  void writePng(const std::string& path);

 private:
  struct Cairo;
  std::unique_ptr<Cairo> cairo_;
  std::vector<Box> textBoxes_;
};

}  // namespace plenoscene
