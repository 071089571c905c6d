// The canvas (io/canvas.h): text measured with cairo's extents and fitted into a width by
// wrapping, shrinking and, last, breaking words; boxes of what was drawn; segment tests.
#include "io/canvas.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace plenoscene;

namespace {

// Every line, measured again, within `width`.
bool linesWithin(const TextLayout& t, double width) {
  for (const std::string& line : t.lines) {
    if (textWidth(line, t.size_px) > width + 1e-9) return false;
  }
  return t.width <= width + 1e-9;
}

std::string joinedLines(const TextLayout& t) {
  std::string s;
  for (const std::string& line : t.lines) s += (s.empty() ? "" : " ") + line;
  return s;
}

}  // namespace

TEST_CASE("Canvas: text that fits stays on one line at its size", "[canvas]") {
  const TextLayout t = fitText("E_dir at 550nm", 16, 1000);
  REQUIRE(t.lines.size() == 1);
  CHECK(t.size_px == 16);
  CHECK(t.width == Approx(textWidth("E_dir at 550nm", 16)));
  CHECK(t.width > 50);  // DejaVu Sans at 16 px: about 8 px a character
  CHECK(t.height == Approx(t.lineHeight));
  CHECK(fitText("", 16, 100).lines.empty());
}

TEST_CASE("Canvas: a title a little too wide is shrunk, a long one wrapped, never wider than allowed", "[canvas]") {
  const std::string title = "E_dir at 550nm — side view (from the South, 30° up) — sphere-over-ground";
  const double full = textWidth(title, 16);
  // 10 % too wide: one line, smaller, within the width.
  const TextLayout shrunk = fitText(title, 16, 0.9 * full);
  REQUIRE(shrunk.lines.size() == 1);
  CHECK(shrunk.size_px < 16);
  CHECK(shrunk.size_px >= 0.8 * 16);
  CHECK(linesWithin(shrunk, 0.9 * full));
  // Half as wide: two lines, no line starting with the dash.
  const TextLayout wrapped = fitText(title, 16, 0.55 * full);
  CHECK(wrapped.lines.size() == 2);
  CHECK(linesWithin(wrapped, 0.55 * full));
  for (const std::string& line : wrapped.lines) CHECK(line.rfind("—", 0) != 0);
  CHECK(joinedLines(wrapped) == title);
  CHECK(wrapped.height == Approx(2 * wrapped.lineHeight));
  // Far too narrow: the smallest size, as many lines as it takes.
  const TextLayout narrow = fitText(title, 16, 90);
  CHECK(narrow.size_px == kSmallestText_px);
  CHECK(narrow.lines.size() > 3);
  CHECK(linesWithin(narrow, 90));
  std::string letters = joinedLines(narrow), expected = title;  // a broken word has no space at its break
  letters.erase(std::remove(letters.begin(), letters.end(), ' '), letters.end());
  expected.erase(std::remove(expected.begin(), expected.end(), ' '), expected.end());
  CHECK(letters == expected);
}

TEST_CASE("Canvas: a word wider than the space is broken between characters", "[canvas]") {
  const std::string word = "L_o_60_240_at_550nm_seen_from_zenith_60°";
  const TextLayout t = fitText(word, 14, 60);
  CHECK(t.lines.size() > 1);
  CHECK(linesWithin(t, 60));
  std::string rejoined;
  for (const std::string& line : t.lines) rejoined += line;
  CHECK(rejoined == word);  // the UTF-8 degree sign stays whole
}

TEST_CASE("Canvas: a no-break space keeps a number with its unit", "[canvas]") {
  const std::string nbsp = kNoBreakSpace;
  const std::string value = "1.505" + nbsp + "W" + nbsp + "m⁻²" + nbsp + "nm⁻¹";
  const TextLayout t = fitText("range 0 to " + value, 14, textWidth(value, 14) + 5);
  REQUIRE(t.lines.size() == 2);
  CHECK(t.lines[0] == "range 0 to");
  CHECK(t.lines[1] == value);
}

TEST_CASE("Canvas: drawn text is recorded where it was drawn", "[canvas]") {
  Canvas canvas(300, 200);
  CHECK(canvas.width() == 300);
  CHECK(canvas.height() == 200);
  const TextLayout t = fitText("a title of some length", 18, 280);
  const Box centred = canvas.text(t, 150, 10, Align::Centre);
  CHECK(centred.x0 == Approx(150 - 0.5 * t.width));
  CHECK(centred.height() == Approx(t.height));
  const Box right = canvas.text(t, 290, 100, Align::End);
  CHECK(right.x1 == Approx(290));
  const Box vertical = canvas.verticalText(fitText("y label", 16, 150), 20, 100);
  CHECK(vertical.width() < vertical.height());  // turned a quarter
  const Box power = canvas.powerOfTen(-3, 14, 100, 150, Align::Start);
  CHECK(power.width() == Approx(Canvas::powerOfTenWidth(-3, 14)));
  CHECK(power.height() == Approx(Canvas::powerOfTenHeight(14)));
  REQUIRE(canvas.textBoxes().size() == 4);
  const Box all{0, 0, 300, 200};
  for (const Box& b : canvas.textBoxes()) CHECK(all.contains(b));
}

TEST_CASE("Canvas: segments against boxes", "[canvas]") {
  const Box box{10, 10, 20, 20};
  CHECK(segmentMeetsBox(0, 15, 30, 15, box));   // straight through
  CHECK(segmentMeetsBox(12, 12, 14, 14, box));  // inside
  CHECK(segmentMeetsBox(0, 0, 30, 30, box));    // the diagonal
  CHECK_FALSE(segmentMeetsBox(0, 0, 30, 0, box));
  CHECK_FALSE(segmentMeetsBox(0, 25, 25, 50, box));
  CHECK_FALSE(segmentMeetsBox(0, 12, 9, 30, box));  // would meet it if extended
  CHECK(segmentMeetsBox(15, 0, 15, 10, box));       // touches the edge
}
