// Sky radiance tabulated at the nodes of a world (zenith, azimuth) grid: zenith from 0
// up to at most 180°, azimuth from East counter-clockwise and periodic over 360°.
// Bilinear between nodes; no radiance beyond the last zenith node.
#pragma once

#include "atmosphere/atmosphere.h"

#include <array>
#include <cstdint>

namespace plenoscene {

class GriddedSky final : public SkyRadiance {
 public:
  // perChannel[zenithIndex · azimuthCount + azimuthIndex][channel]. Throws InputError for
  // a grid that does not start at zenith 0, is not increasing, or has azimuths outside
  // [0, 360°).
  GriddedSky(std::vector<double> zenith_rad, std::vector<double> azimuth_rad,
             std::vector<std::vector<double>> perChannel);

  std::unique_ptr<SkyAccumulator> makeAccumulator() const override;
  std::vector<double> radiance(const Vec3d& towardSky_world) const override;

  struct NodeWeights {
    std::array<std::size_t, 4> node;
    std::array<double, 4> weight;
  };
  NodeWeights interpolationWeights(const Vec3d& towardSky_world) const;
  std::size_t nodeCount() const { return perChannel_.size(); }
  std::size_t channelCount() const { return perChannel_.front().size(); }
  const std::vector<double>& nodeRadiance(std::size_t node) const { return perChannel_[node]; }
  // The node spectra back to back: flatRadiance()[node · channelCount() + channel].
  const double* flatRadiance() const { return flat_.data(); }

 private:
  std::vector<double> zenith_rad_;
  std::vector<double> azimuth_rad_;
  std::vector<std::vector<double>> perChannel_;
  std::vector<double> flat_;
  std::vector<std::uint32_t> zenithBins_, azimuthBins_;  // starting indices for the node search
  double zenithBinScale_ = 0, azimuthBinScale_ = 0;       // bins per radian
};

}  // namespace plenoscene
