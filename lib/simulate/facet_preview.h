// False-colour pictures of a per-facet quantity (the paper's Figs 3–4): an orthographic
// view of the scene, cast with Embree, coloured with viridis, under its title and value
// range, with a colour bar labelled with the quantity and its unit, a scale bar, and a
// north arrow on the top view (io/plot.h, a raster figure).
#pragma once

#include "core/spectral_field.h"
#include "io/plot.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plenoscene {

// An orthographic view of the scene from a direction.
struct PreviewCamera {
  std::string name;    // in file names, e.g. "top"
  std::string title;   // in pictures, e.g. "top view"
  Vec3d towardViewer;  // unit world direction from the scene toward the camera

  static PreviewCamera top() { return {"top", "top view", Vec3d(0, 0, 1)}; }            // North up
  static PreviewCamera side();                                                          // from the South, 30° up
  static PreviewCamera along(double zenith_rad, double azimuth_rad, std::string name);  // titled with its angles
};

// Which facet each pixel sees; computed once per view and shared by every picture.
struct FacetImage {
  PreviewCamera camera;
  int width = 0;
  int height = 0;
  std::vector<std::int64_t> facetOfPixel;  // row-major from the top-left; -1: background
  double metresPerPixel = 0;               // the pixel pitch in the image plane (orthographic)
};

FacetImage castFacetImage(const Scene& scene, const RayTracer& tracer, const PreviewCamera& camera, int longSide_px);

// The colour scale of one quantity's pictures, shared by every wavelength and view shown.
// Linear from min to max over the valid facets (from 0 when no value is negative), unless
// the values are non-negative and so skewed that a linear scale would draw most facets in its
// darkest tenth: when the median of the positive values is below a tenth of the largest,
// the scale is logarithmic, from the 1st percentile of the positive values (at least
// 10⁻⁴ of the largest) to the largest; smaller values take the bottom colour.
struct ColourScale {
  double lo = 0;
  double hi = 1;
  AxisScale scale = AxisScale::Linear;
};

ColourScale colourScaleOf(const std::vector<const SpectralField*>& fields, const std::vector<std::size_t>& channels,
                          const FacetTable& facets);

// What one picture shows: its field's own range at its channel, against the shared scale.
struct PictureRange {
  double lo = 0;
  double hi = 0;
};
PictureRange pictureRangeOf(const SpectralField& field, std::size_t channel, const FacetTable& facets);

// A picture's scale as its subtitle states it: the shared one, what shares it (e.g.
// "450nm, 550nm, 650nm"), and the picture's own range.
struct PictureScale {
  ColourScale shared;
  std::string sharedBy;
  PictureRange own;
};

void writeFacetPreview(const std::string& path, const FacetImage& image, const SpectralField& field,
                       std::size_t channel, const PictureScale& scale, const std::string& title);

}  // namespace plenoscene
