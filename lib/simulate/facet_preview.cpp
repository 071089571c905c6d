#include "simulate/facet_preview.h"

#include "core/units.h"
#include "io/colormap.h"
#include "io/plot.h"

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
  image.metresPerPixel = pixel;
  image.facetOfPixel.assign(std::size_t(image.width) * image.height, -1);
  const Vec3d centre = (lo + hi) * 0.5;
  const double back = (hi - lo).length() + 1.0;
  const Vec3f direction(float(forward.x), float(forward.y), float(forward.z));
  tbb::parallel_for(0, image.height, [&](int row) {
    for (int column = 0; column < image.width; ++column) {
      const double u = uMin + (column + 0.5) * pixel, v = vMax - (row + 0.5) * pixel;
      const Vec3d onPlane = centre + right * (u - (centre ^ right)) + up * (v - (centre ^ up));
      const Vec3d origin = onPlane - forward * back;
      const RayTracer::Hit hit = tracer.firstHit(Vec3f(float(origin.x), float(origin.y), float(origin.z)), direction,
                                                 std::numeric_limits<float>::infinity());
      image.facetOfPixel[std::size_t(row) * image.width + column] = hit.facet;
    }
  });
  return image;
}

namespace {

constexpr double kSkewedMedian = 0.1;  // median of the positive values below this share of the largest: log
constexpr double kLogFloorPercentile = 0.01;
constexpr double kLogFloorShare = 1e-4;  // of the largest: the log scale's lowest bottom

// The value of rank ⌈q·n⌉ (nearest rank) of `values`, reordered.
double percentileOf(std::vector<double>& values, double q) {
  const auto rank = static_cast<std::ptrdiff_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  const auto at = values.begin() + std::clamp<std::ptrdiff_t>(rank, 0, std::ptrdiff_t(values.size()) - 1);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace

ColourScale colourScaleOf(const std::vector<const SpectralField*>& fields, const std::vector<std::size_t>& channels,
                          const FacetTable& facets) {
  double lo = INFINITY, hi = -INFINITY;
  std::vector<double> positive;
  for (const SpectralField* field : fields) {
    for (std::size_t f = 0; f < field->facetCount; ++f) {
      if (!facets.valid[f]) continue;
      for (std::size_t c : channels) {
        const double v = field->at(f, c);
        lo = std::min(lo, v), hi = std::max(hi, v);
        if (v > 0) positive.push_back(v);
      }
    }
  }
  if (!(lo <= hi)) return {0, 1};
  if (lo >= 0) lo = 0;
  if (hi <= lo) return {lo, lo + 1};
  if (lo < 0 || positive.empty() || percentileOf(positive, 0.5) >= kSkewedMedian * hi) return {lo, hi};
  const double floor = std::max(percentileOf(positive, kLogFloorPercentile), kLogFloorShare * hi);
  return {floor, hi, AxisScale::Log};
}

PictureRange pictureRangeOf(const SpectralField& field, std::size_t channel, const FacetTable& facets) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t f = 0; f < field.facetCount; ++f) {
    if (!facets.valid[f]) continue;
    lo = std::min(lo, double(field.at(f, channel)));
    hi = std::max(hi, double(field.at(f, channel)));
  }
  return lo <= hi ? PictureRange{lo, hi} : PictureRange{};
}

namespace {

// The box of the pixels that show a facet, placed where the picture is drawn.
Box drawnBox(const FacetImage& image, const Box& picture) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (image.facetOfPixel[std::size_t(row) * image.width + column] < 0) continue;
      x0 = std::min(x0, column), x1 = std::max(x1, column);
      y0 = std::min(y0, row), y1 = std::max(y1, row);
    }
  }
  if (x1 < 0) return {picture.x0, picture.y0, picture.x0, picture.y0};
  return {picture.x0 + x0, picture.y0 + y0, picture.x0 + x1 + 1, picture.y0 + y1 + 1};
}

}  // namespace

void writeFacetPreview(const std::string& path, const FacetImage& image, const SpectralField& field,
                       std::size_t channel, const PictureScale& picture, const std::string& title) {
  const std::string unit = unitText(field.unit);
  const ColourScale& scale = picture.shared;
  const PictureRange& own = picture.own;
  const ColourBar bar{scale.lo, scale.hi, fmt::format("{} ({})", field.name, unit), BarPalette::Viridis, scale.scale};
  const RasterFigure figure{title,
                            {fmt::format("colour scale {} {:.4g} to {:.4g}{}{}, shared by {}",
                                         scale.scale == AxisScale::Log ? "logarithmic" : "linear", scale.lo, scale.hi,
                                         kNoBreakSpace, unit, picture.sharedBy),
                             fmt::format("this picture's facets: {:.4g} to {:.4g}{}{}", own.lo, own.hi, kNoBreakSpace,
                                         unit)},
                            image.width,
                            image.height,
                            {bar}};
  const RasterLayout layout = layoutRasterFigure(figure);
  constexpr std::uint32_t kBackground = 0xFF000000u;  // left white
  std::vector<std::uint32_t> pixels(image.facetOfPixel.size(), kBackground);
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    const std::int64_t f = image.facetOfPixel[p];
    if (f < 0) continue;
    const auto rgb = viridis(bar.position(field.at(std::size_t(f), channel)));
    pixels[p] = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
  }
  Canvas canvas(layout.width, layout.height);
  canvas.pixels(int(layout.image.x0), int(layout.image.y0), image.width, image.height, pixels.data(), kBackground);
  drawRasterFrame(canvas, figure, layout);
  const Box drawn = drawnBox(image, layout.image);
  if (image.metresPerPixel > 0 && drawn.x1 > drawn.x0) drawScaleBar(canvas, drawn, image.metresPerPixel);
  if (image.camera.name == PreviewCamera::top().name && drawn.x1 > drawn.x0) drawNorthArrow(canvas, drawn);
  canvas.writePng(path);
}

}  // namespace plenoscene
