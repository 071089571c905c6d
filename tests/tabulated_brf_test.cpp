// The tabulated BRF (reflectance/tabulated_brf.h): CSV reading, trilinear interpolation,
// azimuth symmetry and wrap, grid edges, and the coverage errors.
#include "core/error.h"
#include "core/spectral_grid.h"
#include "core/units.h"
#include "reflectance/brf_table.h"
#include "reflectance/rpv.h"
#include "reflectance/tabulated_brf.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

using namespace plenoscene;
using Catch::Matchers::Contains;

namespace {

// A multilinear function of (θi, θv, φ, λ): trilinear interpolation reproduces it exactly
// between nodes (reference: the interpolant of a multilinear function is itself).
double linearBrf(double i, double v, double a, double w) {
  return 0.1 + 0.001 * i + 0.002 * v + 0.0002 * a + 0.0001 * (w - 500);
}

std::string writeTable(const std::string& name, const std::vector<double>& zi, const std::vector<double>& zv,
                       const std::vector<double>& az, const std::vector<double>& wl,
                       const std::function<double(double, double, double, double)>& f) {
  const auto path = std::filesystem::temp_directory_path() / ("plenoscene_tabulated_" + name + ".csv");
  std::ofstream out(path);
  out << "# test table\nincidence_zenith_deg, view_zenith_deg, relative_azimuth_deg, wavelength_nm, brf\n";
  for (double i : zi)
    for (double v : zv)
      for (double a : az)
        for (double w : wl) out << i << "," << v << "," << a << "," << w << "," << f(i, v, a, w) << "\n";
  return path.string();
}

double at(const TabulatedBrf& m, double zi, double zo, double phi, std::size_t c = 0) {
  const auto [in, out] = directionsFromAngles(radiansFromDegrees(zi), radiansFromDegrees(zo), radiansFromDegrees(phi));
  return m.brf(in, out, c);
}

}  // namespace

TEST_CASE("Tabulated BRF interpolates trilinearly and samples wavelengths like a spectrum", "[tabulated_brf]") {
  const std::string path = writeTable("wrap", {0, 30, 60, 90}, {0, 45, 90}, {0, 90, 180, 270}, {500, 600}, linearBrf);
  const auto m = TabulatedBrf::fromCsv(path, SpectralGrid::fromList({550, 600}), false);
  REQUIRE(m->channels() == 2);
  // Between nodes: the multilinear function itself.
  CHECK(at(*m, 17, 33, 120, 0) == Approx(linearBrf(17, 33, 120, 550)).epsilon(1e-9));
  CHECK(at(*m, 17, 33, 120, 1) == Approx(linearBrf(17, 33, 120, 600)).epsilon(1e-9));
  // At grid edges: nodes exactly (θ = 0, φ = 0 and 180°), and the wrap 270° → 360° (= 0°):
  // halfway, the mean of the 270° and 0° values.
  CHECK(at(*m, 0, 0, 0) == Approx(linearBrf(0, 0, 0, 550)).epsilon(1e-9));
  CHECK(at(*m, 60, 45, 180) == Approx(linearBrf(60, 45, 180, 550)).epsilon(1e-9));
  CHECK(at(*m, 30, 45, 315) == Approx(0.5 * (linearBrf(30, 45, 270, 550) + linearBrf(30, 45, 0, 550))).epsilon(1e-9));
  CHECK(at(*m, 30, 45, 359.9999) == Approx(at(*m, 30, 45, 0.0001)).epsilon(1e-5));
  // At 90° the grazing floor holds the zenith at acos(0.01) = 89.427°: linear in between.
  const double floorDeg = degreesFromRadians(std::acos(kGrazingCosine));
  CHECK(at(*m, 30, 90, 90) == Approx(linearBrf(30, floorDeg, 90, 550)).epsilon(1e-9));
  CHECK(at(*m, 30, 89.9, 90) == at(*m, 30, 90, 90));
  CHECK(std::isfinite(at(*m, 90, 90, 0)));
}

TEST_CASE("Tabulated BRF to 180 degrees is mirror-symmetric about the principal plane", "[tabulated_brf]") {
  const auto f = [](double i, double v, double a, double) { return 0.2 + 0.001 * i + 0.001 * v + 0.0005 * a; };
  const std::string path = writeTable("mirror", {0, 45, 90}, {0, 45, 90}, {0, 60, 120, 180}, {550}, f);
  const auto m = TabulatedBrf::fromCsv(path, SpectralGrid::fromList({450, 550}), false);  // one λ: every λ
  CHECK(at(*m, 20, 30, 300) == Approx(f(20, 30, 60, 0)).epsilon(1e-9));                   // 300° ≡ 60°
  CHECK(at(*m, 20, 30, 200) == Approx(f(20, 30, 160, 0)).epsilon(1e-9));
  CHECK(at(*m, 20, 30, 100, 0) == at(*m, 20, 30, 100, 1));
}

TEST_CASE("Tabulated BRF errors name the file and what is missing", "[tabulated_brf]") {
  const auto f = [](double, double, double, double) { return 0.1; };
  const SpectralGrid grid = SpectralGrid::fromList({550});
  // Does not cover the hemisphere: zeniths stop at 60°.
  const std::string partial = writeTable("partial", {0, 30, 60}, {0, 30, 60}, {0, 180}, {550}, f);
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv(partial, grid, false),
                      Contains(partial) && Contains("covers incidence zenith 0..60") && Contains("clamp"));
  // ... unless the edge values are held on purpose.
  const auto clamped = TabulatedBrf::fromCsv(partial, grid, true);
  CHECK(at(*clamped, 80, 85, 0) == Approx(0.1));
  // Azimuths that neither reach 180° nor go around.
  const std::string noForward = writeTable("noforward", {0, 90}, {0, 90}, {0, 90}, {550}, f);
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv(noForward, grid, false), Contains("180"));
  // Wavelength outside the table.
  const std::string narrow = writeTable("narrow", {0, 90}, {0, 90}, {0, 180}, {500, 600}, f);
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv(narrow, SpectralGrid::fromList({650}), false), Contains("500..600"));
  // A missing combination.
  {
    std::ofstream out(narrow, std::ios::app);
    out << "45,0,0,500,0.1\n";
  }
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv(narrow, grid, false), Contains("exactly once"));
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv("/nonexistent/table.csv", grid, false), Contains("cannot open"));
}

TEST_CASE("Tabulated BRF rows are read by the CSV reader: file, line and column in every message",
          "[tabulated_brf][csv]") {
  const SpectralGrid grid = SpectralGrid::fromList({550});
  const auto path = (std::filesystem::temp_directory_path() / "plenoscene_tabulated_bad.csv").string();
  const auto fails = [&](const std::string& rows) {
    std::ofstream(path) << "# test\r\nincidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf\r\n"
                        << rows;
    try {
      TabulatedBrf::fromCsv(path, grid, true);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(fails("0,0,0,550,0.1\r\n0,0,180,550,nan\r\n"),
             Contains(path + ":4: column 5 (brf)") && Contains("finite") && Contains("nan"));
  CHECK_THAT(fails("0,0,0,550\r\n"), Contains(path + ":3") && Contains("no value for brf"));
  CHECK_THAT(fails("0,0,0,550,0.1,2\r\n"), Contains(path + ":3") && Contains("got 6"));
  CHECK_THAT(fails("0,95,0,550,0.1\r\n"), Contains(path + ":3") && Contains("[0, 90]"));
  CHECK_THAT(fails("0,0,0,550,-0.1\r\n"), Contains(path + ":3") && Contains("non-negative"));
  CHECK_THAT(fails(""), Contains(path) && Contains("data rows"));
  std::ofstream(path) << "\n\nincidence_zenith_deg,view_zenith_deg,azimuth_deg,wavelength_nm,brf\n0,0,0,550,0.1\n";
  REQUIRE_THROWS_WITH(TabulatedBrf::fromCsv(path, grid, true),
                      Contains(path + ":3") && Contains("expected the header row") && Contains("azimuth_deg,"));
  std::filesystem::remove(path);
}

TEST_CASE("Tabulated BRF reads back what `plenoscene brf` writes, with no option set", "[tabulated_brf]") {
  // Reference: the RPV model the table was written from (Rahman, Pinty & Verstraete 1993,
  // grass, two channels); at the table's nodes the interpolant is the written value (6 digits).
  // Not at 90°: both models raise a zenith to the grazing limit (directional_model.cpp), where
  // the table interpolates between its 84° and 90° rows.
  const Rpv model({{0.183, 0.780, -0.1, 0.183}, {0.25, 0.7, -0.05, 0.25}});
  const SpectralGrid grid = SpectralGrid::fromList({550, 650});
  BrfTableAngles angles;
  angles.viewStep_deg = 7;  // does not divide 90: the table still ends at 90°
  const auto path = std::filesystem::temp_directory_path() / "plenoscene_brf_round_trip.csv";
  std::ofstream(path) << brfTableText(model, grid, angles, "rpv");
  const auto table = TabulatedBrf::fromCsv(path.string(), grid, false);
  CHECK(table->axes().view_deg.back() == 90);
  for (const double zi : {0.0, 30.0, 75.0}) {
    for (const double zo : {0.0, 14.0, 63.0, 84.0}) {
      for (const double phi : {0.0, 45.0, 180.0, 300.0}) {
        for (std::size_t c = 0; c < 2; ++c) {
          CAPTURE(zi, zo, phi, c);
          CHECK(at(*table, zi, zo, phi, c) == Approx(brfAt(model, zi, zo, phi, c)).epsilon(1e-5));
        }
      }
    }
  }
  std::filesystem::remove(path);
}
