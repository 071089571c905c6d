#include "io/image_writers.h"

#include "io/image_preview.h"
#include "io/raster_writer.h"
#include "io/spectral_exr_writer.h"

namespace plenoscene {
namespace {

void writeEnvi(const std::string& path, const SpectralImage& image) { writeRaster(path, image, RasterFormat::Envi); }
void writeGeoTiff(const std::string& path, const SpectralImage& image) {
  writeRaster(path, image, RasterFormat::GeoTiff);
}

}  // namespace

const Registry<ImageWriter>& imageWriters() {
  static const Registry<ImageWriter> writers = [] {
    Registry<ImageWriter> r("image writers", "plenoscene query --camera: --<name> FILE");
    r.add("exr", "Spectral OpenEXR of the camera's image", writeSpectralExr);
    r.add("envi", "ENVI image (.img, with .hdr beside it)", writeEnvi);
    r.add("geotiff", "GeoTIFF image", writeGeoTiff);
    r.add("png", "PNG preview (true colour where the wavelengths span the visible)", writeImagePreviewPng);
    return r;
  }();
  return writers;
}

}  // namespace plenoscene
