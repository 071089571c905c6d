// A PNG preview of an at-sensor image, for eyes, not for numbers (docs/image-formats.md):
// - true colour when the wavelengths cover the visible (see previewColouring): the spectrum
//   → CIE 1931 XYZ (io/tristimulus.h) → linear sRGB, exposed so that the 99th percentile
//   of Y over the pixels that saw a surface maps to 1, clipped per channel, sRGB-encoded;
// - otherwise false colour: red, green, blue from the last, the middle ((n − 1)/2, rounded
//   down) and the first channel, each scaled so its 99th percentile maps to 1, sRGB-encoded;
//   a single channel through viridis (io/colormap.h), its 99th percentile at the top.
// Only pixels that saw a surface set the exposure. A pixel that saw the sky is drawn with the
// sky's radiance at that exposure; one whose ray met nothing (the mask value L = 0) is grey.
// The PNG is a figure (io/plot.h): the picture, magnified by a whole factor when small,
// under a title (the quantity, the camera) and a line saying how the colours were made, with
// the colour bars that read it in W m⁻² sr⁻¹ nm⁻¹ (one per channel shown, or Y for true
// colour), and for a north-up grid on the ground a scale bar and a north arrow.
#pragma once

#include "core/spectral_grid.h"
#include "io/plot.h"
#include "io/spectral_image.h"

#include <array>
#include <cstdint>
#include <string>

namespace plenoscene {

enum class PreviewColouring { TrueColour, FalseColour, SingleChannel };

// True colour when the channel centres reach 450 nm and 650 nm and no two neighbouring
// centres around that range are more than 50 nm apart (a 10 nm grid over 400–700 nm is
// true colour; bands at 450, 550, 650 nm are false colour). Beyond the first and the last
// channel the spectrum is taken as constant, so what matters is the 450–650 nm core,
// where ȳ holds 98 % of its integral.
PreviewColouring previewColouring(const SpectralGrid& grid);

// The picture's pixels and what reads them.
struct PreviewPicture {
  std::vector<std::uint32_t> pixels;  // 0xRRGGBB per image pixel, row-major from the top-left
  std::vector<ColourBar> bars;
  std::string colouring;  // how the colours were made, one line
};
constexpr std::uint32_t kNothingMetColour = 0xC8C8C8;  // a ray that met neither surface nor sky

PreviewPicture previewPicture(const SpectralImage& image);

// The whole figure's layout, and the picture's magnification (each image pixel is drawn as
// magnification × magnification figure pixels), for checks.
struct ImagePreviewLayout {
  RasterLayout figure;
  int magnification = 1;
};

ImagePreviewLayout imagePreviewLayout(const SpectralImage& image);

void writeImagePreviewPng(const std::string& path, const SpectralImage& image);

}  // namespace plenoscene
