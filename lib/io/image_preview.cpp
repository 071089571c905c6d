#include "io/image_preview.h"

#include "io/canvas.h"
#include "io/colormap.h"
#include "io/spectral_image_checks.h"
#include "io/srgb.h"
#include "io/tristimulus.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace plenoscene {

namespace {

constexpr double kVisibleCoreStart_nm = 450;
constexpr double kVisibleCoreEnd_nm = 650;
constexpr double kLargestGap_nm = 50;
constexpr double kExposurePercentile = 0.99;

using Rgb8 = std::array<std::uint8_t, 3>;

constexpr int kSmallestPicture_px = 320;  // a smaller image is magnified to at least this
const std::string kRadianceUnit = "W m-2 sr-1 nm-1";

// The 99th percentile of the values (nearest rank: the ⌈0.99·n⌉-th smallest), falling back
// to the largest value, so that an image with few bright pixels is not black; 1 for an
// all-zero image.
double exposureTop(std::vector<double> values) {
  if (values.empty()) return 1;
  const auto rank =
      static_cast<std::ptrdiff_t>(std::ceil(kExposurePercentile * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  const double percentile = values[static_cast<std::size_t>(rank)];
  if (percentile > 0) return percentile;
  const double largest = *std::max_element(values.begin(), values.end());
  return largest > 0 ? largest : 1;
}

// The exposure's top of one quantity over the pixels that saw a surface.
double exposureOver(const SpectralImage& image, const std::function<double(std::size_t pixel)>& quantity) {
  std::vector<double> values;
  for (std::size_t p = 0; p < image.surfaceSeen.size(); ++p) {
    if (image.surfaceSeen[p]) values.push_back(quantity(p));
  }
  return exposureTop(std::move(values));
}

std::uint32_t packed(const Rgb8& rgb) { return (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2]; }

std::string radianceLabel(const std::string& quantity) { return quantity + " (" + unitText(kRadianceUnit) + ")"; }

PreviewPicture trueColour(const SpectralImage& image) {
  std::vector<double> wavelengths;
  for (const SpectralChannel& channel : image.grid.channels()) wavelengths.push_back(channel.centre_nm);
  const TristimulusWeights weights(wavelengths);
  std::vector<Xyz> xyz(image.surfaceSeen.size());
  for (std::size_t p = 0; p < xyz.size(); ++p) xyz[p] = weights(image.radiance.data() + p * image.channels());
  // Y of a radiance spectrum is in W m-2 sr-1; divided by ∫ȳ dλ it is the ȳ-weighted mean
  // spectral radiance, which the bar shows in the image's own unit.
  const double yBar = weights(std::vector<double>(wavelengths.size(), 1.0))[1];
  const double top = exposureOver(image, [&xyz](std::size_t p) { return xyz[p][1]; });
  PreviewPicture picture;
  for (const Xyz& v : xyz) {
    const LinearRgb linear = linearSrgbFromXyz({v[0] / top, v[1] / top, v[2] / top});
    picture.pixels.push_back(packed({srgbByte(linear[0]), srgbByte(linear[1]), srgbByte(linear[2])}));
  }
  picture.bars.push_back({0, top / yBar, radianceLabel("ȳ-weighted L"), BarPalette::Grey});
  picture.colouring = fmt::format(
      "true colour: CIE 1931 XYZ → sRGB; white at Y of the 99th percentile of the "
      "surface pixels (a grey spectrum reads on the bar)");
  return picture;
}

PreviewPicture falseColour(const SpectralImage& image) {
  const std::size_t n = image.channels();
  const std::array<std::size_t, 3> source = {n - 1, (n - 1) / 2, 0};
  const std::array<BarPalette, 3> palettes = {BarPalette::Red, BarPalette::Green, BarPalette::Blue};
  const std::array<const char*, 3> names = {"R", "G", "B"};
  std::vector<Rgb8> rgb(image.surfaceSeen.size());
  PreviewPicture picture;
  for (int k = 0; k < 3; ++k) {
    const auto value = [&image, channel = source[k]](std::size_t p) {
      return static_cast<double>(image.radiance[p * image.channels() + channel]);
    };
    const double top = exposureOver(image, value);
    for (std::size_t p = 0; p < rgb.size(); ++p) rgb[p][k] = srgbByte(value(p) / top);
    picture.bars.push_back(
        {0, top, radianceLabel(fmt::format("{}: L {}", names[k], image.grid.label(source[k]))), palettes[k]});
  }
  for (const Rgb8& c : rgb) picture.pixels.push_back(packed(c));
  picture.colouring =
      fmt::format("false colour: R, G, B = {}, {}, {}, each to its 99th percentile", image.grid.label(source[0]),
                  image.grid.label(source[1]), image.grid.label(source[2]));
  return picture;
}

PreviewPicture singleChannel(const SpectralImage& image) {
  const auto value = [&image](std::size_t p) { return static_cast<double>(image.radiance[p]); };
  const double top = exposureOver(image, value);
  PreviewPicture picture;
  for (std::size_t p = 0; p < image.surfaceSeen.size(); ++p) picture.pixels.push_back(packed(viridis(value(p) / top)));
  picture.bars.push_back({0, top, radianceLabel("L " + image.grid.label(0))});
  picture.colouring = "viridis to the 99th percentile of the surface pixels";
  return picture;
}

int magnificationOf(const SpectralImage& image) {
  const int longest = std::max(1, std::max(image.width, image.height));
  return std::max(1, (kSmallestPicture_px + longest - 1) / longest);
}

// "At-sensor radiance (formula 14): orthographic camera, view zenith 30°, azimuth 200°",
// from what the image's metadata says of its rays.
std::string titleOf(const SpectralImage& image) {
  std::string title = "At-sensor radiance (formula 14)";
  const nlohmann::json& m = image.metadata;
  if (!m.is_object() || !m.contains("rays") || !m["rays"].is_object()) return title;
  const nlohmann::json& rays = m["rays"];
  if (rays.contains("model") && rays["model"].is_string()) title += ": " + rays["model"].get<std::string>() + " camera";
  if (rays.contains("view_zenith_deg") && rays.contains("view_azimuth_deg")) {
    title += fmt::format(", view zenith {:.4g}°, azimuth {:.4g}°", rays["view_zenith_deg"].get<double>(),
                         rays["view_azimuth_deg"].get<double>());
  }
  const auto point = [&](const char* key) {
    const nlohmann::json& p = rays[key];
    return fmt::format("({:.4g}, {:.4g}, {:.4g}) m", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  if (rays.contains("position_local_m")) title += ", at " + point("position_local_m");
  if (rays.contains("look_at_local_m")) title += " toward " + point("look_at_local_m");
  return title;
}

bool metNothingSomewhere(const SpectralImage& image) {
  const std::size_t C = image.channels();
  for (std::size_t p = 0; p < image.surfaceSeen.size(); ++p) {
    const float* L = &image.radiance[p * C];
    if (!image.surfaceSeen[p] && std::all_of(L, L + C, [](float v) { return v == 0; })) return true;
  }
  return false;
}

RasterFigure figureOf(const SpectralImage& image, const PreviewPicture& picture, int magnification) {
  std::vector<std::string> subtitles{
      fmt::format("{} × {} pixels{}", image.width, image.height,
                  magnification > 1 ? fmt::format(", each drawn {0} × {0}", magnification) : std::string()),
      picture.colouring};
  if (metNothingSomewhere(image)) subtitles.back() += "; grey: the ray met neither surface nor sky";
  return {titleOf(image), subtitles, image.width * magnification, image.height * magnification, picture.bars};
}

}  // namespace

PreviewColouring previewColouring(const SpectralGrid& grid) {
  if (grid.size() == 1) return PreviewColouring::SingleChannel;
  if (grid[0].centre_nm > kVisibleCoreStart_nm || grid[grid.size() - 1].centre_nm < kVisibleCoreEnd_nm) {
    return PreviewColouring::FalseColour;
  }
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const double a = grid[i].centre_nm, b = grid[i + 1].centre_nm;
    if (b > kVisibleCoreStart_nm && a < kVisibleCoreEnd_nm && b - a > kLargestGap_nm) {
      return PreviewColouring::FalseColour;
    }
  }
  return PreviewColouring::TrueColour;
}

PreviewPicture previewPicture(const SpectralImage& image) {
  PreviewPicture picture;
  switch (previewColouring(image.grid)) {
    case PreviewColouring::TrueColour: picture = trueColour(image); break;
    case PreviewColouring::FalseColour: picture = falseColour(image); break;
    case PreviewColouring::SingleChannel: picture = singleChannel(image); break;
  }
  const std::size_t C = image.channels();
  for (std::size_t p = 0; p < picture.pixels.size(); ++p) {
    const float* L = &image.radiance[p * C];
    if (!image.surfaceSeen[p] && std::all_of(L, L + C, [](float v) { return v == 0; })) {
      picture.pixels[p] = kNothingMetColour;
    }
  }
  return picture;
}

ImagePreviewLayout imagePreviewLayout(const SpectralImage& image) {
  checkSpectralImage(image, "image preview");
  const int magnification = magnificationOf(image);
  return {layoutRasterFigure(figureOf(image, previewPicture(image), magnification)), magnification};
}

void writeImagePreviewPng(const std::string& path, const SpectralImage& image) {
  checkSpectralImage(image, path);
  const PreviewPicture picture = previewPicture(image);
  const int m = magnificationOf(image);
  const RasterFigure figure = figureOf(image, picture, m);
  const RasterLayout layout = layoutRasterFigure(figure);
  std::vector<std::uint32_t> magnified(std::size_t(figure.imageWidth) * figure.imageHeight);
  for (int y = 0; y < figure.imageHeight; ++y) {
    for (int x = 0; x < figure.imageWidth; ++x) {
      magnified[std::size_t(y) * figure.imageWidth + x] = picture.pixels[std::size_t(y / m) * image.width + x / m];
    }
  }
  Canvas canvas(layout.width, layout.height);
  canvas.pixels(int(layout.image.x0), int(layout.image.y0), figure.imageWidth, figure.imageHeight, magnified.data());
  drawRasterFrame(canvas, figure, layout);
  if (image.geo && image.geo->pixelWidth_m > 0) {
    drawScaleBar(canvas, layout.image, image.geo->pixelWidth_m / m);
    drawNorthArrow(canvas, layout.image);
  }
  canvas.writePng(path);
}

}  // namespace plenoscene
