// TabulatedSpectrum (core/tabulated_spectrum.h): linear interpolation, Gaussian band
// averages over ±3σ, and range errors.
#include "core/error.h"
#include "core/spectral_grid.h"
#include "core/tabulated_spectrum.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;

namespace {

double sigmaFromFwhm(double fwhm) { return fwhm / (2 * std::sqrt(2 * std::log(2.0))); }

// Second central moment of a Gaussian of standard deviation σ truncated to ±kσ:
//   σ_t² = σ² (1 − 2k φ(k) / (2Φ(k) − 1)),  φ(k) = e^{−k²/2}/√(2π), 2Φ(k) − 1 = erf(k/√2)
// (Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions vol. 1, §10.1).
double truncatedVariance(double sigma, double k) {
  const double phi = std::exp(-0.5 * k * k) / std::sqrt(2 * 3.14159265358979323846);
  return sigma * sigma * (1 - 2 * k * phi / std::erf(k / std::sqrt(2.0)));
}

TabulatedSpectrum tabulate(double from, double to, double step, double (*f)(double)) {
  std::vector<double> w, v;
  for (double x = from; x <= to + 1e-9; x += step) {
    w.push_back(x);
    v.push_back(f(x));
  }
  return TabulatedSpectrum("test table", w, v);
}

}  // namespace

TEST_CASE("TabulatedSpectrum interpolates linearly between nodes", "[tabulated_spectrum]") {
  // Reference: linear interpolation by hand between (400, 2) and (500, 4), (500, 4) and (700, 1).
  const TabulatedSpectrum s("s", {400, 500, 700}, {2, 4, 1});
  CHECK(s.at(400) == Approx(2));
  CHECK(s.at(450) == Approx(3));
  CHECK(s.at(500) == Approx(4));
  CHECK(s.at(650) == Approx(4 - 3 * 150.0 / 200));
  CHECK(s.at(700) == Approx(1));
  const std::vector<double> sampled = s.sampledOn(SpectralGrid::fromList({425, 600}));
  REQUIRE(sampled.size() == 2);
  CHECK(sampled[0] == Approx(2.5));
  CHECK(sampled[1] == Approx(2.5));
  // A constant covers every wavelength, bands included.
  const TabulatedSpectrum c = TabulatedSpectrum::constant("c", 0.25);
  CHECK(c.at(10000) == 0.25);
  CHECK(c.sampledOn(SpectralGrid({{550, 100}}))[0] == Approx(0.25).epsilon(1e-14));
}

TEST_CASE("Band average of a linear spectrum is its value at the band centre", "[tabulated_spectrum]") {
  // Reference: the ±3σ-truncated Gaussian is symmetric about its centre c, so its mean is c
  // and the average of p + qλ is p + q c (the table interpolates a line exactly). The
  // library integrates each table segment by 8-point Gauss–Legendre, not exactly for a
  // Gaussian weight; with a segment split off-centre that leaves ~1e-11, so allow 1e-9.
  const TabulatedSpectrum line("line", {300, 1000}, {1.0, 8.0});  // 1 + 0.01 (λ − 300)
  for (const auto& [centre, fwhm] : {std::pair{550.0, 10.0}, std::pair{480.0, 60.0}, std::pair{903.0, 35.0}}) {
    const double average = line.sampledOn(SpectralGrid({{centre, fwhm}}))[0];
    CAPTURE(centre, fwhm);
    CHECK(average == Approx(1 + 0.01 * (centre - 300)).epsilon(1e-9));
  }
  // With interior table nodes the segments are split unevenly; still the same average.
  const TabulatedSpectrum split("split", {300, 512.3, 549, 561.7, 1000}, {1.0, 3.123, 3.49, 3.617, 8.0});
  CHECK(split.sampledOn(SpectralGrid({{550, 40}}))[0] == Approx(3.5).epsilon(1e-9));
}

TEST_CASE("Band average of a + b*lambda^2 follows the truncated-Gaussian second moment", "[tabulated_spectrum]") {
  // Reference: E[λ²] = c² + σ_t² for the Gaussian truncated to ±3σ (truncatedVariance
  // above), so the average is a + b (c² + σ_t²). The table holds the quadratic at nodes Δ
  // apart and interpolates linearly, which overestimates it by b (λ−λi)(λi+1−λ) ∈ [0, bΔ²/4]:
  // the band average lies in [ref, ref + bΔ²/4].
  const double a = 0.2, b = 1e-6, delta = 0.25;
  const TabulatedSpectrum quadratic = tabulate(300, 800, delta, [](double x) { return 0.2 + 1e-6 * x * x; });
  for (const auto& [centre, fwhm] : {std::pair{550.0, 40.0}, std::pair{500.0, 100.0}}) {
    const double sigma = sigmaFromFwhm(fwhm);
    const double reference = a + b * (centre * centre + truncatedVariance(sigma, 3));
    const double average = quadratic.sampledOn(SpectralGrid({{centre, fwhm}}))[0];
    CAPTURE(centre, fwhm, average, reference);
    CHECK(average >= reference - 1e-13);
    CHECK(average <= reference + b * delta * delta / 4 + 1e-13);
    // The truncation matters: the untruncated moment c² + σ² is off by 2.7 % of bσ², far
    // outside the bound above, so this test tells the two apart.
    CHECK(std::abs(average - (a + b * (centre * centre + sigma * sigma))) > 10 * b * delta * delta);
  }
}

TEST_CASE("TabulatedSpectrum range and table errors", "[tabulated_spectrum]") {
  // Reference: the header's contract; messages name the table and the offending wavelength.
  const TabulatedSpectrum s("/atmosphere/E0 in x.json", {400, 700}, {1, 2});
  REQUIRE_THROWS_WITH(s.at(399), Catch::Contains("/atmosphere/E0 in x.json") && Catch::Contains("399"));
  REQUIRE_THROWS_WITH(s.at(700.5), Catch::Contains("outside the table's range 400..700"));
  // FWHM 20 nm: σ = 8.49 nm, ±3σ reaches 384.5 nm for a band at 410 nm.
  REQUIRE_THROWS_WITH(s.sampledOn(SpectralGrid({{410, 20}})), Catch::Contains("band 410 nm"));
  CHECK_NOTHROW(s.sampledOn(SpectralGrid({{430, 20}})));  // 404.5..455.5 nm lies inside
  REQUIRE_THROWS_AS(TabulatedSpectrum("t", {400, 400}, {1, 2}), InputError);
  REQUIRE_THROWS_AS(TabulatedSpectrum("t", {400, 500}, {1}), InputError);
  REQUIRE_THROWS_AS(TabulatedSpectrum("t", {}, {}), InputError);
}
