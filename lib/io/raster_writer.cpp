#include "io/raster_writer.h"

#include "core/error.h"
#include "io/coordinate_reference.h"
#include "io/gdal_error_scope.h"
#include "io/spectral_image_checks.h"
#include "io/staging_folder.h"

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <sys/statvfs.h>

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace plenoscene {

namespace {

constexpr const char* kRadianceUnits = "W m-2 sr-1 nm-1";

// GDAL's message, and the system's reason when the file system is full: GDAL's drivers report
// a failed write in their own words ("TIFFWriteDirectoryTagData: IO error writing tag data").
std::string reasonOf(const GdalErrorScope& errors, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  struct statvfs space {};
  if (::statvfs(parent.empty() ? "." : parent.c_str(), &space) != 0) return errors.lastMessage();
  const double free = static_cast<double>(space.f_bavail) * static_cast<double>(space.f_frsize);
  if (free >= 1 << 20) return errors.lastMessage();
  return fmt::format("{} (No space left on device: {:g} bytes free on the file system of {})", errors.lastMessage(),
                     free, parent.empty() ? "." : parent.string());
}

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
};
using DatasetHandle = std::unique_ptr<GDALDataset, DatasetCloser>;

// A GDAL configuration option for this thread while the object lives.
class ConfigOptionScope {
 public:
  ConfigOptionScope(const char* key, const char* value) : key_(key) {
    if (const char* old = CPLGetThreadLocalConfigOption(key, nullptr)) previous_ = old;
    CPLSetThreadLocalConfigOption(key, value);
  }
  ~ConfigOptionScope() { CPLSetThreadLocalConfigOption(key_, previous_ ? previous_->c_str() : nullptr); }
  ConfigOptionScope(const ConfigOptionScope&) = delete;
  ConfigOptionScope& operator=(const ConfigOptionScope&) = delete;

 private:
  const char* key_;
  std::optional<std::string> previous_;
};

void registerGdalDrivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string enviHeaderName(const std::string& path) {
  return std::filesystem::path(path).filename().replace_extension(".hdr").string();
}

// An ENVI list: {a, b, c}.
std::string enviList(const SpectralGrid& grid, double SpectralChannel::*field) {
  std::string list = "{";
  for (std::size_t c = 0; c < grid.size(); ++c) list += fmt::format("{}{}", c ? ", " : "", grid[c].*field);
  return list + "}";
}

// ENVI header values cannot hold '{', '}' (they end a list) nor '=' (GDAL splits entries at
// it): in the JSON text of a value these become the equivalent escapes \u007b, \u007d, \u003d.
std::string enviSafeJson(const nlohmann::json& value) {
  std::string text;
  for (char ch : value.dump()) {
    if (ch == '{') text += "\\u007b";
    else if (ch == '}') text += "\\u007d";
    else if (ch == '=') text += "\\u003d";
    else text += ch;
  }
  return text;
}

// One header entry per leaf of the metadata: key "plenoscene" + the JSON pointer with '.'
// for '/', e.g. plenoscene.camera.position.0 = 12.5 (GDAL writes '_' in keys as spaces).
void setEnviMetadata(GDALDataset& dataset, const SpectralImage& image) {
  dataset.SetMetadataItem("wavelength_units", "Nanometers", "ENVI");
  dataset.SetMetadataItem("wavelength", enviList(image.grid, &SpectralChannel::centre_nm).c_str(), "ENVI");
  dataset.SetMetadataItem("fwhm", enviList(image.grid, &SpectralChannel::fwhm_nm).c_str(), "ENVI");
  dataset.SetMetadataItem("data_units", kRadianceUnits, "ENVI");
  dataset.SetDescription(fmt::format("plenoscene at-sensor spectral radiance, {}; the pixels that saw a surface "
                                     "in the GDAL mask file beside the data",
                                     kRadianceUnits)
                             .c_str());
  if (!image.metadata.is_object()) return;
  const nlohmann::json leaves = image.metadata.flatten();
  for (const auto& [pointer, value] : leaves.items()) {
    std::string key = "plenoscene" + pointer;
    for (char& ch : key) {
      if (ch == '/') ch = '.';
      else if (ch == '=' || ch == '{' || ch == '}' || ch == ' ' || ch == '\n') ch = '_';
    }
    dataset.SetMetadataItem(key.c_str(), enviSafeJson(value).c_str(), "ENVI");
  }
}

void setGeoTiffMetadata(GDALDataset& dataset, const SpectralImage& image) {
  dataset.SetMetadataItem("radiance_units", kRadianceUnits);
  dataset.SetMetadataItem("wavelength_units", "Nanometers");
  dataset.SetMetadataItem("surface_seen", "GDAL per-dataset mask: 255 where the pixel saw a surface, 0 elsewhere");
  dataset.SetMetadataItem("plenoscene_metadata", image.metadata.dump().c_str());
}

void describeBands(GDALDataset& dataset, const SpectralGrid& grid) {
  for (std::size_t c = 0; c < grid.size(); ++c) {
    GDALRasterBand* band = dataset.GetRasterBand(static_cast<int>(c) + 1);
    band->SetDescription(grid.label(c).c_str());
    band->SetUnitType(kRadianceUnits);
    band->SetMetadataItem("wavelength", fmt::format("{}", grid[c].centre_nm).c_str());
    band->SetMetadataItem("wavelength_units", "Nanometers");
    band->SetMetadataItem("fwhm", fmt::format("{}", grid[c].fwhm_nm).c_str());
  }
}

void setGeoReference(GDALDataset& dataset, const GeoReference& geo, const std::string& wkt,
                     const GdalErrorScope& errors, const std::string& path) {
  double transform[6] = {geo.left_m, geo.pixelWidth_m, 0, geo.top_m, 0, -geo.pixelHeight_m};
  if (dataset.SetGeoTransform(transform) != CE_None ||
      (!wkt.empty() && dataset.SetProjection(wkt.c_str()) != CE_None)) {
    throw std::runtime_error("cannot write the geo-reference of " + path + ": " + reasonOf(errors, path));
  }
}

void writeSurfaceSeenMask(GDALDataset& dataset, const SpectralImage& image, const GdalErrorScope& errors,
                          const std::string& path) {
  std::vector<GByte> mask(image.surfaceSeen.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.surfaceSeen[i] ? 255 : 0;
  if (dataset.CreateMaskBand(GMF_PER_DATASET) != CE_None ||
      dataset.GetRasterBand(1)->GetMaskBand()->RasterIO(GF_Write, 0, 0, image.width, image.height, mask.data(),
                                                        image.width, image.height, GDT_Byte, 0, 0,
                                                        nullptr) != CE_None) {
    throw std::runtime_error("cannot write the mask of " + path + ": " + reasonOf(errors, path));
  }
}

void writePixels(GDALDataset& dataset, const SpectralImage& image, const GdalErrorScope& errors,
                 const std::string& path) {
  const int channels = static_cast<int>(image.channels());
  const GSpacing pixelSpacing = static_cast<GSpacing>(sizeof(float)) * channels;
  // Our layout is band-interleaved by pixel: one RasterIO call with pixel, line and band spacings.
  if (dataset.RasterIO(GF_Write, 0, 0, image.width, image.height, const_cast<float*>(image.radiance.data()),
                       image.width, image.height, GDT_Float32, channels, nullptr, pixelSpacing,
                       pixelSpacing * image.width, sizeof(float), nullptr) != CE_None) {
    throw std::runtime_error("cannot write the pixels of " + path + ": " + reasonOf(errors, path));
  }
}

DatasetHandle createDataset(const std::string& stagedPath, const SpectralImage& image, RasterFormat format,
                            const GdalErrorScope& errors, const std::string& path) {
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(format == RasterFormat::Envi ? "ENVI" : "GTiff");
  if (!driver) throw std::runtime_error("cannot write " + path + ": GDAL has no driver for this format");
  CPLStringList options;
  if (format == RasterFormat::Envi) {
    options.SetNameValue("INTERLEAVE", "BIP");
  } else {
    options.SetNameValue("COMPRESS", "DEFLATE");
    options.SetNameValue("PREDICTOR", "3");  // floating-point predictor: lossless, smaller
    options.SetNameValue("BIGTIFF", "IF_SAFER");
  }
  DatasetHandle dataset(driver->Create(stagedPath.c_str(), image.width, image.height,
                                       static_cast<int>(image.channels()), GDT_Float32, options.List()));
  if (!dataset) throw std::runtime_error("cannot write " + path + ": " + reasonOf(errors, path));
  return dataset;
}

}  // namespace

void writeRaster(const std::string& path, const SpectralImage& image, RasterFormat format) {
  checkSpectralImage(image, path);
  if (format == RasterFormat::Envi && std::filesystem::path(path).extension() == ".hdr") {
    throw InputError("ENVI output " + path + ": give the data file (e.g. radiance.img); the .hdr is written beside it");
  }
  const std::string wkt = image.geo && !image.geo->crs.empty() ? crsAsWkt(image.geo->crs) : std::string();
  registerGdalDrivers();
  GdalErrorScope errors;
  // No .aux.xml side file: everything goes into the header or the TIFF tags.
  const ConfigOptionScope noPam("GDAL_PAM_ENABLED", "NO");
  const ConfigOptionScope internalMask("GDAL_TIFF_INTERNAL_MASK", "YES");
  StagingFolder staging(path);
  {
    DatasetHandle dataset = createDataset(staging.stagedPath(), image, format, errors, path);
    writeSurfaceSeenMask(*dataset, image, errors, path);  // before SetDescription: GDAL names the .msk from it
    describeBands(*dataset, image.grid);
    if (format == RasterFormat::Envi) {
      setEnviMetadata(*dataset, image);
    } else {
      setGeoTiffMetadata(*dataset, image);
    }
    if (image.geo) setGeoReference(*dataset, *image.geo, wkt, errors, path);
    writePixels(*dataset, image, errors, path);
  }
  if (errors.failed()) throw std::runtime_error("cannot write " + path + ": " + reasonOf(errors, path));
  staging.commit({format == RasterFormat::Envi ? enviHeaderName(path) : std::string()});
}

}  // namespace plenoscene
