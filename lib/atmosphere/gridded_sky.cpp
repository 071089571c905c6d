#include "atmosphere/gridded_sky.h"

#include "core/error.h"
#include "core/polynomial_angles.h"
#include "core/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace plenoscene {
namespace {

// Accumulates Σ_k w_k · Ls(ω_k, λ). Facets with the same normal (a flat ground) ask for the
// same world directions one after another: when a call's directions are bitwise those of
// the call before, the interpolated spectra Ls(ω_k) of every direction are kept and reused,
// so that a direction then costs one multiply-add per channel. Directions seen for the
// first time (a facet whose normal differs from the previous one's, as on terrain with
// relief) are interpolated only where the sky is visible.
class GriddedAccumulator final : public SkyAccumulator {
 public:
  explicit GriddedAccumulator(const GriddedSky& sky) : sky_(sky), channels_(sky.channelCount()), sum_(channels_, 0.0) {}

  void addVisible(const Vec3d* towardSky_world, const double* weights, const std::uint8_t* occluded,
                  std::size_t count) override {
    const bool repeated = count == directions_.size() &&
                          std::memcmp(directions_.data(), towardSky_world, count * sizeof(Vec3d)) == 0;
    if (!repeated) {
      directions_.assign(towardSky_world, towardSky_world + count);
      spectra_.clear();
      for (std::size_t d = 0; d < count; ++d) {
        if (!occluded[d]) addInterpolated(towardSky_world[d], weights[d], sum_.data());
      }
      return;
    }
    if (spectra_.empty()) refill(towardSky_world, count);
    for (std::size_t d = 0; d < count; ++d) {
      if (occluded[d]) continue;
      const double w = weights[d];
      const double* L = spectra_.data() + d * channels_;
      for (std::size_t c = 0; c < channels_; ++c) sum_[c] += w * L[c];
    }
  }

  void finish(float* out) override {
    for (std::size_t c = 0; c < channels_; ++c) {
      out[c] = static_cast<float>(sum_[c]);
      sum_[c] = 0;
    }
  }

 private:
  // L += scale · Ls(ω): bilinear over four contiguous node spectra.
  void addInterpolated(const Vec3d& towardSky_world, double scale, double* L) const {
    const GriddedSky::NodeWeights w = sky_.interpolationWeights(towardSky_world);
    const double* nodes = sky_.flatRadiance();
    for (int k = 0; k < 4; ++k) {  // zero weights included: the four nodes are always valid
      const double* node = nodes + w.node[k] * channels_;
      const double wk = scale * w.weight[k];
      for (std::size_t c = 0; c < channels_; ++c) L[c] += wk * node[c];
    }
  }

  void refill(const Vec3d* towardSky_world, std::size_t count) {
    spectra_.assign(count * channels_, 0.0);
    for (std::size_t d = 0; d < count; ++d) addInterpolated(towardSky_world[d], 1.0, spectra_.data() + d * channels_);
  }

  const GriddedSky& sky_;
  std::size_t channels_;
  std::vector<double> sum_;
  std::vector<Vec3d> directions_;  // of the last call
  std::vector<double> spectra_;    // Ls of those directions once seen twice, [direction · channels + channel]
};

// Index i with v[i] <= x <= v[i+1] and the fraction t of the way, for increasing v; `bins`
// (see makeBins, `scale` bins per unit of x) gives a starting index so that the search is
// O(1) on near-uniform grids: one step at most there, taken without a branch.
std::pair<std::size_t, double> bracket(const std::vector<double>& v, const std::vector<std::uint32_t>& bins, double scale,
                                       double x) {
  if (v.size() == 1 || x <= v.front()) return {0, 0.0};
  if (x >= v.back()) return {v.size() - 2, 1.0};
  std::size_t i = bins[std::min(bins.size() - 1, static_cast<std::size_t>((x - v.front()) * scale))];
  i += static_cast<std::size_t>(i + 2 < v.size() && v[i + 1] <= x);
  while (i + 2 < v.size() && v[i + 1] <= x) ++i;
  return {i, (x - v[i]) / (v[i + 1] - v[i])};
}

// bins[b] = the last node index i ≤ size − 2 with v[i] ≤ the start of bin b.
std::vector<std::uint32_t> makeBins(const std::vector<double>& v) {
  if (v.size() < 2) return {0};
  const std::size_t count = 4 * v.size();
  std::vector<std::uint32_t> bins(count);
  std::size_t i = 0;
  for (std::size_t b = 0; b < count; ++b) {
    const double start = v.front() + (v.back() - v.front()) * b / count;
    while (i + 2 < v.size() && v[i + 1] <= start) ++i;
    bins[b] = static_cast<std::uint32_t>(i);
  }
  return bins;
}

}  // namespace

GriddedSky::GriddedSky(std::vector<double> zenith_rad, std::vector<double> azimuth_rad,
                       std::vector<std::vector<double>> perChannel)
    : SkyRadiance(zenith_rad.empty() ? 2.0 : std::cos(zenith_rad.back()) - 1e-12),
      zenith_rad_(std::move(zenith_rad)), azimuth_rad_(std::move(azimuth_rad)), perChannel_(std::move(perChannel)) {
  for (const auto& spectrum : perChannel_) {
    if (spectrum.size() != perChannel_.front().size()) throw InputError("sky radiance grid: spectra of unequal length");
    flat_.insert(flat_.end(), spectrum.begin(), spectrum.end());
  }
  zenithBins_ = makeBins(zenith_rad_);
  azimuthBins_ = makeBins(azimuth_rad_);
  const auto binScale = [](const std::vector<double>& v, const std::vector<std::uint32_t>& bins) {
    return v.size() < 2 ? 0.0 : static_cast<double>(bins.size()) / (v.back() - v.front());
  };
  zenithBinScale_ = binScale(zenith_rad_, zenithBins_);
  azimuthBinScale_ = binScale(azimuth_rad_, azimuthBins_);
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
  const double zenith = polynomialAcos(d.z);
  double azimuth = polynomialAtan2(d.y, d.x);
  if (azimuth < 0) azimuth += 2 * kPi;
  const auto [iz, tz] = bracket(zenith_rad_, zenithBins_, zenithBinScale_, zenith);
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
      const auto [i, t] = bracket(azimuth_rad_, azimuthBins_, azimuthBinScale_, azimuth);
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
