#include "io/spectral_exr_writer.h"

#include "io/atomic_file.h"
#include "io/coordinate_reference.h"
#include "io/spectral_image_checks.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <set>
#include <stdexcept>
#include <vector>

namespace plenoscene {

namespace {

constexpr const char* kSurfaceSeenChannel = "plenoscene.surface_seen";

// A wavelength's channel by the spectral layout's name; a sensor band's by its own name.
std::string channelName(const SpectralChannel& channel) {
  return channel.name.empty() ? spectralExrChannelName(channel.centre_nm) : channel.name;
}

// The channel list with its wavelengths: what readers that ignore the channel-name
// convention need, and each band's FWHM, which the name does not carry.
nlohmann::json channelTable(const SpectralGrid& grid) {
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t c = 0; c < grid.size(); ++c) {
    table.push_back({{"name", channelName(grid[c])},
                     {"centre_nm", grid[c].centre_nm},
                     {"fwhm_nm", grid[c].fwhm_nm}});
  }
  return table;
}

// GDAL's EXR driver convention: the six-term geo-transform (x0, dx, rx, y0, ry, dy) as
// the first two rows of a 3 × 3 matrix, [[dx, rx, x0], [ry, dy, y0], [0, 0, 1]].
Imath::M33d gdalGeoTransformMatrix(const GeoReference& geo) {
  return Imath::M33d(geo.pixelWidth_m, 0, geo.left_m, 0, -geo.pixelHeight_m, geo.top_m, 0, 0, 1);
}

Imf::Header spectralHeader(const SpectralImage& image, const std::string& crsWkt) {
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;  // lossless
  header.insert("spectralLayoutVersion", Imf::StringAttribute("1.0"));
  // The layout's only emissive unit; the values are per nanometre of wavelength (see docs).
  header.insert("emissiveUnits", Imf::StringAttribute("W.m^-2.sr^-1"));
  header.insert("plenoscene.radianceUnits", Imf::StringAttribute("W.m^-2.sr^-1.nm^-1"));
  header.insert("plenoscene.channels", Imf::StringAttribute(channelTable(image.grid).dump()));
  header.insert("plenoscene.metadata", Imf::StringAttribute(image.metadata.dump()));
  if (image.geo) {
    header.insert("gdal:geoTransform", Imf::M33dAttribute(gdalGeoTransformMatrix(*image.geo)));
    header.insert("plenoscene.crs", Imf::StringAttribute(image.geo->crs));
    if (!crsWkt.empty()) header.insert("gdal:crsWkt", Imf::StringAttribute(crsWkt));
  }
  return header;
}

void checkDistinctChannelNames(const SpectralGrid& grid, const std::string& path) {
  std::set<std::string> names;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    if (!names.insert(channelName(grid[c])).second) {
      throw std::invalid_argument(fmt::format("cannot write {}: wavelengths closer than 1e-6 nm share the channel {}",
                                              path, channelName(grid[c])));
    }
  }
}

void writeExrFile(const std::string& filePath, Imf::Header header, const SpectralImage& image) {
  Imf::FrameBuffer frame;
  const std::size_t xStride = sizeof(float) * image.channels();
  const std::size_t yStride = xStride * static_cast<std::size_t>(image.width);
  for (std::size_t c = 0; c < image.channels(); ++c) {
    const std::string name = channelName(image.grid[c]);
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    // OpenEXR's slices take a mutable pointer; an OutputFile only reads through it.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.radiance.data() + c));
    frame.insert(name, Imf::Slice(Imf::FLOAT, base, xStride, yStride));
  }
  std::vector<Imath::half> seen(image.surfaceSeen.size());
  std::transform(image.surfaceSeen.begin(), image.surfaceSeen.end(), seen.begin(),
                 [](std::uint8_t s) { return Imath::half(s ? 1.0f : 0.0f); });
  header.channels().insert(kSurfaceSeenChannel, Imf::Channel(Imf::HALF));
  frame.insert(kSurfaceSeenChannel, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(seen.data()), sizeof(Imath::half),
                                               sizeof(Imath::half) * static_cast<std::size_t>(image.width)));
  Imf::OutputFile file(filePath.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(image.height);
}

}  // namespace

std::string spectralExrChannelName(double wavelength_nm) {
  std::string number = fmt::format("{:.6f}", wavelength_nm);
  std::replace(number.begin(), number.end(), '.', ',');
  return "S0." + number + "nm";
}

void writeSpectralExr(const std::string& path, const SpectralImage& image) {
  checkSpectralImage(image, path);
  checkDistinctChannelNames(image.grid, path);
  const std::string wkt = image.geo && !image.geo->crs.empty() ? crsAsWkt(image.geo->crs) : std::string();
  AtomicFile file(path);
  try {
    writeExrFile(file.temporaryPath(), spectralHeader(image, wkt), image);
  } catch (const std::exception& error) {  // OpenEXR's Iex exceptions derive from std::exception
    throw std::runtime_error("cannot write spectral EXR " + path + ": " + error.what());
  }
  file.commit();
}

}  // namespace plenoscene
