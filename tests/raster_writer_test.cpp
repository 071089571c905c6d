// ENVI and GeoTIFF outputs read back with GDAL and, for ENVI, from the header text and the
// raw .img bytes themselves (ENVI header format: L3Harris "ENVI Header Files" reference;
// band-interleaved-by-pixel little-endian float32 = data type 4, byte order 0).
#include "io/raster_writer.h"

#include "core/error.h"
#include "scene_fixtures.h"
#include "spectral_image_fixture.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

struct Closer {
  void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

Dataset openRaster(const std::string& path) {
  GDALAllRegister();
  Dataset dataset(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  REQUIRE(dataset != nullptr);
  return dataset;
}

std::set<std::string> filesIn(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The value of "key = value" on its own line of an ENVI header.
std::string headerValue(const std::string& header, const std::string& key) {
  const std::size_t at = header.find("\n" + key + " = ");
  REQUIRE(at != std::string::npos);
  const std::size_t start = at + key.size() + 4;
  return header.substr(start, header.find('\n', start) - start);
}

void checkPixelsBitForBit(GDALDataset& dataset, const SpectralImage& image) {
  const int channels = static_cast<int>(image.channels());
  std::vector<float> values(image.radiance.size());
  const GSpacing pixel = static_cast<GSpacing>(sizeof(float)) * channels;
  REQUIRE(dataset.RasterIO(GF_Read, 0, 0, image.width, image.height, values.data(), image.width, image.height,
                           GDT_Float32, channels, nullptr, pixel, pixel * image.width, sizeof(float),
                           nullptr) == CE_None);
  CHECK(std::memcmp(values.data(), image.radiance.data(), values.size() * sizeof(float)) == 0);
}

void checkGeoReference(GDALDataset& dataset) {
  double transform[6];
  REQUIRE(dataset.GetGeoTransform(transform) == CE_None);
  CHECK(transform[0] == 500000);
  CHECK(transform[1] == 0.5);
  CHECK(transform[2] == 0);
  CHECK(transform[3] == 4649776);
  CHECK(transform[4] == 0);
  CHECK(transform[5] == -0.25);
  OGRSpatialReference utm31n;
  REQUIRE(utm31n.importFromEPSG(32631) == OGRERR_NONE);
  REQUIRE(dataset.GetSpatialRef() != nullptr);
  CHECK(dataset.GetSpatialRef()->IsSame(&utm31n));
}

void checkMask(GDALDataset& dataset, const SpectralImage& image) {
  GDALRasterBand* band = dataset.GetRasterBand(1);
  CHECK(band->GetMaskFlags() == GMF_PER_DATASET);
  std::vector<GByte> mask(image.surfaceSeen.size());
  REQUIRE(band->GetMaskBand()->RasterIO(GF_Read, 0, 0, image.width, image.height, mask.data(), image.width,
                                        image.height, GDT_Byte, 0, 0, nullptr) == CE_None);
  for (std::size_t p = 0; p < mask.size(); ++p) CHECK(mask[p] == (image.surfaceSeen[p] ? 255 : 0));
}

}  // namespace

TEST_CASE("GeoTIFF: one float32 band per wavelength, geo-reference, mask and metadata", "[raster]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.tif").string();
  const SpectralImage image = makeWriterTestImage();
  writeRaster(path, image, RasterFormat::GeoTiff);
  CHECK(filesIn(folder.path()) == std::set<std::string>{"radiance.tif"});

  const Dataset dataset = openRaster(path);
  CHECK(std::string(dataset->GetDriver()->GetDescription()) == "GTiff");
  REQUIRE(dataset->GetRasterCount() == 3);
  CHECK(dataset->GetRasterXSize() == 4);
  CHECK(dataset->GetRasterYSize() == 3);
  const char* labels[] = {"450nm", "550.5nm", "700nm"};
  const char* wavelengths[] = {"450", "550.5", "700"};
  const char* fwhms[] = {"10", "0", "20"};
  for (int b = 0; b < 3; ++b) {
    GDALRasterBand* band = dataset->GetRasterBand(b + 1);
    CHECK(band->GetRasterDataType() == GDT_Float32);
    CHECK(std::string(band->GetDescription()) == labels[b]);
    CHECK(std::string(band->GetUnitType()) == "W m-2 sr-1 nm-1");
    CHECK(std::string(band->GetMetadataItem("wavelength")) == wavelengths[b]);
    CHECK(std::string(band->GetMetadataItem("wavelength_units")) == "Nanometers");
    CHECK(std::string(band->GetMetadataItem("fwhm")) == fwhms[b]);
  }
  CHECK(std::string(dataset->GetMetadataItem("radiance_units")) == "W m-2 sr-1 nm-1");
  CHECK(nlohmann::json::parse(dataset->GetMetadataItem("plenoscene_metadata")) == image.metadata);
  checkPixelsBitForBit(*dataset, image);
  checkGeoReference(*dataset);
  checkMask(*dataset, image);
}

TEST_CASE("ENVI: .img and .hdr with wavelengths, FWHM, units, band names, map info", "[raster]") {
  const TempDirectory folder;
  const std::string path = (folder.path() / "radiance.img").string();
  const SpectralImage image = makeWriterTestImage();
  writeRaster(path, image, RasterFormat::Envi);
  CHECK(filesIn(folder.path()) == std::set<std::string>{"radiance.img", "radiance.hdr", "radiance.img.msk"});

  const std::string header = readText(folder.path() / "radiance.hdr");
  CHECK(header.rfind("ENVI\n", 0) == 0);
  CHECK(headerValue(header, "samples") == "4");
  CHECK(headerValue(header, "lines  ") == "3");
  CHECK(headerValue(header, "data type") == "4");
  CHECK(headerValue(header, "interleave") == "bip");
  CHECK(headerValue(header, "byte order") == "0");
  CHECK(headerValue(header, "wavelength units") == "Nanometers");
  CHECK(headerValue(header, "wavelength") == "{450, 550.5, 700}");
  CHECK(headerValue(header, "fwhm") == "{10, 0, 20}");
  CHECK(headerValue(header, "data units") == "W m-2 sr-1 nm-1");
  CHECK(header.find("band names = {\n450nm,\n550.5nm,\n700nm}") != std::string::npos);
  CHECK(headerValue(header, "map info") == "{UTM, 1, 1, 500000, 4649776, 0.5, 0.25, 31, North,WGS-84}");
  CHECK(header.find(folder.path().string()) == std::string::npos);  // no staging path in the description
  // Metadata leaves, their JSON made header-safe, decode to the original values.
  CHECK(nlohmann::json::parse(headerValue(header, "plenoscene.store")) == image.metadata["store"]);
  CHECK(nlohmann::json::parse(headerValue(header, "plenoscene.camera.gsd m")) == 0.5);
  CHECK(nlohmann::json::parse(headerValue(header, "plenoscene.camera.view.2")) == -1);

  // The raw file is our pixel-interleaved layout, byte for byte.
  const std::string raw = readText(folder.path() / "radiance.img");
  REQUIRE(raw.size() == image.radiance.size() * sizeof(float));
  CHECK(std::memcmp(raw.data(), image.radiance.data(), raw.size()) == 0);

  const Dataset dataset = openRaster(path);
  CHECK(std::string(dataset->GetDriver()->GetDescription()) == "ENVI");
  checkPixelsBitForBit(*dataset, image);
  checkGeoReference(*dataset);
  checkMask(*dataset, image);
}

TEST_CASE("Rasters: without a geo-reference there is no geo-transform", "[raster]") {
  const TempDirectory folder;
  SpectralImage image = makeWriterTestImage();
  image.geo.reset();
  const std::string path = (folder.path() / "radiance.tif").string();
  writeRaster(path, image, RasterFormat::GeoTiff);
  double transform[6];
  CHECK(openRaster(path)->GetGeoTransform(transform) != CE_None);
}

TEST_CASE("Rasters: bad input and unwritable paths leave no file", "[raster]") {
  const TempDirectory folder;
  SpectralImage image = makeWriterTestImage();
  const auto format = GENERATE(RasterFormat::Envi, RasterFormat::GeoTiff);

  SECTION("unknown crs") {
    image.geo->crs = "not a crs";
    const std::string path = (folder.path() / "radiance.img").string();
    CHECK_THROWS_AS(writeRaster(path, image, format), InputError);
    CHECK_THROWS_WITH(writeRaster(path, image, format), Catch::Contains("not a crs"));
  }
  SECTION("a folder that is a file") {
    const std::string path = (folder.write("plain.txt", "x") / "radiance.img").string();
    CHECK_THROWS_WITH(writeRaster(path, image, format), Catch::Contains(path));
  }
  SECTION("the target is a folder: written, the move fails, nothing is left") {
    std::filesystem::create_directory(folder.path() / "taken");
    const std::string path = (folder.path() / "taken").string();
    CHECK_THROWS_WITH(writeRaster(path, image, format), Catch::Contains("taken"));
  }
  for (const std::string& name : filesIn(folder.path())) CHECK((name == "plain.txt" || name == "taken"));
}

TEST_CASE("ENVI: a path naming the header is refused", "[raster]") {
  const TempDirectory folder;
  CHECK_THROWS_AS(writeRaster((folder.path() / "radiance.hdr").string(), makeWriterTestImage(), RasterFormat::Envi),
                  InputError);
}
