// Sky radiance tabulated at the nodes of a world (zenith, azimuth) grid: zenith from 0
// up to at most 180°, azimuth from East counter-clockwise and periodic over 360°.
// Bilinear between nodes; no radiance beyond the last zenith node.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/grid_axis.h"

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
  // The same from the direction's world zenith and azimuth (atan2's range or [0, 2π)).
  // Inline: the accumulator asks once per visible direction.
  NodeWeights weightsAt(double zenith_rad, double azimuth_rad) const {
    const GridAxis::Cell z = zenith_.cell(zenith_rad), a = azimuth_.cell(azimuth_rad);
    const std::size_t na = azimuthCount_, lowerRow = z.lower * na, upperRow = z.upper * na;
    NodeWeights w;
    w.node = {lowerRow + a.lower, lowerRow + a.upper, upperRow + a.lower, upperRow + a.upper};
    w.weight = {(1 - z.t) * (1 - a.t), (1 - z.t) * a.t, z.t * (1 - a.t), z.t * a.t};
    return w;
  }
  std::size_t channelCount() const { return channels_; }
  // The node spectra back to back: flatRadiance()[node · channelCount() + channel].
  const double* flatRadiance() const { return flat_.data(); }

 private:
  GridAxis zenith_, azimuth_;
  std::uint32_t azimuthCount_;
  std::size_t channels_;
  std::vector<double> flat_;
};

}  // namespace plenoscene
