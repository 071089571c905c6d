// SpectralGrid (core/spectral_grid.h): channels from lists and ranges, labels, errors.
#include "core/error.h"
#include "core/spectral_grid.h"

#include <catch2/catch.hpp>

using namespace plenoscene;

TEST_CASE("SpectralGrid: a range includes both ends when the step divides it", "[spectral_grid]") {
  // Reference: (stop − start)/step + 1 channels, start + i·step; 0.1 nm steps are not
  // exact in binary, and the last channel must still be there.
  const SpectralGrid g = SpectralGrid::fromRange(400, 700, 10);
  REQUIRE(g.size() == 31);
  CHECK(g[0].centre_nm == 400);
  CHECK(g[30].centre_nm == 700);
  CHECK(g[7].fwhm_nm == 0);
  const SpectralGrid fine = SpectralGrid::fromRange(500, 501, 0.1);
  REQUIRE(fine.size() == 11);
  CHECK(fine[10].centre_nm == Approx(501));
  CHECK(SpectralGrid::fromRange(550, 550, 5).size() == 1);
  CHECK(SpectralGrid::fromRange(400, 405, 2).size() == 3);  // 400, 402, 404
}

TEST_CASE("SpectralGrid: labels and invalid grids", "[spectral_grid]") {
  // Reference: the header ("550nm", or "550.5nm" when the centre is not whole).
  const SpectralGrid g = SpectralGrid::fromList({450, 550.5});
  CHECK(g.label(0) == "450nm");
  CHECK(g.label(1) == "550.5nm");
  REQUIRE_THROWS_WITH(SpectralGrid::fromList({550, 450}), Catch::Contains("increase"));
  REQUIRE_THROWS_AS(SpectralGrid::fromList({}), InputError);
  REQUIRE_THROWS_AS(SpectralGrid::fromList({-5}), InputError);
  REQUIRE_THROWS_AS(SpectralGrid({{550, -1}}), InputError);
  REQUIRE_THROWS_AS(SpectralGrid::fromRange(700, 400, 10), InputError);
  REQUIRE_THROWS_AS(SpectralGrid::fromRange(400, 700, 0), InputError);
}
