// The colour scale of the per-facet previews (simulate/facet_preview.h): linear unless the
// values are skewed, then logarithmic; and the colour bar's position of a value. References:
// the rule's own statement worked by hand on small fields (nearest-rank percentiles), and
// the definition of a logarithmic scale, log(v / lo) / log(hi / lo).
#include "simulate/facet_preview.h"

#include <catch2/catch.hpp>

using namespace plenoscene;
using Catch::Detail::Approx;

namespace {

struct Fields {
  FacetTable facets;
  SpectralField field;
  explicit Fields(const std::vector<float>& values)
      : field("E_bkg", "W m-2 nm-1", SpectralGrid::fromList({550}), values.size()) {
    facets.valid.assign(values.size(), 1);
    for (std::size_t f = 0; f < values.size(); ++f) field.values[f] = values[f];
  }
};

}  // namespace

TEST_CASE("Preview scale: linear from 0 when the values are not skewed", "[preview]") {
  const Fields a({1, 2, 3, 4, 5});  // median 3 ≥ 0.1 × 5
  const ColourScale s = colourScaleOf({&a.field}, {0}, a.facets);
  CHECK(s.scale == AxisScale::Linear);
  CHECK(s.lo == 0);
  CHECK(s.hi == 5);
}

TEST_CASE("Preview scale: logarithmic when the median is below a tenth of the largest", "[preview]") {
  // 99 facets at 0.001..0.099 and one at 10: median 0.050 < 1, so logarithmic, from the 1st
  // percentile (rank ⌈0.01 · 100⌉ = 1: 0.001) to 10.
  std::vector<float> values;
  for (int i = 1; i <= 99; ++i) values.push_back(0.001f * float(i));
  values.push_back(10);
  Fields a(values);
  a.facets.valid[50] = 0;  // a degenerate facet is left out
  a.field.values[50] = 1e6f;
  const ColourScale s = colourScaleOf({&a.field}, {0}, a.facets);
  CHECK(s.scale == AxisScale::Log);
  CHECK(s.lo == Approx(0.001));
  CHECK(s.hi == 10);
  const PictureRange own = pictureRangeOf(a.field, 0, a.facets);
  CHECK(own.lo == Approx(0.001));
  CHECK(own.hi == 10);
}

TEST_CASE("Preview scale: the log scale's bottom is at least 1e-4 of the largest; negative values stay linear",
          "[preview]") {
  const Fields tiny({1e-9f, 1e-9f, 2e-9f, 1e-8f, 1});
  const ColourScale s = colourScaleOf({&tiny.field}, {0}, tiny.facets);
  CHECK(s.scale == AxisScale::Log);
  CHECK(s.lo == Approx(1e-4));
  const Fields signedValues({-1, 0.001f, 0.001f, 0.001f, 10});
  const ColourScale t = colourScaleOf({&signedValues.field}, {0}, signedValues.facets);
  CHECK(t.scale == AxisScale::Linear);
  CHECK(t.lo == -1);
}

TEST_CASE("Colour bar: positions on linear and logarithmic bars", "[preview]") {
  const ColourBar linear{0, 4, "x"};
  CHECK(linear.position(1) == Approx(0.25));
  CHECK(linear.position(-1) == 0);
  CHECK(linear.position(9) == 1);
  const ColourBar log{0.01, 10, "x", BarPalette::Viridis, AxisScale::Log};
  CHECK(log.position(0.1) == Approx(1.0 / 3));
  CHECK(log.position(1) == Approx(2.0 / 3));
  CHECK(log.position(0) == 0);  // at or below the bottom: the bottom colour
}
