#include "io/canvas.h"

#include "core/units.h"
#include "io/png_writer.h"

#include <cairo.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace plenoscene {
namespace {

constexpr const char* kFont = "DejaVu Sans";

void useFont(cairo_t* cr, double size_px) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

// A 1 × 1 surface per thread on which text is measured before a canvas exists; image
// surfaces share the font options, so measures equal what a canvas draws.
cairo_t* measuringContext() {
  struct Context {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t* cr = cairo_create(surface);
    ~Context() {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
    }
  };
  thread_local Context context;
  return context.cr;
}

double widthOn(cairo_t* cr, const std::string& text, double size_px) {
  if (text.empty()) return 0;
  useFont(cr, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return std::max(e.x_advance, e.x_bearing + e.width);
}

cairo_font_extents_t fontExtents(double size_px) {
  cairo_t* cr = measuringContext();
  useFont(cr, size_px);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  return f;
}

// Words split at spaces; a lone dash or similar sign stays with the word before it, so no
// line starts with one.
std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    if (i >= text.size()) break;
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    std::string word = text.substr(i, j - i);
    const bool sign = word == "—" || word == "–" || word == "-" || word == "=" || word == ":" || word == "·";
    if (sign && !words.empty()) {
      words.back() += " " + word;
    } else {
      words.push_back(std::move(word));
    }
    i = j;
  }
  return words;
}

// Pieces of `word` no wider than maxWidth, cut between UTF-8 characters.
std::vector<std::string> brokenWord(const std::string& word, double size_px, double maxWidth) {
  std::vector<std::string> pieces;
  std::string piece;
  for (std::size_t i = 0; i < word.size();) {
    std::size_t n = 1;
    while (i + n < word.size() && (static_cast<unsigned char>(word[i + n]) & 0xC0) == 0x80) ++n;
    const std::string character = word.substr(i, n);
    if (!piece.empty() && textWidth(piece + character, size_px) > maxWidth) {
      pieces.push_back(piece);
      piece.clear();
    }
    piece += character;
    i += n;
  }
  if (!piece.empty()) pieces.push_back(piece);
  return pieces;
}

// Greedy wrapping at spaces; empty when it takes more than maxLines lines or, unless words
// may be broken, when a word is wider than maxWidth.
std::vector<std::string> wrapped(const std::vector<std::string>& words, double size_px, double maxWidth, int maxLines,
                                 bool breakWords) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& word : words) {
    std::vector<std::string> pieces{word};
    if (textWidth(word, size_px) > maxWidth) {
      if (!breakWords) return {};
      pieces = brokenWord(word, size_px, maxWidth);
    }
    for (const std::string& piece : pieces) {
      if (line.empty()) {
        line = piece;
      } else if (textWidth(line + " " + piece, size_px) <= maxWidth) {
        line += " " + piece;
      } else {
        lines.push_back(line);
        line = piece;
      }
    }
  }
  if (!line.empty()) lines.push_back(line);
  if (static_cast<int>(lines.size()) > maxLines) return {};
  return lines;
}

TextLayout layoutOf(std::vector<std::string> lines, double size_px) {
  const cairo_font_extents_t f = fontExtents(size_px);
  TextLayout t;
  t.size_px = size_px;
  t.ascent = f.ascent;
  t.lineHeight = std::max(f.height, f.ascent + f.descent);
  for (const std::string& line : lines) t.width = std::max(t.width, textWidth(line, size_px));
  t.height = t.lineHeight * static_cast<double>(lines.size());
  t.lines = std::move(lines);
  return t;
}

}  // namespace

bool segmentMeetsBox(double ax, double ay, double bx, double by, const Box& box) {
  // Liang–Barsky: the part of the segment inside each slab.
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - box.x0, box.x1 - ax, ay - box.y0, box.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

double textWidth(const std::string& text, double size_px) { return widthOn(measuringContext(), text, size_px); }

TextLayout fitText(const std::string& text, double size_px, double maxWidth, int maxLines) {
  const std::vector<std::string> words = wordsOf(text);
  if (words.empty()) return layoutOf({}, size_px);
  const double smallest = std::min(size_px, kSmallestText_px);
  const double shrunk = std::min(size_px, std::max(kSmallestText_px, 0.8 * size_px));
  const double step = std::max(0.5, 0.04 * size_px);
  for (int lines = 1; lines <= std::max(1, maxLines); ++lines) {
    for (double s = size_px; s >= shrunk - 1e-9; s -= step) {
      std::vector<std::string> fitted = wrapped(words, s, maxWidth, lines, false);
      if (!fitted.empty()) return layoutOf(std::move(fitted), s);
    }
  }
  for (double s = shrunk; s >= smallest - 1e-9; s -= step) {
    std::vector<std::string> fitted = wrapped(words, s, maxWidth, std::max(1, maxLines), false);
    if (!fitted.empty()) return layoutOf(std::move(fitted), s);
  }
  return layoutOf(wrapped(words, smallest, maxWidth, INT_MAX, true), smallest);
}

struct Canvas::Cairo {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int width = 0, height = 0;
  ~Cairo() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
  void colour(Rgb c) const { cairo_set_source_rgb(cr, c.r, c.g, c.b); }
  void dash(Dash d, double width_px) const {
    if (d == Dash::Dashed) {
      const double pattern[2] = {4 * width_px + 2, 2 * width_px + 2};
      cairo_set_dash(cr, pattern, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    } else if (d == Dash::Dotted) {
      const double pattern[2] = {0, 2.5 * width_px};
      cairo_set_dash(cr, pattern, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    }
  }
  // The lines of a layout, the block's top-left at (x, y) with lines aligned inside its width.
  void lines(const TextLayout& t, double x, double y, Align align) const {
    useFont(cr, t.size_px);
    for (std::size_t i = 0; i < t.lines.size(); ++i) {
      const double w = widthOn(cr, t.lines[i], t.size_px);
      const double left = align == Align::Start    ? x
                          : align == Align::Centre ? x + 0.5 * (t.width - w)
                                                   : x + t.width - w;
      cairo_move_to(cr, left, y + t.ascent + t.lineHeight * static_cast<double>(i));
      cairo_show_text(cr, t.lines[i].c_str());
    }
  }
};

Canvas::Canvas(int width_px, int height_px) : cairo_(std::make_unique<Cairo>()) {
  cairo_->width = std::max(1, width_px);
  cairo_->height = std::max(1, height_px);
  cairo_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, cairo_->width, cairo_->height);
  cairo_->cr = cairo_create(cairo_->surface);
  if (cairo_status(cairo_->cr) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cairo cannot make a " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                             " canvas");
  }
  cairo_set_source_rgb(cairo_->cr, 1, 1, 1);
  cairo_paint(cairo_->cr);
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

int Canvas::width() const { return cairo_->width; }
int Canvas::height() const { return cairo_->height; }

Box Canvas::text(const TextLayout& layout, double x, double y, Align align, Rgb colour) {
  const double left = align == Align::Start ? x : align == Align::Centre ? x - 0.5 * layout.width : x - layout.width;
  cairo_->colour(colour);
  cairo_->lines(layout, left, y, align);
  const Box box{left, y, left + layout.width, y + layout.height};
  textBoxes_.push_back(box);
  return box;
}

Box Canvas::verticalText(const TextLayout& layout, double cx, double cy, Rgb colour) {
  cairo_t* cr = cairo_->cr;
  cairo_save(cr);
  cairo_translate(cr, cx, cy);
  cairo_rotate(cr, -kPi / 2);
  cairo_->colour(colour);
  cairo_->lines(layout, -0.5 * layout.width, -0.5 * layout.height, Align::Centre);
  cairo_restore(cr);
  const Box box{cx - 0.5 * layout.height, cy - 0.5 * layout.width, cx + 0.5 * layout.height, cy + 0.5 * layout.width};
  textBoxes_.push_back(box);
  return box;
}

double Canvas::powerOfTenWidth(int exponent, double size_px) {
  return textWidth("10", size_px) + textWidth(std::to_string(exponent), 0.7 * size_px);
}

double Canvas::powerOfTenHeight(double size_px) {
  const cairo_font_extents_t base = fontExtents(size_px), raised = fontExtents(0.7 * size_px);
  return std::max(base.ascent, 0.45 * size_px + raised.ascent) + base.descent;
}

Box Canvas::powerOfTen(int exponent, double size_px, double x, double y, Align align, Rgb colour) {
  const std::string power = std::to_string(exponent);
  const cairo_font_extents_t base = fontExtents(size_px), raised = fontExtents(0.7 * size_px);
  const double width = powerOfTenWidth(exponent, size_px);
  const double lift = 0.45 * size_px;  // the exponent's baseline above the base's
  const double top = std::max(base.ascent, lift + raised.ascent);
  const double baseline = y + top;
  const double left = align == Align::Start ? x : align == Align::Centre ? x - 0.5 * width : x - width;
  cairo_t* cr = cairo_->cr;
  cairo_->colour(colour);
  useFont(cr, size_px);
  cairo_move_to(cr, left, baseline);
  cairo_show_text(cr, "10");
  const double baseWidth = widthOn(cr, "10", size_px);
  useFont(cr, 0.7 * size_px);
  cairo_move_to(cr, left + baseWidth, baseline - lift);
  cairo_show_text(cr, power.c_str());
  const Box box{left, y, left + width, baseline + base.descent};
  textBoxes_.push_back(box);
  return box;
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb colour, double width_px, Dash dash) {
  polyline({{x0, y0}, {x1, y1}}, colour, width_px, dash);
}

void Canvas::polyline(const std::vector<std::pair<double, double>>& points, Rgb colour, double width_px, Dash dash) {
  if (points.size() < 2) return;
  cairo_t* cr = cairo_->cr;
  cairo_->colour(colour);
  cairo_->dash(dash, width_px);
  cairo_set_line_width(cr, width_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_move_to(cr, points[0].first, points[0].second);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].first, points[i].second);
  cairo_stroke(cr);
  cairo_->dash(Dash::Solid, width_px);
}

void Canvas::fill(const Box& box, Rgb colour) {
  cairo_->colour(colour);
  cairo_rectangle(cairo_->cr, box.x0, box.y0, box.width(), box.height());
  cairo_fill(cairo_->cr);
}

void Canvas::frame(const Box& box, Rgb colour, double width_px) {
  cairo_->colour(colour);
  cairo_->dash(Dash::Solid, width_px);
  cairo_set_line_width(cairo_->cr, width_px);
  cairo_rectangle(cairo_->cr, box.x0, box.y0, box.width(), box.height());
  cairo_stroke(cairo_->cr);
}

void Canvas::circle(double cx, double cy, double radius, Rgb colour, double width_px) {
  cairo_t* cr = cairo_->cr;
  cairo_->colour(colour);
  cairo_new_path(cr);
  cairo_arc(cr, cx, cy, radius, 0, 2 * kPi);
  if (width_px > 0) {
    cairo_->dash(Dash::Solid, width_px);
    cairo_set_line_width(cr, width_px);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
}

void Canvas::marker(double x, double y, MarkerShape shape, Rgb colour, double r) {
  cairo_t* cr = cairo_->cr;
  cairo_->colour(colour);
  cairo_new_path(cr);
  switch (shape) {
    case MarkerShape::None: return;
    case MarkerShape::Circle: cairo_arc(cr, x, y, r, 0, 2 * kPi); break;
    case MarkerShape::Square: cairo_rectangle(cr, x - 0.9 * r, y - 0.9 * r, 1.8 * r, 1.8 * r); break;
    case MarkerShape::Triangle:
      cairo_move_to(cr, x, y - 1.2 * r);
      cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r);
      cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
      cairo_close_path(cr);
      break;
    case MarkerShape::Diamond:
      cairo_move_to(cr, x, y - 1.3 * r);
      cairo_line_to(cr, x + 1.3 * r, y);
      cairo_line_to(cr, x, y + 1.3 * r);
      cairo_line_to(cr, x - 1.3 * r, y);
      cairo_close_path(cr);
      break;
    case MarkerShape::Cross:
      cairo_->dash(Dash::Solid, 2);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x - r, y + r);
      cairo_line_to(cr, x + r, y - r);
      cairo_stroke(cr);
      return;
  }
  cairo_fill(cr);
}

void Canvas::pixels(int x, int y, int width, int height, const std::uint32_t* words, std::uint32_t skip) {
  cairo_surface_flush(cairo_->surface);
  unsigned char* data = cairo_image_surface_get_data(cairo_->surface);
  const int stride = cairo_image_surface_get_stride(cairo_->surface);
  for (int row = std::max(0, -y); row < height && y + row < cairo_->height; ++row) {
    auto* target = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y + row) * stride);
    for (int column = std::max(0, -x); column < width && x + column < cairo_->width; ++column) {
      const std::uint32_t w = words[static_cast<std::size_t>(row) * width + column];
      if (w != skip) target[x + column] = w & 0x00FFFFFFu;
    }
  }
  cairo_surface_mark_dirty(cairo_->surface);
}

void Canvas::clip(const Box& box) {
  cairo_save(cairo_->cr);
  cairo_rectangle(cairo_->cr, box.x0, box.y0, box.width(), box.height());
  cairo_clip(cairo_->cr);
}

void Canvas::unclip() { cairo_restore(cairo_->cr); }

void Canvas::writePng(const std::string& path) {
  cairo_surface_flush(cairo_->surface);
  writePngRgb24(path, cairo_->width, cairo_->height, cairo_image_surface_get_data(cairo_->surface),
                cairo_image_surface_get_stride(cairo_->surface));
}

}  // namespace plenoscene
