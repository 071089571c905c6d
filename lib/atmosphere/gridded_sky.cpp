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
// relief) are interpolated only where the sky is visible: their angles first, in one loop
// that the compiler vectorizes, then the bilinear sums.
class GriddedAccumulator final : public SkyAccumulator {
 public:
  explicit GriddedAccumulator(const GriddedSky& sky) : sky_(sky), channels_(sky.channelCount()), sum_(channels_, 0.0) {}

  void addVisible(const Vec3d* towardSky_world, const double* weights, const std::uint8_t* occluded,
                  std::size_t count) override {
    const bool repeated = count == directions_.size() &&
                          (count == 0 || std::memcmp(directions_.data(), towardSky_world, count * sizeof(Vec3d)) == 0);
    if (!repeated) {
      directions_.assign(towardSky_world, towardSky_world + count);
      spectra_.clear();
      const std::size_t n = findAngles(towardSky_world, occluded, count);
      for (std::size_t i = 0; i < n; ++i) addInterpolated(i, weights[visible_[i]], sum_.data());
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
  // World zenith and azimuth of each direction not occluded (all when occluded is null), in
  // order, and its index in visible_; returns how many. zenith_ holds cos θ until the angles' loop.
  std::size_t findAngles(const Vec3d* towardSky_world, const std::uint8_t* occluded, std::size_t count) {
    for (auto* v : {&x_, &y_, &zenith_, &azimuth_}) v->resize(count);
    visible_.resize(count);
    std::size_t n = 0;
    for (std::size_t d = 0; d < count; ++d) {  // compaction without branches
      visible_[n] = static_cast<std::uint32_t>(d);
      x_[n] = towardSky_world[d].x;
      y_[n] = towardSky_world[d].y;
      zenith_[n] = towardSky_world[d].z;
      n += occluded ? !occluded[d] : 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      azimuth_[i] = polynomialAtan2(y_[i], x_[i]);
      zenith_[i] = polynomialAcos(zenith_[i]);
    }
    return n;
  }

  // out[c] += scale · Ls(ω_i, c), bilinear over four node spectra (zero weights included:
  // the four nodes are always valid), summed before `out` is touched.
  void addInterpolated(std::size_t i, double scale, double* out) const {
    const GriddedSky::NodeWeights w = sky_.weightsAt(zenith_[i], azimuth_[i]);
    const double* L = sky_.flatRadiance();
    const double *L0 = L + w.node[0] * channels_, *L1 = L + w.node[1] * channels_, *L2 = L + w.node[2] * channels_,
                 *L3 = L + w.node[3] * channels_;
    const double w0 = scale * w.weight[0], w1 = scale * w.weight[1], w2 = scale * w.weight[2], w3 = scale * w.weight[3];
    for (std::size_t c = 0; c < channels_; ++c) out[c] += (w0 * L0[c] + w1 * L1[c]) + (w2 * L2[c] + w3 * L3[c]);
  }

  void refill(const Vec3d* towardSky_world, std::size_t count) {
    spectra_.assign(count * channels_, 0.0);
    findAngles(towardSky_world, nullptr, count);
    for (std::size_t d = 0; d < count; ++d) addInterpolated(d, 1.0, &spectra_[d * channels_]);
  }

  const GriddedSky& sky_;
  std::size_t channels_;
  std::vector<double> sum_;
  std::vector<Vec3d> directions_;  // of the last call
  std::vector<double> spectra_;    // Ls of those directions once seen twice, [direction · channels + channel]
  std::vector<std::uint32_t> visible_;
  std::vector<double> x_, y_, zenith_, azimuth_;  // of the visible directions
};

// The zenith nodes of a grid found valid.
const std::vector<double>& zenithOfCheckedGrid(const std::vector<double>& zenith_rad,
                                               const std::vector<double>& azimuth_rad,
                                               const std::vector<std::vector<double>>& perChannel) {
  if (zenith_rad.empty() || std::abs(zenith_rad.front()) > 1e-12) {
    throw InputError("sky radiance grid: zenith_deg must start at 0");
  }
  for (std::size_t i = 1; i < zenith_rad.size(); ++i) {
    if (zenith_rad[i] <= zenith_rad[i - 1]) throw InputError("sky radiance grid: zenith_deg must increase");
  }
  if (zenith_rad.back() > kPi + 1e-12) throw InputError("sky radiance grid: zenith_deg must not exceed 180");
  if (azimuth_rad.empty()) throw InputError("sky radiance grid: azimuth_deg is empty");
  for (std::size_t i = 0; i < azimuth_rad.size(); ++i) {
    if (azimuth_rad[i] < 0 || azimuth_rad[i] >= 2 * kPi || (i > 0 && azimuth_rad[i] <= azimuth_rad[i - 1])) {
      throw InputError("sky radiance grid: azimuth_deg must increase within [0, 360)");
    }
  }
  if (perChannel.size() != zenith_rad.size() * azimuth_rad.size()) {
    throw InputError(fmt::format("sky radiance grid: {} zenith × {} azimuth nodes but {} spectra", zenith_rad.size(),
                                 azimuth_rad.size(), perChannel.size()));
  }
  if (perChannel.front().empty()) throw InputError("sky radiance grid: spectra without a channel");
  for (const auto& spectrum : perChannel) {
    if (spectrum.size() != perChannel.front().size()) throw InputError("sky radiance grid: spectra of unequal length");
  }
  return zenith_rad;
}

}  // namespace

GriddedSky::GriddedSky(std::vector<double> zenith_rad, std::vector<double> azimuth_rad,
                       std::vector<std::vector<double>> perChannel)
    : SkyRadiance(zenith_rad.empty() ? 2.0 : std::cos(zenith_rad.back()) - 1e-12),
      zenith_(zenithOfCheckedGrid(zenith_rad, azimuth_rad, perChannel), false), azimuth_(azimuth_rad, true),
      azimuthCount_(static_cast<std::uint32_t>(azimuth_rad.size())), channels_(perChannel.front().size()) {
  for (const auto& spectrum : perChannel) flat_.insert(flat_.end(), spectrum.begin(), spectrum.end());
}

GriddedSky::NodeWeights GriddedSky::interpolationWeights(const Vec3d& d) const {
  return weightsAt(polynomialAcos(d.z), polynomialAtan2(d.y, d.x));
}

std::unique_ptr<SkyAccumulator> GriddedSky::makeAccumulator() const {
  return std::make_unique<GriddedAccumulator>(*this);
}

std::vector<double> GriddedSky::radiance(const Vec3d& d) const {
  std::vector<double> L(channelCount(), 0.0);
  if (!covers(d)) return L;
  const NodeWeights w = interpolationWeights(d);
  for (int k = 0; k < 4; ++k) {
    for (std::size_t c = 0; c < L.size(); ++c) L[c] += w.weight[k] * flat_[w.node[k] * channels_ + c];
  }
  return L;
}

}  // namespace plenoscene
