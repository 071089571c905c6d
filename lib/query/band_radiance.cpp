#include "query/band_radiance.h"

#include "scene/band_wavelengths.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

namespace plenoscene {

std::vector<std::vector<double>> queryBandWeights(const SensorBands& bands, const SensorQuery& query) {
  // The query's channels in increasing wavelength, as the interpolant takes them.
  const SpectralGrid& stored = query.store->description().grid;
  std::vector<std::size_t> order(query.channels.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return stored[query.channels[a]].centre_nm < stored[query.channels[b]].centre_nm;
  });
  std::vector<SpectralChannel> increasing;
  for (std::size_t k : order) increasing.push_back(stored[query.channels[k]]);
  const std::vector<std::vector<double>> sorted = bandWeights(sortedByCentroid(bands), SpectralGrid(increasing));
  std::vector<std::vector<double>> weights(sorted.size(), std::vector<double>(order.size()));
  for (std::size_t b = 0; b < sorted.size(); ++b) {
    for (std::size_t j = 0; j < order.size(); ++j) weights[b][order[j]] = sorted[b][j];
  }
  return weights;
}

std::vector<float> bandIntegrated(const std::vector<float>& perChannel, std::size_t rays,
                                  const std::vector<std::vector<double>>& weights) {
  const std::size_t B = weights.size(), C = rays > 0 ? perChannel.size() / rays : 0;
  std::vector<float> out(rays * B, 0.f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      for (std::size_t b = 0; b < B; ++b) {
        double sum = 0;
        for (std::size_t c = 0; c < C; ++c) sum += weights[b][c] * perChannel[i * C + c];
        out[i * B + b] = static_cast<float>(sum);
      }
    }
  });
  return out;
}

SpectralImage bandImage(const SpectralImage& image, const SensorBands& given) {
  const SensorBands bands = sortedByCentroid(given);
  SpectralImage out;
  out.width = image.width, out.height = image.height;
  out.grid = bandChannels(bands);
  out.radiance = bandIntegrated(image.radiance, static_cast<std::size_t>(image.width) * image.height,
                                bandWeights(bands, image.grid));
  out.surfaceSeen = image.surfaceSeen;
  out.geo = image.geo;
  out.metadata = image.metadata;
  nlohmann::json described = nlohmann::json::array();
  for (const SensorBand& band : bands.bands) {
    described.push_back({{"name", band.name},
                         {"centroid_nm", band.centroid_nm()},
                         {"response_from_nm", band.lowest_nm()},
                         {"response_to_nm", band.highest_nm()}});
  }
  out.metadata["sensor_bands"] = {
      {"file", bands.file},
      {"quantity", "response-weighted mean of L_sensor over each band, L linear between the query's wavelengths"},
      {"query_wavelengths_nm", [&] {
         std::vector<double> w;
         for (const SpectralChannel& c : image.grid.channels()) w.push_back(c.centre_nm);
         return w;
       }()},
      {"bands", described}};
  return out;
}

}  // namespace plenoscene
