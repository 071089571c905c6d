// Sensor bands (scene/sensor_bands.h, scene/band_wavelengths.h, simulate/band_fields.h): the
// response file's errors, the band weights against closed forms, the chosen wavelengths
// against a fine numerical integral, and a run's band fields against the band integral of
// the direct beam at 0.25 nm.
#include "atmosphere/atmosphere_reader.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "scene/band_wavelengths.h"
#include "scene/sensor_bands.h"
#include "scene_fixtures.h"
#include "simulate/pipeline.h"
#include "simulate/run_state.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <fstream>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

namespace {

// A triangular response from a to b, peak 1 at the middle, one row per nanometre.
std::string triangle(const std::string& name, double a, double b) {
  std::string rows;
  for (double w = a; w <= b + 1e-9; w += 1) {
    rows += fmt::format("{},{},{}\n", name, w, 1 - std::abs(w - 0.5 * (a + b)) / (0.5 * (b - a)));
  }
  return rows;
}

}  // namespace

TEST_CASE("sensor bands: the response file's errors name the file and line", "[bands]") {
  const std::string header = "band,wavelength_nm,response\n";
  CHECK_THROWS_WITH(parseSensorBands("name,wavelength_nm,response\nB1,500,1\n", "srf.csv"),
                    Contains("srf.csv:1: expected the header band,wavelength_nm,response"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,1\nB1,499,1\n", "srf.csv"),
                    Contains("srf.csv:3: band \"B1\": wavelength_nm 499 does not increase"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,1\nB1,501,-0.1\n", "srf.csv"),
                    Contains("srf.csv:3: response -0.1 is negative"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,1\nB1,501,x\n", "srf.csv"),
                    Contains("srf.csv:3: column 3 (response): expected a number, got \"x\""));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,1\nB2,600,1\nB1,501,1\n", "srf.csv"),
                    Contains("srf.csv:4: band \"B1\" continues after other bands"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,0\nB1,501,0\n", "srf.csv"),
                    Contains("srf.csv:2: band \"B1\" has no response above 0"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,-5,1\n", "srf.csv"), Contains("srf.csv:2: wavelength_nm -5"));
  CHECK_THROWS_WITH(readSensorBands("/nonexistent/srf.csv"), Contains("/nonexistent/srf.csv"));
  CHECK_THROWS_WITH(parseSensorBands(header + "B1,500,1\n", "srf.csv"),
                    Contains("srf.csv:2: band \"B1\" has no response above 0 over an interval"));
  CHECK_THROWS_WITH(parseSensorBands(header, "srf.csv"), Contains("srf.csv: no band"));
  CHECK_THROWS_WITH(parseSensorBands(header + "\"B 1\",500,1\n", "srf.csv"),
                    Contains("srf.csv:2: column 1 (band): \"B 1\": expected a name of letters"));
  CHECK_THROWS_WITH(parseSensorBands(header + "550nm,500,1\n", "srf.csv"), Contains("not a wavelength label"));
  CHECK_NOTHROW(parseSensorBands(header + "B8A,855,1\nB8A,875,1\nnm-band_2,900,1\nnm-band_2,910,0\n", "srf.csv"));
}

TEST_CASE("sensor bands: the weights integrate linear spectra exactly", "[bands]") {
  // Reference: for a triangle on [520, 560] the response-weighted mean of X = a + bλ is
  // a + b·540 (its centroid); a constant comes back unchanged (the weights sum to 1).
  const SensorBands bands = parseSensorBands("band,wavelength_nm,response\n" + triangle("T", 520, 560) +
                                                 "Z,600,0\nZ,610,0.5\nZ,620,1\nZ,630,0\n",
                                             "srf.csv");
  const SensorBand& t = bands.bands[0];
  CHECK(t.lowest_nm() == 520);  // rows of 0 at the ends bound the support
  CHECK(t.highest_nm() == 560);
  CHECK(t.centroid_nm() == Approx(540).epsilon(1e-12));
  CHECK(bands.bands[1].lowest_nm() == 600);
  CHECK(bands.bands[1].centroid_nm() == Approx((600 + 620 + 630) / 3.0).epsilon(1e-12));  // a triangle's centroid
  const SpectralGrid grid = SpectralGrid::fromList({500, 523, 537.5, 561, 590, 640});
  const auto w = bandWeights(bands, grid);
  for (const auto& band : w) {
    double sum = 0, moment = 0;
    for (std::size_t c = 0; c < grid.size(); ++c) sum += band[c], moment += band[c] * grid[c].centre_nm;
    CHECK(sum == Approx(1).epsilon(1e-12));
    CHECK(moment / sum == Approx(&band == &w[0] ? 540.0 : (600 + 620 + 630) / 3.0).epsilon(1e-12));
  }
  // Closed form: a triangle 450–550–650 nm on the wavelengths 450, 550, 650 nm has the
  // weights ∫ hat × triangle / ∫ triangle = 1/6, 2/3, 1/6.
  const auto closed =
      bandWeights(parseSensorBands("band,wavelength_nm,response\nT,450,0\nT,550,1\nT,650,0\n", "t.csv"),
                  SpectralGrid::fromList({450, 550, 650}));
  CHECK(closed[0][0] == Approx(1.0 / 6).epsilon(1e-12));
  CHECK(closed[0][1] == Approx(2.0 / 3).epsilon(1e-12));
  CHECK(closed[0][2] == Approx(1.0 / 6).epsilon(1e-12));
  CHECK_THROWS_WITH(bandWeights(bands, SpectralGrid::fromList({530, 700})),
                    Contains("srf.csv:2: band \"T\" responds from 520 to 560 nm, outside the simulated wavelengths "
                             "530..700 nm"));
  CHECK_THROWS_WITH(bandWeights(bands, SpectralGrid({{550, 20, {}}, {650, 0, {}}})),
                    Contains("integrate monochromatic channels"));
}

TEST_CASE("sensor bands: the chosen wavelengths integrate an absorption line to the tolerance", "[bands]") {
  // Reference: the band integral of S(λ) = 1 − 0.9 exp(−((λ − 531.3)/1.5)²) over a
  // triangular response, by the trapezoidal rule at 0.001 nm. The chosen wavelengths
  // resolve the line where the 1 nm reference does, within the tolerance of that reference.
  const SensorBands bands = parseSensorBands("band,wavelength_nm,response\n" + triangle("T", 500, 560), "srf.csv");
  const auto S = [](double l) { return 1 - 0.9 * std::exp(-std::pow((l - 531.3) / 1.5, 2)); };
  const ReferenceSpectra spectra = [&](const SpectralGrid& grid) {
    std::vector<double> s;
    for (const SpectralChannel& c : grid.channels()) s.push_back(S(c.centre_nm));
    return std::vector<std::vector<double>>{s};
  };
  double num = 0, den = 0;
  for (double l = 500; l < 560; l += 0.001) {
    const double r0 = 1 - std::abs(l - 530) / 30, r1 = 1 - std::abs(l + 0.001 - 530) / 30;
    num += 0.0005 * (S(l) * r0 + S(l + 0.001) * r1), den += 0.0005 * (r0 + r1);
  }
  const double exact = num / den;
  for (const double tolerance : {1e-2, 1e-3}) {
    const SpectralGrid grid = wavelengthsForBands(bands, spectra, tolerance).grid;
    const BandIntegrationError error = bandIntegrationError(bands, grid, spectra);
    const double onGrid = [&] {
      const auto w = bandWeights(bands, grid).front();
      double x = 0;
      for (std::size_t c = 0; c < grid.size(); ++c) x += w[c] * S(grid[c].centre_nm);
      return x;
    }();
    CAPTURE(tolerance, grid.size(), error.perBand[0], onGrid, exact);
    CHECK(error.perBand[0] <= tolerance);
    CHECK(grid.size() < 61);  // fewer than the reference's every nanometre
    CHECK(std::abs(onGrid - exact) / exact <= tolerance + 2e-4);
  }
}

TEST_CASE("sensor bands: the choice of wavelengths ends for rows between whole nanometres", "[bands]") {
  // Reference: the definition; with rows every 0.5 nm and a tolerance no grid but the
  // reference reaches, the choice ends at the band's every reference wavelength (its rows),
  // where the error is 0.
  std::string rows = "band,wavelength_nm,response\n";
  for (double w = 500.25; w <= 520.25; w += 0.5) rows += fmt::format("H,{},{}\n", w, 1 - std::abs(w - 510.25) / 10);
  const SensorBands bands = parseSensorBands(rows, "half.csv");
  const ReferenceSpectra spectra = [](const SpectralGrid& grid) {
    std::vector<double> s;
    for (const SpectralChannel& c : grid.channels()) s.push_back(std::cos(c.centre_nm));  // structure at 1 nm
    return std::vector<std::vector<double>>{s};
  };
  const SpectralGrid grid = wavelengthsForBands(bands, spectra, 1e-9).grid;
  CHECK(grid.size() == bandIntegrationError(bands, grid, spectra).reference.size());
  CHECK(bandIntegrationError(bands, grid, spectra).perBand[0] <= 1e-12);
  CHECK(grid[0].centre_nm == 500.25);
}

TEST_CASE("sensor bands: a run's band fields are the band integrals of its spectral fields", "[bands]") {
  // Reference: E_dir of open flat ground is E0 τd cos θs at every wavelength; its band
  // integral over a band across the 760 nm oxygen band, by the trapezoidal rule on the
  // atmosphere sampled every 0.25 nm, against the run's E_dir band field (wavelengths chosen
  // for the tolerance 1e-3), and L_o against ρ/π E_in for the Lambertian ground.
  TempDirectory dir;
  {
    std::ofstream srf(dir.path() / "srf.csv");
    srf << "band,wavelength_nm,response\n" << triangle("O2A", 745, 775) << triangle("GREEN", 540, 580);
  }
  json d = baseScene();
  d.erase("wavelengths");
  d["sensor_bands"] = {{"file", "srf.csv"}, {"tolerance", 1e-3}};
  d["atmosphere"] = {{"model", "clear_sky"}};
  d["sun"] = {{"zenith_deg", 30}, {"azimuth_deg", 0}};
  d["materials"] = {{"grey", {{"reflectance", 0.3}}}};
  d["geometry"] = json::array({rectangle(10, 10, 8)});
  d["output"]["view_directions_deg"] = json::array({json::array({0, 0})});
  const Scene scene = sceneFromJson(d, (dir.path() / "scene.json").string(), dir.path().string());
  REQUIRE(scene.sensorBands);
  const SensorBandSettings& bands = *scene.sensorBands;
  CHECK(bands.wavelengthsChosen);
  CHECK(bands.channels.label(0) == "GREEN");  // sorted by centroid
  CHECK(bands.channels.label(1) == "O2A");
  RunState run(scene, false);
  Pipeline::standard().run(run, {Product::BandFields});
  const SpectralField* E_dir = nullptr;
  const SpectralField* L_o = nullptr;
  for (const SpectralField& f : run.bandFields) {
    if (f.name == "E_dir") E_dir = &f;
    if (f.name == "L_o") L_o = &f;
  }
  REQUIRE(E_dir);
  REQUIRE(L_o);
  for (std::size_t b = 0; b < 2; ++b) {
    const SensorBand& band = bands.bands.bands[b];
    const SpectralGrid fine = SpectralGrid::fromRange(band.lowest_nm(), band.highest_nm(), 0.25);
    const auto atmosphere = readAtmosphere(JsonReader(d["atmosphere"], "test.json", "/atmosphere"), fine, scene.sun);
    const std::vector<double> tau = atmosphere->directTransmittance(scene.sun.zenith_rad);
    double num = 0, den = 0;
    for (std::size_t c = 0; c + 1 < fine.size(); ++c) {
      const auto r = [&](std::size_t k) {
        const double l = fine[k].centre_nm, mid = 0.5 * (band.lowest_nm() + band.highest_nm());
        return 1 - std::abs(l - mid) / (0.5 * (band.highest_nm() - band.lowest_nm()));
      };
      const auto e = [&](std::size_t k) {
        return atmosphere->extraterrestrialIrradiance()[k] * tau[k] * std::cos(scene.sun.zenith_rad);
      };
      num += 0.125 * (e(c) * r(c) + e(c + 1) * r(c + 1)), den += 0.125 * (r(c) + r(c + 1));
    }
    CAPTURE(band.name, scene.grid.size(), bands.largestError[b]);
    CHECK(bands.largestError[b] <= 1e-3);
    for (std::size_t f = 0; f < scene.facets.size(); ++f) {
      CHECK(E_dir->at(f, b) == Approx(num / den).epsilon(2e-3));
      double E_in = 0;  // the band integral of E_in, by the weights
      for (std::size_t c = 0; c < scene.grid.size(); ++c) E_in += bands.weights[b][c] * run.E_in.at(f, c);
      CHECK(L_o->at(f, b) == Approx(0.3 / kPi * E_in).epsilon(1e-5));
    }
  }
  // The band names in the files' names.
  CHECK(run.bandFields.front().grid.label(0) == "GREEN");
  // Bad input: a band outside the given wavelengths names the key, the file and the band.
  d["wavelengths"] = {{"list_nm", {500, 600, 700}}};
  CHECK_THROWS_WITH(sceneFromJson(d, (dir.path() / "scene.json").string(), dir.path().string()),
                    Contains("/sensor_bands") && Contains("band \"O2A\" responds from 745 to 775 nm, outside"));
}
