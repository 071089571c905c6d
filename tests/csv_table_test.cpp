// The one CSV reader (io/csv_table.h): comments, blank lines, CRLF, quoted fields, and the
// message of every malformed input naming the file, the line and what was expected.
#include "core/error.h"
#include "input_error_message.h"
#include "io/csv_table.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;

namespace {

std::string tableError(const std::string& text, const std::string& file = "t.csv") {
  return inputErrorOf([&] { parseCsvTable(text, file); });
}

}  // namespace

TEST_CASE("CSV: comments, blank lines, spaces, CRLF and a byte-order mark", "[csv]") {
  const std::string text =
      "\xEF\xBB\xBF# a comment\r\n"
      "\r\n"
      "  # an indented comment\r\n"
      " wavelength_nm , E0_W_m2_nm\r\n"
      "400,1.5\r\n"
      "\t\r\n"
      "  500 ,\t2e0  \r\n"
      "# between rows\r\n"
      "600,-0.25";  // no line end at the end of the file
  const CsvTable t = parseCsvTable(text, "e0.csv");
  CHECK(t.file == "e0.csv");
  CHECK(t.header == std::vector<std::string>{"wavelength_nm", "E0_W_m2_nm"});
  CHECK(t.headerLine == 4);
  REQUIRE(t.rows.size() == 3);
  CHECK(t.rows[0] == std::vector<double>{400, 1.5});
  CHECK(t.rows[1] == std::vector<double>{500, 2});
  CHECK(t.rows[2] == std::vector<double>{600, -0.25});
  CHECK(t.lineOfRow == std::vector<int>{5, 7, 9});
  CHECK(t.where(1) == "e0.csv:7");
  CHECK_NOTHROW(t.requireHeader({"wavelength_nm", "E0_W_m2_nm"}));
  CHECK_THAT(inputErrorOf([&] {
               t.requireHeader({"wavelength_nm", "tau_d"});
             }),
             Contains("e0.csv:4") && Contains("wavelength_nm,tau_d") && Contains("wavelength_nm,E0_W_m2_nm"));
}

TEST_CASE("CSV: quoted fields hold commas, quotes, '#' and line ends", "[csv]") {
  const std::string text =
      "name,\"note, with comma\"\n"
      "\"a \"\"quoted\"\" word\", \"# not a comment\" \n"
      "\"two\r\nlines\",x\n"
      "last,\"\"\n";
  const CsvText t = parseCsvText(text, "q.csv");
  CHECK(t.header == std::vector<std::string>{"name", "note, with comma"});
  REQUIRE(t.rows.size() == 3);
  CHECK(t.rows[0] == std::vector<std::string>{"a \"quoted\" word", "# not a comment"});
  CHECK(t.rows[1] == std::vector<std::string>{"two\nlines", "x"});
  CHECK(t.rows[2] == std::vector<std::string>{"last", ""});
  CHECK(t.lineOfRow == std::vector<int>{2, 3, 5});  // the quoted line end moves the next row down
  // A quoted number is a number.
  CHECK(parseCsvTable("a,b\n\"1.5\",2\n", "n.csv").rows[0] == std::vector<double>{1.5, 2});
}

TEST_CASE("CSV: malformed quotes name file, line and column", "[csv]") {
  CHECK_THAT(inputErrorOf([] { parseCsvText("a,b\n1,\"open\n2,3\n", "q.csv"); }),
             Contains("q.csv:2: column 2 (b)") && Contains("closing quote"));
  CHECK_THAT(inputErrorOf([] { parseCsvText("a,b\n\"x\"y,3\n", "q.csv"); }),
             Contains("q.csv:2: column 1 (a)") && Contains("after the closing quote") && Contains("\"y,3\""));
  CHECK_THAT(inputErrorOf([] { parseCsvText("a,b\n1,x\"y\n", "q.csv"); }),
             Contains("q.csv:2: column 2 (b)") && Contains("x\"y"));
}

TEST_CASE("CSV: missing and extra columns", "[csv]") {
  const std::string header = "# BRF\nincidence_zenith_deg,view_zenith_deg,relative_azimuth_deg,wavelength_nm,brf\n";
  CHECK_THAT(tableError(header + "0,0,0,550,0.1\n0,0,0,600\n", "brf.csv"),
             Contains("brf.csv:4") && Contains("expected 5 comma-separated values") && Contains("got 4") &&
                 Contains("no value for brf"));
  CHECK_THAT(tableError(header + "0,0\n", "brf.csv"),
             Contains("brf.csv:3") && Contains("no value for relative_azimuth_deg, wavelength_nm, brf"));
  CHECK_THAT(tableError(header + "0,0,0,550,0.1,7\n", "brf.csv"),
             Contains("brf.csv:3") && Contains("got 6") && Contains("\"7\" after the last column (brf)"));
  // A trailing comma is one more, empty, field.
  CHECK_THAT(tableError("a,b\n1,2,\n"), Contains("t.csv:2") && Contains("got 3"));
  CHECK_THAT(tableError("a,b\n1,\n"), Contains("t.csv:2: column 2 (b)") && Contains("empty field"));
}

TEST_CASE("CSV: values that are not finite numbers", "[csv]") {
  CHECK_THAT(tableError("x_m,y_m,z_m\n1,2,3\n4,5,ten\n", "sensors.csv"),
             Contains("sensors.csv:3: column 3 (z_m): expected a number, got \"ten\""));
  CHECK_THAT(tableError("a,b\n1,2.5.1\n"), Contains("t.csv:2: column 2 (b)") && Contains("\"2.5.1\""));
  CHECK_THAT(tableError("a,b\n1,2 3\n"), Contains("t.csv:2: column 2 (b)") && Contains("\"2 3\""));
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999", "-1e400"}) {
    CAPTURE(bad);
    CHECK_THAT(tableError(std::string("a,b\n\n1,") + bad + "\n"),
               Contains("t.csv:3: column 2 (b)") && Contains("expected a finite number") && Contains(bad));
  }
  // Underflow reads as the nearest double (0 or subnormal), not as an error.
  CHECK(parseCsvTable("a\n1e-400\n", "t.csv").rows[0][0] == 0);
}

TEST_CASE("CSV: the header row", "[csv]") {
  CHECK_THAT(tableError("# c\na,b,a\n1,2,3\n"), Contains("t.csv:2") && Contains("column 3") &&
                                                    Contains("unique column name") && Contains("\"a\"") &&
                                                    Contains("column 1"));
  CHECK_THAT(tableError("a,,c\n1,2,3\n"), Contains("t.csv:1") && Contains("column 2") && Contains("column name"));
  CHECK_THAT(tableError("# only comments\n\n"), Contains("t.csv") && Contains("header row"));
  CHECK_THAT(tableError(""), Contains("t.csv") && Contains("header row"));
  CHECK_THAT(tableError("\n# c\na,b\n# no rows\n"), Contains("t.csv") && Contains("data rows") && Contains("line 3"));
  // A text table may have no rows.
  CHECK(parseCsvText("a,b\n", "t.csv").rows.empty());
}

TEST_CASE("CSV: files, and lists of numbers", "[csv]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "plenoscene_csv_table_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "tau_d.csv").string();
  std::ofstream(path) << "sun_zenith_deg,wavelength_nm,tau_d\r\n0,550,0.8\r\n30,550,inf\r\n";
  CHECK_THAT(inputErrorOf([&] { readCsvTable(path); }), Contains(path + ":3: column 3 (tau_d)") && Contains("finite"));
  CHECK_THAT(inputErrorOf([&] { readCsvTable((dir / "missing.csv").string(), "tabulated BRF"); }),
             Contains("missing.csv") && Contains("cannot open the tabulated BRF file"));
  std::filesystem::remove_all(dir);

  CHECK(parseCsvNumbers("450, 550,650.5", "store.vdb: metadata 'wavelengths_nm'") ==
        std::vector<double>{450, 550, 650.5});
  CHECK(parseCsvNumbers("", "x").empty());
  CHECK_THAT(inputErrorOf([] { parseCsvNumbers("450,,650", "store.vdb: metadata 'wavelengths_nm'"); }),
             Contains("store.vdb: metadata 'wavelengths_nm': value 2") && Contains("empty field"));
  CHECK_THAT(inputErrorOf([] { parseCsvNumbers("450,nan", "store.vdb: metadata 'fwhm_nm'"); }),
             Contains("store.vdb: metadata 'fwhm_nm': value 2") && Contains("finite"));
}
