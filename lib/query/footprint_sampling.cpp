#include "query/footprint_sampling.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace plenoscene {

std::size_t FootprintRays::pixelOf(std::size_t index) const {
  const std::size_t n = std::size_t(n_), row = index / width(), column = index % width();
  return (row / n) * pixels_.width() + column / n;
}

SensorRay FootprintRays::ray(std::size_t index) const {
  const std::size_t n = std::size_t(n_), row = index / width(), column = index % width();
  const double du = (double(column % n) + 0.5) / n_ - 0.5, dv = (double(row % n) + 0.5) / n_ - 0.5;
  return pixels_.rayThrough(pixelOf(index), du, dv);
}

nlohmann::json FootprintRays::describe() const {
  nlohmann::json d = pixels_.describe();
  d["footprint_samples"] = n_ * n_;
  return d;
}

double surfaceDetail_m(const LightFieldStore& store) {
  const SurfaceSheets* sheets = store.sheets();
  if (!sheets || sheets->triangles.empty()) return 0.5 * store.voxelSize_m();
  std::vector<float> edges;
  edges.reserve(sheets->triangles.size());
  for (const auto& t : sheets->triangles) {
    edges.push_back(std::max({(t[1] - t[0]).length(), (t[2] - t[1]).length(), (t[0] - t[2]).length()}));
  }
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  return edges[edges.size() / 2];
}

int autoFootprintSamples(const RaySet& camera, const LightFieldStore& store) {
  const double footprint = camera.pixelFootprint_m(), detail = surfaceDetail_m(store);
  if (!(footprint > 0 && detail > 0)) return 1;
  return std::clamp(int(std::ceil(footprint / detail - 1e-9)), 1, kAutoFootprintSamplesMax);
}

}  // namespace plenoscene
