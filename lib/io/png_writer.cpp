#include "io/png_writer.h"

#include "io/atomic_file.h"

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <vector>

namespace plenoscene {

namespace {

// One PNG of 8-bit samples; `rowOf(y, row)` fills row y (width × samples bytes).
void writePng(const std::string& path, int width, int height, int colourType, int samples,
              const std::function<void(int, unsigned char*)>& rowOf) {
  AtomicFile file(path);
  FILE* out = std::fopen(file.temporaryPath().c_str(), "wb");
  if (!out) throw writeFailure(file.temporaryPath());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(out);
    throw std::runtime_error("libpng failed to write " + path);
  }
  png_init_io(png, out);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, colourType,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<unsigned char> row(static_cast<std::size_t>(width) * samples);
  for (int y = 0; y < height; ++y) {
    rowOf(y, row.data());
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(out) != 0) throw writeFailure(file.temporaryPath());
  file.commit();
}

}  // namespace

void writePngRgb24(const std::string& path, int width, int height, const unsigned char* pixels, int stride) {
  writePng(path, width, height, PNG_COLOR_TYPE_RGB, 3, [&](int y, unsigned char* row) {
    const unsigned char* source = pixels + static_cast<std::size_t>(y) * stride;
    for (int x = 0; x < width; ++x) {
      std::uint32_t word;
      std::memcpy(&word, source + 4 * x, 4);
      row[3 * x] = static_cast<unsigned char>(word >> 16);
      row[3 * x + 1] = static_cast<unsigned char>(word >> 8);
      row[3 * x + 2] = static_cast<unsigned char>(word);
    }
  });
}

void writePngRgba(const std::string& path, int width, int height, const std::uint8_t* rgba) {
  writePng(path, width, height, PNG_COLOR_TYPE_RGB_ALPHA, 4, [&](int y, unsigned char* row) {
    std::memcpy(row, rgba + 4 * static_cast<std::size_t>(y) * width, 4 * static_cast<std::size_t>(width));
  });
}

}  // namespace plenoscene
