#include "simulate/facet_preview.h"

#include "core/units.h"
#include "io/colormap.h"
#include "io/png_writer.h"

#include <cairo.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace plenoscene {

PreviewCamera PreviewCamera::side() {
  const double elevation = radiansFromDegrees(30.0);
  return {"side", "side view (from the South, 30° up)", Vec3d(0, -std::cos(elevation), std::sin(elevation))};
}

PreviewCamera PreviewCamera::along(double zenith_rad, double azimuth_rad, std::string name) {
  return {std::move(name),
          fmt::format("seen from zenith {:g}°, azimuth {:g}°", degreesFromRadians(zenith_rad),
                      degreesFromRadians(azimuth_rad)),
          directionFromAngles(zenith_rad, azimuth_rad)};
}

FacetImage castFacetImage(const Scene& scene, const RayTracer& tracer, const PreviewCamera& camera, int longSide_px) {
  Vec3d lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (std::size_t f = 0; f < scene.facets.size(); ++f) {
    if (!scene.facets.valid[f]) continue;
    for (std::uint32_t v : scene.mesh.triangles[f]) {
      const Vec3f& p = scene.mesh.vertices_m[v];
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], double(p[a]));
        hi[a] = std::max(hi[a], double(p[a]));
      }
    }
  }
  FacetImage image;
  image.camera = camera;
  if (lo.x > hi.x) {  // nothing valid to draw
    image.width = image.height = longSide_px;
    image.facetOfPixel.assign(std::size_t(longSide_px) * longSide_px, -1);
    return image;
  }
  const Vec3d forward = -camera.towardViewer.normalized();
  // Image x along forward × Up (East for a camera looking North), or East looking straight down.
  const Vec3d across = forward % Vec3d(0, 0, 1);
  const Vec3d right = across.length2() > 1e-12 ? across.normalized() : Vec3d(1, 0, 0);
  const Vec3d up = right % forward;
  // Extent of the bounding box across the image plane.
  double uMin = INFINITY, uMax = -INFINITY, vMin = INFINITY, vMax = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3d p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    uMin = std::min(uMin, p ^ right);
    uMax = std::max(uMax, p ^ right);
    vMin = std::min(vMin, p ^ up);
    vMax = std::max(vMax, p ^ up);
  }
  const double margin = 0.03 * std::max(uMax - uMin, vMax - vMin);
  uMin -= margin, uMax += margin, vMin -= margin, vMax += margin;
  const double pixel = std::max(uMax - uMin, vMax - vMin) / longSide_px;
  image.width = std::max(1, static_cast<int>(std::ceil((uMax - uMin) / pixel)));
  image.height = std::max(1, static_cast<int>(std::ceil((vMax - vMin) / pixel)));
  image.facetOfPixel.assign(std::size_t(image.width) * image.height, -1);
  const Vec3d centre = (lo + hi) * 0.5;
  const double back = (hi - lo).length() + 1.0;
  const Vec3f direction(float(forward.x), float(forward.y), float(forward.z));
  tbb::parallel_for(0, image.height, [&](int row) {
    for (int column = 0; column < image.width; ++column) {
      const double u = uMin + (column + 0.5) * pixel, v = vMax - (row + 0.5) * pixel;
      const Vec3d onPlane = centre + right * (u - (centre ^ right)) + up * (v - (centre ^ up));
      const Vec3d origin = onPlane - forward * back;
      const RayTracer::Hit hit = tracer.firstHit(Vec3f(float(origin.x), float(origin.y), float(origin.z)),
                                                 direction, std::numeric_limits<float>::infinity());
      image.facetOfPixel[std::size_t(row) * image.width + column] = hit.facet;
    }
  });
  return image;
}

ColourScale colourScaleOf(const SpectralField& field, const std::vector<std::size_t>& channels,
                          const FacetTable& facets) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t f = 0; f < field.facetCount; ++f) {
    if (!facets.valid[f]) continue;
    for (std::size_t c : channels) {
      lo = std::min(lo, double(field.at(f, c)));
      hi = std::max(hi, double(field.at(f, c)));
    }
  }
  if (!(lo <= hi)) return {0, 1};
  if (lo >= 0) lo = 0;
  if (hi <= lo) hi = lo + 1;
  return {lo, hi};
}

namespace {

constexpr int kTitleHeight = 44;
constexpr int kBarWidth = 120;

void drawText(cairo_t* cr, double x, double y, const std::string& text, double size) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

void drawColourBar(cairo_t* cr, int x, int top, int height, const ColourScale& scale, const std::string& unit) {
  for (int y = 0; y < height; ++y) {
    const auto rgb = viridis(1.0 - double(y) / (height - 1));
    cairo_set_source_rgb(cr, rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
    cairo_rectangle(cr, x, top + y, 18, 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (int tick = 0; tick <= 4; ++tick) {
    const double value = scale.hi - (scale.hi - scale.lo) * tick / 4.0;
    const double y = top + (height - 1) * tick / 4.0;
    cairo_rectangle(cr, x + 18, y - 0.5, 5, 1);
    cairo_fill(cr);
    drawText(cr, x + 26, y + 4, fmt::format("{:.4g}", value), 11);
  }
  drawText(cr, x - 2, top + height + 16, unit, 11);
}

}  // namespace

void writeFacetPreview(const std::string& path, const FacetImage& image, const SpectralField& field,
                       std::size_t channel, const ColourScale& scale, const std::string& title) {
  const int width = image.width + kBarWidth, height = image.height + kTitleHeight + 24;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int row = 0; row < image.height; ++row) {
    auto* pixels = reinterpret_cast<std::uint32_t*>(data + std::size_t(row + kTitleHeight) * stride);
    for (int column = 0; column < image.width; ++column) {
      const std::int64_t f = image.facetOfPixel[std::size_t(row) * image.width + column];
      if (f < 0) continue;
      const auto rgb = viridis((field.at(std::size_t(f), channel) - scale.lo) / (scale.hi - scale.lo));
      pixels[column] = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
    }
  }
  cairo_surface_mark_dirty(surface);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  drawText(cr, 10, 20, title, 15);
  drawText(cr, 10, 38, fmt::format("range {:.4g} .. {:.4g} {}", scale.lo, scale.hi, field.unit), 12);
  drawColourBar(cr, image.width + 12, kTitleHeight + 4, std::max(2, image.height - 8), scale, field.unit);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  try {
    writePngRgb24(path, width, height, cairo_image_surface_get_data(surface), cairo_image_surface_get_stride(surface));
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

}  // namespace plenoscene
