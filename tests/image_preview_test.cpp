// Colour of the PNG previews against published colorimetry: the CIE 1931 2° observer
// (CIE 015:2018; CIE S 014-1), its spectrum locus, illuminant E, sRGB (IEC 61966-2-1:1999)
// and the viridis colour map's published stops; PNGs are read back with libpng.
#include "io/cie1931_table.h"
#include "io/image_preview.h"
#include "io/srgb.h"
#include "io/tristimulus.h"

#include "scene_fixtures.h"

#include <png.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Detail::Approx;

namespace {

std::array<double, 2> chromaticity(const Xyz& xyz) {
  const double sum = xyz[0] + xyz[1] + xyz[2];
  return {xyz[0] / sum, xyz[1] / sum};
}

// A spectrum that is 1 at `peak_nm` and 0 at every other wavelength of a 1 nm grid around it.
Xyz monochromatic(double peak_nm) {
  std::vector<double> wavelengths, spectrum;
  for (double w = peak_nm - 10; w <= peak_nm + 10; w += 1) {
    wavelengths.push_back(w);
    spectrum.push_back(w == peak_nm ? 1 : 0);
  }
  return TristimulusWeights(wavelengths)(spectrum);
}

// 3 × 3 inverse by cofactors.
std::array<std::array<double, 3>, 3> inverse(const std::array<std::array<double, 3>, 3>& m) {
  std::array<std::array<double, 3>, 3> r{};
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
      r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
    }
  }
  return r;
}

// XYZ → linear sRGB derived from the standard's primaries and D65 white (IEC 61966-2-1 §5.1;
// the usual RGB-to-XYZ construction, e.g. Poynton, Digital Video and HD, 2012, ch. 26).
std::array<std::array<double, 3>, 3> srgbFromXyzDerived() {
  const double primaries[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
  const double white[2] = {0.3127, 0.3290};
  std::array<std::array<double, 3>, 3> p{};
  for (int j = 0; j < 3; ++j) {
    const double x = primaries[j][0], y = primaries[j][1];
    p[0][j] = x / y;
    p[1][j] = 1;
    p[2][j] = (1 - x - y) / y;
  }
  const double w[3] = {white[0] / white[1], 1, (1 - white[0] - white[1]) / white[1]};
  const auto pInverse = inverse(p);
  std::array<std::array<double, 3>, 3> xyzFromRgb{};
  for (int j = 0; j < 3; ++j) {
    const double s = pInverse[j][0] * w[0] + pInverse[j][1] * w[1] + pInverse[j][2] * w[2];
    for (int i = 0; i < 3; ++i) xyzFromRgb[i][j] = s * p[i][j];
  }
  return inverse(xyzFromRgb);
}

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::array<int, 3> at(int column, int row) const {
    const std::size_t i = 4 * static_cast<std::size_t>(row * width + column);
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
  int alpha(int column, int row) const { return rgba[4 * static_cast<std::size_t>(row * width + column) + 3]; }
};

Png readPng(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, path.c_str()) != 0);
  image.format = PNG_FORMAT_RGBA;
  Png png;
  png.width = static_cast<int>(image.width);
  png.height = static_cast<int>(image.height);
  png.rgba.resize(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, png.rgba.data(), 0, nullptr) != 0);
  return png;
}

SpectralImage uniformImage(const SpectralGrid& grid, int width, int height, float value) {
  SpectralImage image;
  image.width = width;
  image.height = height;
  image.grid = grid;
  image.radiance.assign(static_cast<std::size_t>(width * height) * grid.size(), value);
  image.surfaceSeen.assign(static_cast<std::size_t>(width * height), 1);
  return image;
}

}  // namespace

TEST_CASE("CIE 1931 table: published values of the 2-degree observer", "[colour]") {
  // The CIE 1931 observer's 5 nm table (CIE S 014-1 / ISO 11664-1), rows 450, 550, 555 and 600 nm.
  const auto row = [](int nm) { return cie1931::kColourMatching[static_cast<std::size_t>((nm - 360) / 5)]; };
  CHECK(row(450)[0] == Approx(0.33620).margin(1e-5));
  CHECK(row(450)[1] == Approx(0.03800).margin(1e-5));
  CHECK(row(450)[2] == Approx(1.77211).margin(1e-5));
  CHECK(row(550)[0] == Approx(0.43345).margin(1e-5));
  CHECK(row(550)[1] == Approx(0.99495).margin(1e-5));
  CHECK(row(550)[2] == Approx(0.00875).margin(1e-5));
  CHECK(row(555)[1] == 1.0);  // the photopic peak
  CHECK(row(600)[0] == Approx(1.06220).margin(1e-5));
  CHECK(row(600)[1] == Approx(0.63100).margin(1e-5));
}

TEST_CASE("Tristimulus: equal-energy white gives X = Y = Z and the published integral of ybar", "[colour]") {
  // A constant spectrum (one channel, extended flat) integrates the matching functions over 360–830 nm.
  const TristimulusWeights weights({550});
  const Xyz e = weights(std::vector<double>{1});
  // The integral of ybar over the CIE 1 nm table, 360–830 nm, is 106.856895 (the value behind
  // the normalising constant of CIE 015); the 5 nm table agrees to 2e-4. The table is normalised so that illuminant E
  // has x = y = 1/3; its published values (4–7 significant digits) keep X, Y, Z equal to 4e-4.
  CHECK(e[1] == Approx(106.856895).margin(1e-3));
  CHECK(e[0] / e[1] == Approx(1).margin(4e-4));
  CHECK(e[2] / e[1] == Approx(1).margin(4e-4));
  const auto xy = chromaticity(e);
  CHECK(xy[0] == Approx(1.0 / 3).margin(1e-4));
  CHECK(xy[1] == Approx(1.0 / 3).margin(1e-4));
  // Any sampling of a constant spectrum integrates to the same values.
  const TristimulusWeights fine({400, 401.5, 555, 700.25});
  const Xyz e2 = fine(std::vector<double>{1, 1, 1, 1});
  for (int k = 0; k < 3; ++k) CHECK(e2[k] == Approx(e[k]).epsilon(1e-12));
}

TEST_CASE("Tristimulus: monochromatic light lands on the published spectrum locus", "[colour]") {
  // The published chromaticity coordinates of the spectrum locus, 2° observer (CIE 015 tables).
  const struct {
    double nm, x, y;
  } locus[] = {{450, 0.15664, 0.01771}, {500, 0.00817, 0.53842}, {550, 0.30160, 0.69231}, {600, 0.62704, 0.37249}};
  for (const auto& point : locus) {
    INFO(point.nm << " nm");
    const auto xy = chromaticity(monochromatic(point.nm));
    CHECK(xy[0] == Approx(point.x).margin(5e-4));
    CHECK(xy[1] == Approx(point.y).margin(5e-4));
  }
}

TEST_CASE("sRGB: the standard's matrix and transfer function", "[colour]") {
  const auto derived = srgbFromXyzDerived();
  for (int j = 0; j < 3; ++j) {
    Xyz unit{};
    unit[j] = 1;
    const LinearRgb column = linearSrgbFromXyz(unit);
    for (int i = 0; i < 3; ++i) CHECK(column[i] == Approx(derived[i][j]).margin(5e-4));  // 4-decimal rounding
  }
  // D65 white (Y = 1) is RGB (1, 1, 1).
  const LinearRgb d65 = linearSrgbFromXyz({0.3127 / 0.3290, 1, (1 - 0.3127 - 0.3290) / 0.3290});
  for (double c : d65) CHECK(c == Approx(1).margin(1e-3));
  // IEC 61966-2-1 transfer: the linear segment's end, mid grey and 18 % grey.
  CHECK(srgbEncode(0.0031308) == Approx(0.0404500).margin(1e-6));
  CHECK(srgbEncode(0.5) == Approx(0.7353570).margin(1e-6));
  CHECK(srgbEncode(0.18) == Approx(0.4613561).margin(1e-6));
  CHECK(srgbByte(0.5) == 188);
  CHECK(srgbByte(2.0) == 255);
  CHECK(srgbByte(-1.0) == 0);
}

TEST_CASE("Preview colouring rule", "[colour]") {
  CHECK(previewColouring(SpectralGrid::fromRange(400, 700, 10)) == PreviewColouring::TrueColour);
  CHECK(previewColouring(SpectralGrid::fromRange(450, 650, 50)) == PreviewColouring::TrueColour);
  CHECK(previewColouring(SpectralGrid::fromList({450, 550, 650})) == PreviewColouring::FalseColour);
  CHECK(previewColouring(SpectralGrid::fromRange(460, 700, 10)) == PreviewColouring::FalseColour);
  CHECK(previewColouring(SpectralGrid::fromRange(400, 640, 10)) == PreviewColouring::FalseColour);
  CHECK(previewColouring(SpectralGrid::fromList({550})) == PreviewColouring::SingleChannel);
}

std::array<int, 3> rgbOf(std::uint32_t packed) {
  return {int(packed >> 16 & 0xFF), int(packed >> 8 & 0xFF), int(packed & 0xFF)};
}

TEST_CASE("Preview: an equal-energy scene is illuminant E in sRGB; sky drawn, nothing met grey", "[colour]") {
  SpectralImage image = uniformImage(SpectralGrid::fromRange(400, 700, 10), 3, 2, 0.02f);
  image.surfaceSeen[4] = 0;  // column 1, row 1: the ray met nothing (L = 0, the mask value)
  std::fill_n(image.radiance.begin() + 4 * static_cast<std::ptrdiff_t>(image.channels()), image.channels(), 0.f);
  image.surfaceSeen[2] = 0;  // column 2, row 0: the sky, as bright as the surfaces here
  const PreviewPicture picture = previewPicture(image);

  // Exposure maps Y to 1, so XYZ = (1, 1, 1): linear sRGB of illuminant E from the derived
  // matrix, (1.2048, 0.9483, 0.9088): red clips to 1.
  const auto m = srgbFromXyzDerived();
  REQUIRE(picture.pixels.size() == 6);
  for (std::size_t p = 0; p < 6; ++p) {
    if (p == 4) {
      CHECK(picture.pixels[p] == kNothingMetColour);
      continue;
    }
    const auto rgb = rgbOf(picture.pixels[p]);
    for (int i = 0; i < 3; ++i) CHECK(rgb[i] == Approx(srgbByte(m[i][0] + m[i][1] + m[i][2])).margin(1));
  }
  CHECK(rgbOf(picture.pixels[0])[0] == 255);
  CHECK(rgbOf(picture.pixels[0])[1] > rgbOf(picture.pixels[0])[2]);  // E is pinker than D65: G above B
  // One grey bar whose top is the ȳ-weighted mean of a flat 0.02 spectrum: 0.02 itself.
  REQUIRE(picture.bars.size() == 1);
  CHECK(picture.bars[0].palette == BarPalette::Grey);
  CHECK(picture.bars[0].hi == Approx(0.02).epsilon(1e-6));
}

TEST_CASE("Preview: false colour from the last, middle and first channels", "[colour]") {
  SpectralImage image = uniformImage(SpectralGrid::fromList({450, 550, 650}), 2, 1, 0);
  image.radiance = {1, 2, 4, 0.5f, 1, 1};  // pixel 0, pixel 1 at 450, 550, 650 nm
  const PreviewPicture picture = previewPicture(image);
  // Each channel scaled by its 99th percentile (nearest rank of two values: the larger).
  CHECK(rgbOf(picture.pixels[0]) == std::array<int, 3>{255, 255, 255});
  CHECK(rgbOf(picture.pixels[1]) == std::array<int, 3>{srgbByte(0.25), srgbByte(0.5), srgbByte(0.5)});
  // A bar per primary, each up to its channel's top: 650 nm 4, 550 nm 2, 450 nm 1.
  REQUIRE(picture.bars.size() == 3);
  CHECK(picture.bars[0].palette == BarPalette::Red);
  CHECK(picture.bars[0].hi == 4);
  CHECK(picture.bars[1].hi == 2);
  CHECK(picture.bars[2].hi == 1);
  CHECK_THAT(picture.bars[0].label, Catch::Contains("650"));
}

TEST_CASE("Preview: a single channel through viridis", "[colour]") {
  SpectralImage image = uniformImage(SpectralGrid::fromList({865}), 2, 1, 0);
  image.radiance = {3, 1.5f};
  const PreviewPicture picture = previewPicture(image);
  // viridis (matplotlib) published stops: t = 1 is #fde725, t = 0.5 is #21918c.
  CHECK(rgbOf(picture.pixels[0]) == std::array<int, 3>{0xfd, 0xe7, 0x25});
  CHECK(rgbOf(picture.pixels[1]) == std::array<int, 3>{0x21, 0x91, 0x8c});
  REQUIRE(picture.bars.size() == 1);
  CHECK(picture.bars[0].hi == 3);
}

TEST_CASE("Preview: the PNG is a figure with the picture magnified, its bars and its text inside", "[colour]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "preview.png").string();
  SpectralImage image = uniformImage(SpectralGrid::fromList({450, 550, 650}), 40, 20, 0);
  for (int row = 0; row < 20; ++row) {
    for (int column = 0; column < 40; ++column) {
      for (std::size_t c = 0; c < 3; ++c) image.at(column, row, c) = float(1 + column + 40 * row) * (c + 1);
    }
  }
  image.geo = GeoReference{500000, 4000000, 0.5, 0.5, "EPSG:32631"};
  image.metadata = {{"rays", {{"model", "orthographic"}, {"view_zenith_deg", 0}, {"view_azimuth_deg", 0}}}};
  writeImagePreviewPng(path, image);
  const ImagePreviewLayout layout = imagePreviewLayout(image);
  const PreviewPicture picture = previewPicture(image);
  const Png png = readPng(path);
  REQUIRE(png.width == layout.figure.width);
  REQUIRE(png.height == layout.figure.height);
  CHECK(layout.magnification == 8);  // 40 px drawn at least 320 px wide
  CHECK(layout.figure.image.width() == 320);
  CHECK(layout.figure.bars.size() == 3);
  const Box all{0, 0, double(png.width), double(png.height)};
  for (const Box& bar : layout.figure.bars) CHECK(all.contains(bar));
  // Every image pixel lands on its own magnified cell: its centre has the picture's colour.
  // (Rows near the bottom-left and top-right corners hold the scale bar and the north arrow.)
  const int m = layout.magnification;
  for (int row = 5; row < 15; ++row) {
    for (int column = 5; column < 35; ++column) {
      const int x = int(layout.figure.image.x0) + column * m + m / 2, y = int(layout.figure.image.y0) + row * m + m / 2;
      CAPTURE(column, row);
      CHECK(png.at(x, y) == rgbOf(picture.pixels[std::size_t(row) * 40 + column]));
      CHECK(png.alpha(x, y) == 255);
    }
  }
}

TEST_CASE("Preview: an unwritable path gives a clear error and leaves no file", "[colour]") {
  const TempDirectory folder;
  const SpectralImage image = uniformImage(SpectralGrid::fromRange(400, 700, 10), 2, 2, 1);
  const std::string path = (folder.write("plain.txt", "x") / "preview.png").string();
  CHECK_THROWS_WITH(writeImagePreviewPng(path, image), Catch::Contains(path));
  std::filesystem::create_directory(folder.path() / "taken");
  CHECK_THROWS_WITH(writeImagePreviewPng((folder.path() / "taken").string(), image), Catch::Contains("taken"));
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder.path()))
    names.insert(entry.path().filename().string());
  CHECK(names == std::set<std::string>{"plain.txt", "taken"});
}
