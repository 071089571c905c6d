#include "store/lobe_error.h"

#include "core/units.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace plenoscene {

std::vector<Vec3d> goldenSpiralDirections(std::size_t n) {
  std::vector<Vec3d> d;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(std::max(0.0, 1 - z * z));
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return d;
}

LobeError measureLobeError(const Scene& scene, const OutgoingRadiance& radiance, const LobeBasis& basis,
                           const VoxelLobes& lobes, std::size_t stride, std::size_t checkDirections) {
  const VoxelMembers members = binFacets(scene, lobes.voxelSize_m);
  const std::vector<Vec3d> directions = goldenSpiralDirections(checkDirections);
  struct Sum {
    double squares = 0, largest = 0;
    std::size_t voxels = 0, samples = 0;
  };
  tbb::combinable<Sum> sums;
  const std::size_t C = lobes.channels;
  tbb::parallel_for(std::size_t{0}, (members.voxels.size() + stride - 1) / stride, [&](std::size_t i) {
    const std::size_t v = i * stride;
    const VoxelSamples direct = sampleVoxel(scene, radiance, members, v, directions);
    Sum& sum = sums.local();
    ++sum.voxels;
    std::vector<double> scale(C, 0.0), lobe(C);
    for (std::size_t d = 0; d < directions.size(); ++d) {
      for (std::size_t c = 0; c < C; ++c) scale[c] = std::max(scale[c], double(direct.radiance[d * C + c]));
    }
    for (std::size_t d = 0; d < directions.size(); ++d) {
      if (direct.area[d] <= 0) continue;
      basis.evaluate(lobes.lobe(v, 0), C, lobes.areaLobe(v), directions[d], lobe.data());  // every channel at once
      for (std::size_t c = 0; c < C; ++c) {
        if (scale[c] <= 0) continue;
        const double e = std::abs(lobe[c] - direct.radiance[d * C + c]) / scale[c];
        sum.squares += e * e;
        sum.largest = std::max(sum.largest, e);
        ++sum.samples;
      }
    }
  });
  LobeError error;
  sums.combine_each([&](const Sum& s) {
    error.rms += s.squares;
    error.largest = std::max(error.largest, s.largest);
    error.voxelsChecked += s.voxels;
    error.samples += s.samples;
  });
  error.rms = error.samples ? std::sqrt(error.rms / error.samples) : 0;
  return error;
}

}  // namespace plenoscene
