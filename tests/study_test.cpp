// The accuracy study (lib/study): its converged references against closed forms, its
// outputs (a CSV per table, plots, study.md naming every sweep), the observed orders of
// the rules against their known ones, and its small parts (tables, fitted orders,
// probe choice). One quick study of a small scene serves the cases.
#include "core/error.h"
#include "core/units.h"
#include "io/csv_table.h"
#include "scene_fixtures.h"
#include "study/observed_order.h"
#include "study/study.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

const double kRadius = 2, kCentreZ = 12;  // the sphere of METHOD.md §4, over a coarse ground

json studyScene() {
  json document = baseScene();
  document["geometry"] = json::array({rectangle(10, 10, 2 * 21 * 21), sphere(kRadius, 2400, {0, 0, kCentreZ})});
  return document;
}

struct Study {
  TempDirectory folder;
  StudyResult result;
  Scene scene;
};

// Run once, kept (with its folder) until the test program exits.
const Study& quickStudy() {
  static Study study;
  static const bool ran = [] {
    const auto path = study.folder.write("scene.json", studyScene().dump());
    StudyOptions options;
    options.quick = true;
    options.showProgress = false;
    study.result = runStudy(path.string(), (study.folder.path() / "out").string(), options);
    study.scene = makeScene(studyScene());
    return true;
  }();
  (void)ran;
  return study;
}

std::size_t probeIndex(const StudyResult& r, const std::string& key) {
  for (std::size_t i = 0; i < r.probes.size(); ++i) {
    if (r.probes[i].key == key) return i;
  }
  FAIL("no probe " << key);
  return 0;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Ls at the study's channel: the grid's middle, 650 nm of {450, 650}.
double Ls() { return linear(AtmosphereValues{}.Ls_400, AtmosphereValues{}.Ls_700, 650); }

}  // namespace

TEST_CASE("Study: probes are chosen from the geometry, or named in the scene", "[study]") {
  // Reference: the geometry itself — the ground's corner is farthest from the sphere's
  // footprint centre (0, 0); the ground centre lies below it; the sphere's pole fans face
  // straight down and up (normal z = ∓cos(3.46°), half a band of 26).
  const Scene scene = makeScene(studyScene());
  const std::vector<Probe> probes = chooseProbes(scene);
  REQUIRE(probes.size() == 4);
  const auto centroid = [&](std::size_t i) { return scene.facets.centroid_m[probes[i].facet]; };
  CHECK(std::abs(centroid(0).x) > 4.5);
  CHECK(std::abs(centroid(0).y) > 4.5);
  CHECK(std::hypot(centroid(1).x, centroid(1).y) < 10.0 / 21);
  CHECK(scene.facets.normal[probes[2].facet].z == Approx(-std::cos(radiansFromDegrees(90.0 / 26))).epsilon(1e-4));
  CHECK(scene.facets.normal[probes[3].facet].z == Approx(std::cos(radiansFromDegrees(90.0 / 26))).epsilon(1e-4));

  json named = studyScene();
  named["study"] = {{"probes", {{"below_occluder_m", {2.0, 1.0, 0.0}}}}};
  const std::vector<Probe> chosen = chooseProbes(makeScene(named));
  const Vec3f c = makeScene(named).facets.centroid_m[chosen[1].facet];
  CHECK(std::hypot(c.x - 2.0, c.y - 1.0) < 10.0 / 21);
  CHECK(chosen[1].chosenBy.find("scene") == 0);

  json bad = studyScene();
  bad["study"] = {{"probes", {{"below_occluder", {2.0, 1.0, 0.0}}}}};
  CHECK_THROWS_AS(makeScene(bad), InputError);
  // A flat open ground has only the open-ground probe.
  json flat = baseScene();
  flat["geometry"] = json::array({rectangle(4, 4, 32)});
  CHECK(chooseProbes(makeScene(flat)).size() == 1);
}

TEST_CASE("Study: the sky sweep's converged references agree with the analytic ones", "[study]") {
  const Study& s = quickStudy();
  const SkyQuadratureSweep& sky = s.result.sky;
  // Open facet, V = 1, isotropic sky: π Ls (formula 5), to float rounding.
  CHECK(std::abs(sky.openReference / (kPi * Ls()) - 1) < 2e-7);
  // Below the sphere: π Ls (1 − F), F = (R/d)² cos α (Howell: element to a sphere above its
  // plane). The inscribed polyhedral sphere hides less: E is larger by < 2.3e-4
  // (adaptive_sky_irradiance_test.cpp); plus the spread of the two references.
  const std::size_t i = probeIndex(s.result, "below_occluder");
  const Vec3f c = s.scene.facets.centroid_m[s.result.probes[i].facet];
  const double d = std::sqrt(c.x * c.x + c.y * c.y + (kCentreZ - c.z) * (kCentreZ - c.z));
  const double expected = kPi * Ls() * (1 - (kRadius / d) * (kRadius / d) * ((kCentreZ - c.z) / d));
  const double spread = std::abs(sky.referenceCheck[i] / sky.reference[i] - 1);
  CAPTURE(sky.reference[i], sky.referenceCheck[i], expected);
  CHECK(spread < 2e-4);
  CHECK(sky.reference[i] / expected - 1 > -spread - 2e-5);
  CHECK(sky.reference[i] / expected - 1 < 2.3e-4 + spread);
}

TEST_CASE("Study: the open facet's error falls with samples at each rule's known order", "[study]") {
  // References: with V = 1 and an isotropic sky the azimuth rule is exact and the zenith
  // rule integrates cos θ sin θ: the midpoint rule's error is h/sin h − 1 ≈ h²/6 and the
  // trapezoid's ≈ −h²/3 (Euler–Maclaurin), order 2 in the zenith step h = 90°/n_θ (trapezoid:
  // 90°/(n_θ − 1)); Gauss with n_θ ≥ 6 nodes, the Fibonacci lattice (equal weights π/N) and
  // the adaptive rule (the Gauss rule where nothing is hidden) are exact to float rounding.
  const SkyQuadratureSweep& sky = quickStudy().result.sky;
  for (const char* rule : {"rectangle", "trapezoid"}) {
    const int offset = std::string(rule) == "trapezoid" ? 1 : 0;
    const SkySweepRow* previous = nullptr;
    int orders = 0;
    for (const SkySweepRow& r : sky.rows) {
      if (r.series != rule || r.zenithNodes - offset < 2) continue;
      if (previous) {
        const double order = std::log(std::abs(previous->open.error / r.open.error)) /
                             std::log(double(r.zenithNodes - offset) / (previous->zenithNodes - offset));
        CAPTURE(rule, previous->zenithNodes, r.zenithNodes, previous->open.error, r.open.error);
        CHECK(order > 1.8);
        CHECK(order < 2.2);
        ++orders;
      }
      previous = &r;
    }
    CHECK(orders >= 3);
  }
  for (const SkySweepRow& r : sky.rows) {
    CAPTURE(r.series, r.layout, r.open.error);
    if (r.series == "gauss" && r.zenithNodes >= 6) CHECK(std::abs(r.open.error) < 1e-6);
    if (r.series == "fibonacci" || r.series.rfind("adaptive", 0) == 0) {
      if (r.zenithNodes >= 6 || r.series == "fibonacci") CHECK(std::abs(r.open.error) < 1e-6);
    }
  }
}

TEST_CASE("Study: CSV files, plots and study.md are written and hold every sweep", "[study]") {
  const Study& s = quickStudy();
  const std::filesystem::path out = s.folder.path() / "out";
  for (const char* csv : {"sky_quadrature.csv", "sky_quadrature_references.csv", "sky_quadrature_orders.csv",
                          "background_estimator.csv", "bounces.csv", "sky_via_background.csv",
                          "sky_via_background_materials.csv", "lobes.csv", "voxel_size.csv", "tolerance.csv",
                          "sheets.csv"}) {
    CAPTURE(csv);
    const CsvText table = readCsvText((out / csv).string());  // quoted text cells read back whole
    CHECK(table.rows.size() >= 2);
    for (const std::vector<std::string>& row : table.rows) {
      CHECK(row.size() == table.header.size());
      for (const std::string& field : row) {
        for (const char* bad : {"nan", "-nan", "inf", "-inf"}) CHECK(field != bad);
      }
    }
  }
  const std::string md = read(out / "study.md");
  for (const std::string& title :
       {s.result.sky.section().title, s.result.tolerance.section().title, s.result.background.section().title,
        s.result.bounces.section().title, s.result.skyViaBackground.section().title, s.result.lobes.section().title,
        s.result.voxelSize.section().title, s.result.sheets.section().title}) {
    CHECK(md.find("## " + title) != std::string::npos);
  }
  std::size_t plots = 0;
  for (const std::string& file : s.result.files) {
    if (file.size() < 4 || file.substr(file.size() - 4) != ".png") continue;
    ++plots;
    CAPTURE(file);
    CHECK(md.find("(" + file + ")") != std::string::npos);
    CHECK(read(out / file).substr(0, 8) == "\x89PNG\r\n\x1a\n");
  }
  CHECK(plots >= 10);
  CHECK_FALSE(std::filesystem::exists(out / ".study-scratch"));
  // The background reference is the exact pair sum here; bounces and the K sweep run.
  CHECK(s.result.background.referenceMethod == "exact pair sum");
  CHECK(s.result.background.rows.size() == 4);
  CHECK(s.result.bounces.rows.size() >= 2);
}

TEST_CASE("Study: --sweeps runs only the sweeps it names", "[study]") {
  // Reference: the names themselves — the voxel-size sweep alone writes its CSV and its
  // section, and no file or section of the other sweeps.
  TempDirectory folder;
  const auto path = folder.write("scene.json", studyScene().dump());
  StudyOptions options;
  options.quick = true;
  options.showProgress = false;
  options.sweeps = {"voxel_size"};
  const StudyResult result = runStudy(path.string(), (folder.path() / "out").string(), options);
  const std::filesystem::path out = folder.path() / "out";
  CHECK(std::filesystem::exists(out / "voxel_size.csv"));
  for (const char* csv : {"sky_quadrature.csv", "tolerance.csv", "background_estimator.csv", "lobes.csv"}) {
    CAPTURE(csv);
    CHECK_FALSE(std::filesystem::exists(out / csv));
  }
  const std::string md = read(out / "study.md");
  CHECK(md.find("## " + result.voxelSize.section().title) != std::string::npos);
  CHECK(md.find("## Sky quadrature") == std::string::npos);
  CHECK(md.find("--sweeps voxel_size") != std::string::npos);
}

TEST_CASE("Study: error control's estimates hold against a finer run, and beat Gauss 180", "[study]") {
  // Reference: error control at a fifth of the finest tolerance, two levels deeper, in the
  // same run; each facet's true error against it. The criterion of honesty: the true error
  // is at most the estimate on 90 % of the facets, and the estimated RMS is at most 3x the
  // true RMS. The finer tolerance must buy a smaller true error, below the sky's share, and
  // less than Gauss 180's at a fraction of it.
  const ToleranceSweep& sweep = quickStudy().result.tolerance;
  std::vector<ToleranceSweepRow> controlled;
  const ToleranceSweepRow* gauss180 = nullptr;
  for (const ToleranceSweepRow& r : sweep.rows) {
    if (r.series == "error control") controlled.push_back(r);
    if (r.series == "gauss" && r.setting == "180 directions") gauss180 = &r;
  }
  REQUIRE(controlled.size() == 2);
  REQUIRE(gauss180 != nullptr);
  for (const ToleranceSweepRow& r : controlled) {
    CAPTURE(r.setting, r.honestShare, r.estimatedRms, r.trueRms, r.skyShare);
    CHECK(r.honestShare >= 0.9);
    CHECK(r.estimatedRms <= 3 * r.trueRms);
    CHECK(r.trueRms <= r.skyShare);
  }
  CHECK(controlled[1].tolerance < controlled[0].tolerance);
  CHECK(controlled[1].trueRms < controlled[0].trueRms);
  CHECK(gauss180->trueRms > 5 * controlled[1].trueRms);
}

TEST_CASE("Study: gathering converges to the exact pair sum, and bounces to their limit", "[study]") {
  // References: the exact pair sum of the same run (gathering's error falls as 1/√K: four
  // times K at least halves it, allowing for one seed's luck by a factor 1.5), and the
  // bounces run to convergence (each bounce multiplies what is missing by at most
  // q = max Σ w·albedo/π < 1: the largest missing share must fall).
  const Study& s = quickStudy();
  const auto& rows = s.result.background.rows;
  for (std::size_t k = 2; k < rows.size(); ++k) {
    CAPTURE(rows[k - 1].raysPerFacet, rows[k].raysPerFacet, rows[k - 1].scene.rms, rows[k].scene.rms);
    CHECK(rows[k].scene.rms < rows[k - 1].scene.rms / 2 * 1.5);
  }
  const auto& bounces = s.result.bounces.rows;
  REQUIRE(bounces.size() >= 2);
  CHECK(bounces[1].largestMissing < bounces[0].largestMissing);
  for (std::size_t b = 1; b < bounces.size(); ++b) CHECK(bounces[b].largestMissing <= bounces[b - 1].largestMissing);
}

TEST_CASE("Study: the sheet sweep answers like the mesh, with fewer sheets at a looser tolerance", "[study]") {
  // Reference: formula (13) on the mesh along each pixel's ray (study/pixel_agreement.h).
  const Study& s = quickStudy();
  const auto& rows = s.result.sheets.rows;
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].tolerance < rows[1].tolerance);
  CHECK(rows[0].sheets > rows[1].sheets);
  CHECK(rows[0].surfaceBytes > rows[1].surfaceBytes);
  for (const SheetRow& r : rows) {
    CAPTURE(r.tolerance, r.nadir.within1, r.oblique.within1, r.nadir.p99, r.oblique.p99);
    CHECK(r.sheetsPerVoxel >= 0.5);  // each voxel holds a sheet, or its neighbour's facets' centroids
    CHECK(r.nadir.within5 >= 0.99);
    CHECK(r.oblique.within5 >= 0.99);
  }
  // At the default tolerance (2e-3), every pixel of both views within 1 % but the few where a
  // ray grazes an edge.
  CHECK(rows[0].nadir.within1 >= 0.995);
  CHECK(rows[0].oblique.within1 >= 0.995);
}

TEST_CASE("Study table: CSV quotes what needs quoting, markdown escapes bars, no value may be NaN", "[study]") {
  // Reference: RFC 4180 (fields with commas, quotes or line breaks are quoted, quotes doubled).
  StudyTable t({"name", "value"});
  t.addRow({StudyTable::text("a, \"b\""), StudyTable::number(0.5, "{:.2f}")});
  t.addRow({StudyTable::text("x|y"), StudyTable::number(1e-20)});
  CHECK(t.csv() == "name,value\n\"a, \"\"b\"\"\",0.5\nx|y,1e-20\n");
  CHECK(t.markdown() == "| name | value |\n|---|---|\n| a, \"b\" | 0.50 |\n| x\\|y | 1e-20 |\n");
  CHECK_THROWS_AS(StudyTable::number(std::nan("")), NumericalError);
  CHECK_THROWS(t.addRow({StudyTable::text("one cell")}));
}

TEST_CASE("Observed order: the least-squares slope of a power law", "[study]") {
  // Reference: error = 3·cost^-1.5 exactly gives p = 1.5; zero errors are left out.
  std::vector<std::pair<double, double>> points;
  for (double cost : {10.0, 40.0, 160.0, 640.0}) points.emplace_back(cost, -3 * std::pow(cost, -1.5));
  points.emplace_back(1000.0, 0.0);
  REQUIRE(observedOrder(points).has_value());
  CHECK(*observedOrder(points) == Approx(1.5).epsilon(1e-12));
  CHECK_FALSE(observedOrder({{10.0, 1.0}}).has_value());
  CHECK_FALSE(observedOrder({{10.0, 1.0}, {10.0, 2.0}}).has_value());
}
