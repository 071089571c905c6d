#include "irradiance/bounce_bounds.h"

#include "core/direction.h"
#include "core/units.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

// Σ_{k ≥ 0} q^k, infinite from q = 1.
double geometricSum(double q) { return q < 1 ? 1 / (1 - q) : std::numeric_limits<double>::infinity(); }

// The bound at (t, c) is first(t, c) + rowFactor(t, c)·later[c]; each facet's against received(t, c).
template <class First>
EffectBound boundOverFacets(std::size_t rows, std::size_t channels, First first, const std::vector<float>& rowFactor,
                            const std::vector<double>& later, const SpectralField& received) {
  tbb::combinable<EffectBound> bound;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows, 1024), [&](const auto& range) {
    EffectBound& b = bound.local();
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      for (std::size_t c = 0; c < channels; ++c) {
        const double factor = rowFactor[t * channels + c];
        const double value = first(t, c) + (factor > 0 ? factor * later[c] : 0.0);
        b.include(value, received.at(t, c));
      }
    }
  });
  EffectBound total;
  bound.combine_each([&](const EffectBound& b) { total.include(b); });
  return total;
}

}  // namespace

double largestRadianceFactor(const ReflectanceModel& model, std::size_t c, bool& rigorous) {
  double largest = model.largestAlbedo(c);
  if (model.isotropic()) return largest;
  rigorous = false;
  for (int i = 0; i < 10; ++i) {
    const Vec3d toIncident = directionFromAngles(radiansFromDegrees(8.5 * i), 0);
    for (int o = 0; o < 12; ++o) {
      for (int a = 0; a < 24; ++a) {
        const Vec3d toOutgoing = directionFromAngles(radiansFromDegrees(7.5 * o), radiansFromDegrees(15.0 * a));
        largest = std::max(largest, model.brf(toIncident, toOutgoing, c));
      }
    }
  }
  return largest;
}

BounceBounds::BounceBounds(const Scene& scene, const TransportMatrix& matrix)
    : scene_(scene), matrix_(matrix), channels_(scene.grid.size()) {
  albedoOverPi_.resize(scene.materials.size() * channels_);
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    for (std::size_t c = 0; c < channels_; ++c) {
      albedoOverPi_[m * channels_ + c] = scene.materials[m].reflectance->largestAlbedo(c) / kPi;
    }
  }
  rowSums(albedoOverPi_, nullptr, rowFactor_);
  q_ = largestPerChannel(rowFactor_);
}

void BounceBounds::rowSums(const std::vector<double>& F, const SpectralField* X, std::vector<float>& out) const {
  out.assign(matrix_.rows() * channels_, 0.f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, matrix_.rows(), 256), [&](const auto& range) {
    std::vector<double> sum(channels_);
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      std::fill(sum.begin(), sum.end(), 0.0);
      for (std::uint64_t e = matrix_.rowStart[t]; e < matrix_.rowStart[t + 1]; ++e) {
        const std::uint32_t s = matrix_.source[e];
        const double* a = F.data() + scene_.facets.material[s] * channels_;
        for (std::size_t c = 0; c < channels_; ++c) sum[c] += matrix_.weightOf(t, e) * a[c] * (X ? X->at(s, c) : 1.f);
      }
      // Rounded up, so that float storage never lowers a bound.
      for (std::size_t c = 0; c < channels_; ++c) {
        out[t * channels_ + c] = std::nextafter(static_cast<float>(sum[c]), std::numeric_limits<float>::infinity());
      }
    }
  });
}

std::vector<double> BounceBounds::largestPerChannel(const std::vector<float>& perRow) const {
  std::vector<double> largest(channels_, 0.0);
  for (std::size_t i = 0; i < perRow.size(); ++i)
    largest[i % channels_] = std::max<double>(largest[i % channels_], perRow[i]);
  return largest;
}

EffectBound BounceBounds::throughBounces(const SpectralField& delta, bool fromSun, bool withDelta,
                                         const SpectralField& received) const {
  bool rigorous = true;
  std::vector<double> factor = albedoOverPi_;
  if (fromSun) {
    for (std::size_t m = 0; m < scene_.materials.size(); ++m) {
      for (std::size_t c = 0; c < channels_; ++c) {
        factor[m * channels_ + c] = largestRadianceFactor(*scene_.materials[m].reflectance, c, rigorous) / kPi;
      }
    }
  }
  std::vector<float> firstBounce;
  rowSums(factor, &delta, firstBounce);
  std::vector<double> later = largestPerChannel(firstBounce);
  for (std::size_t c = 0; c < channels_; ++c) later[c] = later[c] > 0 ? later[c] * geometricSum(q_[c]) : 0.0;
  EffectBound bound = boundOverFacets(
      matrix_.rows(), channels_,
      [&](std::size_t t, std::size_t c) {
        return double(firstBounce[t * channels_ + c]) + (withDelta ? double(delta.at(t, c)) : 0.0);
      },
      rowFactor_, later, received);
  bound.rigorous = rigorous;
  return bound;
}

EffectBound BounceBounds::furtherBounces(const SpectralField& latestSun, const SpectralField& latestSky,
                                         const SpectralField& received) const {
  using Largest = std::vector<double>;
  Largest later = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, latestSun.facetCount, 1024), Largest(channels_, 0.0),
      [&](const auto& range, Largest m) {
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
          for (std::size_t c = 0; c < channels_; ++c)
            m[c] = std::max(m[c], double(latestSun.at(t, c)) + latestSky.at(t, c));
        }
        return m;
      },
      [](Largest a, const Largest& b) {
        for (std::size_t c = 0; c < a.size(); ++c) a[c] = std::max(a[c], b[c]);
        return a;
      });
  for (std::size_t c = 0; c < channels_; ++c) later[c] = later[c] > 0 ? later[c] * geometricSum(q_[c]) : 0.0;
  return boundOverFacets(
      matrix_.rows(), channels_, [](std::size_t, std::size_t) { return 0.0; }, rowFactor_, later, received);
}

}  // namespace plenoscene
