// The spectral OpenEXR against the layout of Fichet, Pacanowski & Wilkie (2021), JCGT 10(3)
// "An OpenEXR Layout for Spectral Images" §3: emissive channels S0.<value><prefix><unit>
// with a comma as decimal separator, string attributes spectralLayoutVersion = "1.0" and
// emissiveUnits = "W.m^-2.sr^-1"; read back with OpenEXR's own reader (not our code).
#include "io/spectral_exr_writer.h"

#include "core/error.h"
#include "scene_fixtures.h"
#include "spectral_image_fixture.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <ogr_spatialref.h>
#include <catch2/catch.hpp>

#include <cstring>
#include <regex>
#include <set>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

std::string stringAttribute(const Imf::Header& header, const char* name) {
  const auto* attribute = header.findTypedAttribute<Imf::StringAttribute>(name);
  REQUIRE(attribute != nullptr);
  return attribute->value();
}

// One channel of the file as floats, row-major from the top-left pixel.
std::vector<float> readChannel(Imf::InputFile& file, const std::string& name) {
  const Imath::Box2i window = file.header().dataWindow();
  const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
  std::vector<float> values(static_cast<std::size_t>(width * height));
  Imf::FrameBuffer frame;
  frame.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                                sizeof(float) * static_cast<std::size_t>(width)));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  return values;
}

// The layout's channel-name grammar (paper §3.1), written out here independently of the writer.
double wavelengthOfEmissiveChannel(const std::string& name) {
  static const std::regex grammar(R"(^S0\.(\d+(,\d*)?)(n|u|m)?m$)");
  std::smatch match;
  REQUIRE(std::regex_match(name, match, grammar));
  std::string number = match[1].str();
  number[number.find(',')] = '.';
  const double scale = match[3] == "n" ? 1.0 : match[3] == "u" ? 1e3 : match[3] == "m" ? 1e6 : 1e9;
  return std::stod(number) * scale;
}

}  // namespace

TEST_CASE("Spectral EXR: channel names, layout attributes and units", "[exr]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.exr").string();
  const SpectralImage image = makeWriterTestImage();
  writeSpectralExr(path, image);

  Imf::InputFile file(path.c_str());
  std::set<std::string> names;
  for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) {
    names.insert(c.name());
    CHECK(c.channel().type == (std::string(c.name()) == "plenoscene.surface_seen" ? Imf::HALF : Imf::FLOAT));
  }
  CHECK(names ==
        std::set<std::string>{"S0.450,000000nm", "S0.550,500000nm", "S0.700,000000nm", "plenoscene.surface_seen"});
  CHECK(wavelengthOfEmissiveChannel("S0.550,500000nm") == 550.5);
  CHECK(stringAttribute(file.header(), "spectralLayoutVersion") == "1.0");
  CHECK(stringAttribute(file.header(), "emissiveUnits") == "W.m^-2.sr^-1");
  CHECK(stringAttribute(file.header(), "plenoscene.radianceUnits") == "W.m^-2.sr^-1.nm^-1");
  CHECK(nlohmann::json::parse(stringAttribute(file.header(), "plenoscene.metadata")) == image.metadata);
  const auto channels = nlohmann::json::parse(stringAttribute(file.header(), "plenoscene.channels"));
  REQUIRE(channels.size() == 3);
  CHECK(channels[0]["name"] == "S0.450,000000nm");
  CHECK(channels[0]["fwhm_nm"] == 10.0);
  CHECK(channels[1]["centre_nm"] == 550.5);
  CHECK(channels[2]["fwhm_nm"] == 20.0);
  CHECK(file.header().compression() == Imf::ZIP_COMPRESSION);
  // No temporary file is left behind.
  CHECK(std::distance(std::filesystem::directory_iterator(folder.path()), {}) == 1);
}

TEST_CASE("Spectral EXR: pixels read back bit for bit, the mask as its own channel", "[exr]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.exr").string();
  const SpectralImage image = makeWriterTestImage();
  writeSpectralExr(path, image);

  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  CHECK(window.min.x == 0);
  CHECK(window.min.y == 0);
  CHECK(window.max.x == image.width - 1);
  CHECK(window.max.y == image.height - 1);
  const std::vector<std::string> names = {"S0.450,000000nm", "S0.550,500000nm", "S0.700,000000nm"};
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::vector<float> values = readChannel(file, names[c]);
    for (int row = 0; row < image.height; ++row) {
      for (int column = 0; column < image.width; ++column) {
        const float expected = image.at(column, row, c);
        const float got = values[static_cast<std::size_t>(row * image.width + column)];
        CHECK(std::memcmp(&expected, &got, sizeof(float)) == 0);
      }
    }
  }
  const std::vector<float> seen = readChannel(file, "plenoscene.surface_seen");
  for (std::size_t p = 0; p < seen.size(); ++p) CHECK(seen[p] == (image.surfaceSeen[p] ? 1.0f : 0.0f));
}

TEST_CASE("Spectral EXR: geo-reference in GDAL's EXR attributes", "[exr]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.exr").string();
  writeSpectralExr(path, makeWriterTestImage());

  Imf::InputFile file(path.c_str());
  const auto* transform = file.header().findTypedAttribute<Imf::M33dAttribute>("gdal:geoTransform");
  REQUIRE(transform != nullptr);
  // GDAL's EXR driver reads (x0, dx, rx, y0, ry, dy) = (m[0][2], m[0][0], m[0][1], m[1][2], m[1][0], m[1][1]).
  const Imath::M33d& m = transform->value();
  CHECK(m[0][2] == 500000);
  CHECK(m[0][0] == 0.5);
  CHECK(m[0][1] == 0);
  CHECK(m[1][2] == 4649776);
  CHECK(m[1][0] == 0);
  CHECK(m[1][1] == -0.25);
  CHECK(stringAttribute(file.header(), "plenoscene.crs") == "EPSG:32631");
  OGRSpatialReference crs;
  REQUIRE(crs.importFromWkt(stringAttribute(file.header(), "gdal:crsWkt").c_str()) == OGRERR_NONE);
  REQUIRE(crs.GetAuthorityCode(nullptr) != nullptr);
  CHECK(std::string(crs.GetAuthorityCode(nullptr)) == "32631");  // WGS 84 / UTM zone 31N
}

TEST_CASE("Spectral EXR: without a geo-reference no geo attributes", "[exr]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.exr").string();
  SpectralImage image = makeWriterTestImage();
  image.geo.reset();
  writeSpectralExr(path, image);
  Imf::InputFile file(path.c_str());
  CHECK(file.header().find("gdal:geoTransform") == file.header().end());
  CHECK(file.header().find("gdal:crsWkt") == file.header().end());
}

TEST_CASE("Spectral EXR: bad input and unwritable paths leave no file", "[exr]") {
  const TempDirectory folder;
  SpectralImage image = makeWriterTestImage();

  SECTION("unknown crs") {
    image.geo->crs = "EPSG:99999999";
    const std::string path = (folder.path() / "radiance.exr").string();
    CHECK_THROWS_WITH(writeSpectralExr(path, image), Catch::Contains("EPSG:99999999"));
    CHECK_THROWS_AS(writeSpectralExr(path, image), InputError);
  }
  SECTION("non-finite radiance") {
    image.at(2, 1, 1) = std::numeric_limits<float>::quiet_NaN();
    const std::string path = (folder.path() / "radiance.exr").string();
    CHECK_THROWS_AS(writeSpectralExr(path, image), NumericalError);
    CHECK_THROWS_WITH(writeSpectralExr(path, image), Catch::Contains("column 2, row 1, 550.5nm"));
  }
  SECTION("a folder that is a file") {
    const std::string path = (folder.write("plain.txt", "x") / "radiance.exr").string();
    CHECK_THROWS_WITH(writeSpectralExr(path, image), Catch::Contains(path));
  }
  SECTION("the target is a folder: the file is written, the rename fails, the temporary is removed") {
    std::filesystem::create_directory(folder.path() / "taken");
    const std::string path = (folder.path() / "taken").string();
    CHECK_THROWS_WITH(writeSpectralExr(path, image), Catch::Contains(path));
  }
  // Only what the sections created themselves is left.
  for (const auto& entry : std::filesystem::directory_iterator(folder.path())) {
    const std::string name = entry.path().filename().string();
    CHECK((name == "plain.txt" || name == "taken"));
  }
}
