// The points query (query/point_query.h): CSV in, CSV out, and what bad input gives.
// References: the engine's per-ray results (at_sensor_radiance_test checks those against
// the atmosphere and the mesh), the input values written back, and the messages' contract
// (file, line, column).
#include "core/units.h"
#include "input_error_message.h"
#include "io/csv_table.h"
#include "query/point_query.h"
#include "query_fixture.h"

#include <fmt/format.h>
#include <catch2/catch.hpp>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

TEST_CASE("points query: targets and view directions give the same radiance for the same line of sight", "[sensor]") {
  // Reference: one line of sight written two ways — toward a target point, and as the view
  // direction (zenith, azimuth of the direction toward the sensor) — must give one result.
  const QueryFixture& f = sharedQueryFixture();
  const TempDirectory dir;
  const Vec3d target(1.5, -1.5, 0);
  const double zenith = 40, azimuth = 300;
  const Vec3d sensor = target + directionFromAngles(radiansFromDegrees(zenith), radiansFromDegrees(azimuth)) * 50.0;
  const std::string toTarget =
      dir.write("targets.csv", fmt::format("# two sensors\nx_m,y_m,z_m,tx_m,ty_m,tz_m\n"
                                           "{0},{1},{2},{3},{4},{5}\n0,0,30,0,0,0\n",
                                           sensor.x, sensor.y, sensor.z, target.x, target.y, target.z))
          .string();
  const std::string alongView = dir.write("views.csv", fmt::format("x_m,y_m,z_m,view_zenith_deg,view_azimuth_deg\n"
                                                                   "{},{},{},{},{}\n",
                                                                   sensor.x, sensor.y, sensor.z, zenith, azimuth))
                                    .string();
  const std::string out1 = (dir.path() / "out1.csv").string(), out2 = (dir.path() / "out2.csv").string();
  runPointQuery(f.query(), toTarget, out1);
  runPointQuery(f.query(), alongView, out2);
  const CsvTable a = readCsvTable(out1), b = readCsvTable(out2);
  REQUIRE(a.rows.size() == 2);
  REQUIRE(b.rows.size() == 1);
  const std::vector<std::string> expectedStart{"line",
                                               "surface_seen",
                                               "sky_seen",
                                               "distance_m",
                                               "voxel_i",
                                               "voxel_j",
                                               "voxel_k",
                                               "L_sensor_450nm_W_m2_sr_nm",
                                               "Lo_450nm_W_m2_sr_nm",
                                               "tau_u_450nm",
                                               "L_path_450nm_W_m2_sr_nm"};
  CHECK(std::vector<std::string>(a.header.begin(), a.header.begin() + 11) == expectedStart);
  CHECK(a.header.size() == 7 + 4 * 2);
  CHECK(a.rows[0][0] == 3);  // the input's line
  CHECK(a.rows[1][0] == 4);
  CHECK(a.rows[0][1] == 1);                       // surface seen
  CHECK(a.rows[0][3] == Approx(50).margin(0.5));  // enters the ground voxel layer ≤ h/(2 cos 40°) early
  const auto voxel = f.store->voxelOf(target);
  CHECK(a.rows[0][4] == voxel[0]);
  CHECK(a.rows[0][5] == voxel[1]);
  for (std::size_t k = 1; k < b.header.size(); ++k) CHECK(b.rows[0][k] == Approx(a.rows[0][k]).epsilon(1e-5));
  for (std::size_t c = 0; c < 2; ++c) {  // (14) holds column by column (to the 6 written digits)
    const std::size_t at = 7 + 4 * c;
    CHECK(a.rows[0][at] == Approx(a.rows[0][at + 1] * a.rows[0][at + 2] + a.rows[0][at + 3]).epsilon(1e-5));
  }
}

TEST_CASE("points query: bad input names the file, line and column", "[sensor]") {
  const QueryFixture& f = sharedQueryFixture();
  const TempDirectory dir;
  const auto read = [&](const std::string& name, const std::string& text) {
    const std::string path = dir.write(name, text).string();
    return inputErrorOf([&] { readSensorPoints(path, *f.store); });
  };
  CHECK_THAT(read("header.csv", "x,y,z\n1,2,3\n"), Contains("header.csv") && Contains("x_m,y_m,z_m,tx_m,ty_m,tz_m"));
  CHECK_THAT(read("number.csv", "x_m,y_m,z_m,tx_m,ty_m,tz_m\n0,0,10,0,0,0\n0,0,ten,0,0,0\n"),
             Contains("number.csv:3") && Contains("column 3 (z_m)") && Contains("ten"));
  CHECK_THAT(read("same.csv", "x_m,y_m,z_m,tx_m,ty_m,tz_m\n1,1,1,1,1,1\n"), Contains("same.csv:2") && Contains("tx_m"));
  CHECK_THAT(read("angle.csv", "x_m,y_m,z_m,view_zenith_deg,view_azimuth_deg\n0,0,10,190,0\n"),
             Contains("angle.csv:2") && Contains("view_zenith_deg"));
  // Below the ground: under the lowest voxel layer (the plate's, z ≥ −h/2).
  CHECK_THAT(read("below.csv", "x_m,y_m,z_m,tx_m,ty_m,tz_m\n0,0,-1,0,0,0\n"),
             Contains("below.csv:2") && Contains("z_m") && Contains("below the store's lowest surface"));
  CHECK_THAT(inputErrorOf([&] { f.store->channelOf(500); }), Contains("500") && Contains("450, 650"));
}

TEST_CASE("points query: a store without an atmosphere model cannot be queried, and says why", "[sensor]") {
  // A store whose description carries no atmosphere model (as format-1 stores).
  const QueryFixture& f = sharedQueryFixture();
  const TempDirectory dir;
  StoreDescription d = f.store->description();
  d.atmosphereModel = nullptr;
  const std::string path = (dir.path() / "bare.vdb").string();
  writeLightField(path, f.written, d);
  const LightFieldStore bare = LightFieldStore::open(path);
  CHECK_THAT(inputErrorOf([&] { atmosphereOfStore(bare, path); }), Contains(path) && Contains("no atmosphere model"));
}

TEST_CASE("points query: a path-term table that misses its tolerance stops the query and names the option",
          "[sensor]") {
  // Sensors from 2 m to 700 km up in every direction: more than a 2 000-call table resolves
  // to 1e-7 (the default budget is 16 000 calls; a smaller one keeps the test short), so the
  // query must fail rather than return path terms of an error nobody sees.
  const QueryFixture& f = sharedQueryFixture();
  const TempDirectory dir;
  std::string csv = "x_m,y_m,z_m,view_zenith_deg,view_azimuth_deg\n";
  int k = 0;
  for (const double height : {2.0, 150.0, 12e3, 7e5}) {
    for (const double zenith : {0.0, 35.0, 60.0, 80.0}) {
      const double azimuth = (47 * k++) % 360;
      const Vec3d sensor = directionFromAngles(radiansFromDegrees(zenith), radiansFromDegrees(azimuth)) *
                           (height / std::cos(radiansFromDegrees(zenith)));
      csv += fmt::format("{},{},{},{},{}\n", sensor.x, sensor.y, sensor.z, zenith, azimuth);
    }
  }
  const std::string points = dir.write("mixed.csv", csv).string();
  SensorQuery strict = f.query();
  strict.pathTolerance = 1e-7;
  strict.pathCallBudget = 2000;
  CHECK_THROWS_WITH(runPointQuery(strict, points, (dir.path() / "out.csv").string()),
                    Contains("above its tolerance 1e-07") && Contains("--path-tolerance"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out.csv"));
}
