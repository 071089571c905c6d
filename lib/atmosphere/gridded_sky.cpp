#include "atmosphere/gridded_sky.h"

#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

// Accumulates bilinear node weights, then Σ_nodes W_n · Ls_n(λ) over the nodes touched:
// O(1) per direction and O(nodes · channels) per facet.
class GriddedAccumulator final : public SkyAccumulator {
 public:
  explicit GriddedAccumulator(const GriddedSky& sky) : sky_(sky), nodeWeight_(sky.nodeCount(), 0.0) {}

  void addVisible(const Vec3d* towardSky_world, const double* weights, const std::uint8_t* occluded,
                  std::size_t count) override {
    for (std::size_t d = 0; d < count; ++d) {
      if (occluded[d]) continue;
      const GriddedSky::NodeWeights w = sky_.interpolationWeights(towardSky_world[d]);
      for (int k = 0; k < 4; ++k) {
        if (w.weight[k] == 0) continue;
        if (nodeWeight_[w.node[k]] == 0) touched_.push_back(w.node[k]);
        nodeWeight_[w.node[k]] += weights[d] * w.weight[k];
      }
    }
  }

  void finish(float* out) override {
    const std::size_t channels = sky_.channelCount();
    std::vector<double>& sum = scratch_;
    sum.assign(channels, 0.0);
    for (std::size_t node : touched_) {
      const std::vector<double>& L = sky_.nodeRadiance(node);
      const double w = nodeWeight_[node];
      for (std::size_t c = 0; c < channels; ++c) sum[c] += w * L[c];
      nodeWeight_[node] = 0;
    }
    touched_.clear();
    for (std::size_t c = 0; c < channels; ++c) out[c] = static_cast<float>(sum[c]);
  }

 private:
  const GriddedSky& sky_;
  std::vector<double> nodeWeight_;
  std::vector<std::size_t> touched_;
  std::vector<double> scratch_;
};

// Index i with v[i] <= x <= v[i+1] and the fraction t of the way, for increasing v.
std::pair<std::size_t, double> bracket(const std::vector<double>& v, double x) {
  if (v.size() == 1 || x <= v.front()) return {0, 0.0};
  if (x >= v.back()) return {v.size() - 2, 1.0};
  const auto i = static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()) - 1;
  return {i, (x - v[i]) / (v[i + 1] - v[i])};
}

}  // namespace

GriddedSky::GriddedSky(std::vector<double> zenith_rad, std::vector<double> azimuth_rad,
                       std::vector<std::vector<double>> perChannel)
    : SkyRadiance(zenith_rad.empty() ? 2.0 : std::cos(zenith_rad.back()) - 1e-12),
      zenith_rad_(std::move(zenith_rad)), azimuth_rad_(std::move(azimuth_rad)), perChannel_(std::move(perChannel)) {
  if (zenith_rad_.empty() || std::abs(zenith_rad_.front()) > 1e-12) {
    throw InputError("sky radiance grid: zenith_deg must start at 0");
  }
  for (std::size_t i = 1; i < zenith_rad_.size(); ++i) {
    if (zenith_rad_[i] <= zenith_rad_[i - 1]) throw InputError("sky radiance grid: zenith_deg must increase");
  }
  if (zenith_rad_.back() > kPi + 1e-12) throw InputError("sky radiance grid: zenith_deg must not exceed 180");
  if (azimuth_rad_.empty()) throw InputError("sky radiance grid: azimuth_deg is empty");
  for (std::size_t i = 0; i < azimuth_rad_.size(); ++i) {
    if (azimuth_rad_[i] < 0 || azimuth_rad_[i] >= 2 * kPi || (i > 0 && azimuth_rad_[i] <= azimuth_rad_[i - 1])) {
      throw InputError("sky radiance grid: azimuth_deg must increase within [0, 360)");
    }
  }
  if (perChannel_.size() != zenith_rad_.size() * azimuth_rad_.size()) {
    throw InputError(fmt::format("sky radiance grid: {} zenith × {} azimuth nodes but {} spectra",
                                 zenith_rad_.size(), azimuth_rad_.size(), perChannel_.size()));
  }
}

GriddedSky::NodeWeights GriddedSky::interpolationWeights(const Vec3d& d) const {
  const double zenith = std::acos(std::clamp(d.z, -1.0, 1.0));
  double azimuth = std::atan2(d.y, d.x);
  if (azimuth < 0) azimuth += 2 * kPi;
  const auto [iz, tz] = bracket(zenith_rad_, zenith);
  const std::size_t nz = zenith_rad_.size(), na = azimuth_rad_.size();
  const std::size_t iz1 = std::min(iz + 1, nz - 1);
  // Periodic azimuth: the cell from the last node wraps to the first node + 2π.
  std::size_t ia0 = 0, ia1 = 0;
  double ta = 0;
  if (na > 1) {
    if (azimuth < azimuth_rad_.front() || azimuth >= azimuth_rad_.back()) {
      ia0 = na - 1;
      ia1 = 0;
      const double start = azimuth_rad_.back();
      const double width = azimuth_rad_.front() + 2 * kPi - start;
      const double a = azimuth >= start ? azimuth : azimuth + 2 * kPi;
      ta = (a - start) / width;
    } else {
      const auto [i, t] = bracket(azimuth_rad_, azimuth);
      ia0 = i;
      ia1 = i + 1;
      ta = t;
    }
  }
  NodeWeights w;
  w.node = {iz * na + ia0, iz * na + ia1, iz1 * na + ia0, iz1 * na + ia1};
  w.weight = {(1 - tz) * (1 - ta), (1 - tz) * ta, tz * (1 - ta), tz * ta};
  return w;
}

std::unique_ptr<SkyAccumulator> GriddedSky::makeAccumulator() const {
  return std::make_unique<GriddedAccumulator>(*this);
}

std::vector<double> GriddedSky::radiance(const Vec3d& d) const {
  std::vector<double> L(channelCount(), 0.0);
  if (!covers(d)) return L;
  const NodeWeights w = interpolationWeights(d);
  for (int k = 0; k < 4; ++k) {
    for (std::size_t c = 0; c < L.size(); ++c) L[c] += w.weight[k] * perChannel_[w.node[k]][c];
  }
  return L;
}

}  // namespace plenoscene
