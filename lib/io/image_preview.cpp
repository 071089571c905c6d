#include "io/image_preview.h"

#include "io/colormap.h"
#include "io/png_writer.h"
#include "io/spectral_image_checks.h"
#include "io/srgb.h"
#include "io/tristimulus.h"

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

// 1 / (the 99th percentile of the values, nearest-rank: the ⌈0.99·n⌉-th smallest), falling
// back to the largest value, so that an image with few bright pixels is not black; 1 for an
// all-zero image.
double exposureScale(std::vector<double> values) {
  if (values.empty()) return 1;
  const auto rank =
      static_cast<std::ptrdiff_t>(std::ceil(kExposurePercentile * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  const double percentile = values[static_cast<std::size_t>(rank)];
  if (percentile > 0) return 1 / percentile;
  const double largest = *std::max_element(values.begin(), values.end());
  return largest > 0 ? 1 / largest : 1;
}

// The exposure of one quantity over the pixels that saw a surface.
double exposureOver(const SpectralImage& image, const std::function<double(std::size_t pixel)>& quantity) {
  std::vector<double> values;
  for (std::size_t p = 0; p < image.surfaceSeen.size(); ++p) {
    if (image.surfaceSeen[p]) values.push_back(quantity(p));
  }
  return exposureScale(std::move(values));
}

std::vector<Rgb8> trueColour(const SpectralImage& image) {
  std::vector<double> wavelengths;
  for (const SpectralChannel& channel : image.grid.channels()) wavelengths.push_back(channel.centre_nm);
  const TristimulusWeights weights(wavelengths);
  std::vector<Xyz> xyz(image.surfaceSeen.size());
  for (std::size_t p = 0; p < xyz.size(); ++p) xyz[p] = weights(image.radiance.data() + p * image.channels());
  const double scale = exposureOver(image, [&xyz](std::size_t p) { return xyz[p][1]; });
  std::vector<Rgb8> rgb(xyz.size());
  for (std::size_t p = 0; p < xyz.size(); ++p) {
    const LinearRgb linear = linearSrgbFromXyz({scale * xyz[p][0], scale * xyz[p][1], scale * xyz[p][2]});
    rgb[p] = {srgbByte(linear[0]), srgbByte(linear[1]), srgbByte(linear[2])};
  }
  return rgb;
}

std::vector<Rgb8> falseColour(const SpectralImage& image) {
  const std::size_t n = image.channels();
  const std::array<std::size_t, 3> source = {n - 1, (n - 1) / 2, 0};
  std::vector<Rgb8> rgb(image.surfaceSeen.size());
  for (int k = 0; k < 3; ++k) {
    const auto value = [&image, channel = source[k]](std::size_t p) {
      return static_cast<double>(image.radiance[p * image.channels() + channel]);
    };
    const double scale = exposureOver(image, value);
    for (std::size_t p = 0; p < rgb.size(); ++p) rgb[p][k] = srgbByte(scale * value(p));
  }
  return rgb;
}

std::vector<Rgb8> singleChannel(const SpectralImage& image) {
  const auto value = [&image](std::size_t p) { return static_cast<double>(image.radiance[p]); };
  const double scale = exposureOver(image, value);
  std::vector<Rgb8> rgb(image.surfaceSeen.size());
  for (std::size_t p = 0; p < rgb.size(); ++p) rgb[p] = viridis(scale * value(p));
  return rgb;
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

void writeImagePreviewPng(const std::string& path, const SpectralImage& image) {
  checkSpectralImage(image, path);
  std::vector<Rgb8> rgb;
  switch (previewColouring(image.grid)) {
    case PreviewColouring::TrueColour: rgb = trueColour(image); break;
    case PreviewColouring::FalseColour: rgb = falseColour(image); break;
    case PreviewColouring::SingleChannel: rgb = singleChannel(image); break;
  }
  std::vector<std::uint8_t> rgba(4 * rgb.size());
  const std::size_t C = image.channels();
  for (std::size_t p = 0; p < rgb.size(); ++p) {
    const float* L = &image.radiance[p * C];
    const bool nothing = !image.surfaceSeen[p] && std::all_of(L, L + C, [](float v) { return v == 0; });
    std::copy(rgb[p].begin(), rgb[p].end(), &rgba[4 * p]);
    rgba[4 * p + 3] = nothing ? 0 : 255;
  }
  writePngRgba(path, image.width, image.height, rgba.data());
}

}  // namespace plenoscene
