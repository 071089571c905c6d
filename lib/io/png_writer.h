// PNG files through libpng, written atomically. Pictures are drawn with cairo and encoded
// here with fast zlib settings: previews are many and mostly flat colours.
#pragma once

#include <cstdint>
#include <string>

namespace plenoscene {

// `pixels`: rows of 32-bit 0x00RRGGBB words (cairo's RGB24 layout), `stride` bytes apart.
void writePngRgb24(const std::string& path, int width, int height, const unsigned char* pixels, int stride);

// `rgba`: width × height pixels of 4 bytes (R, G, B, alpha; alpha 0 transparent), row 0 at the top.
void writePngRgba(const std::string& path, int width, int height, const std::uint8_t* rgba);

}  // namespace plenoscene
