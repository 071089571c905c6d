#include "irradiance/background_irradiance.h"

#include "core/local_frame.h"
#include "core/process_usage.h"
#include "core/units.h"
#include "irradiance/bounce_bounds.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_refinement.h"
#include "irradiance/gathering_transport.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace plenoscene {
namespace {

TransportMatrix buildTransport(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                               const SpectralField& E_sky, StageStats& stats, bool showProgress,
                               const RayFilter* gatheringRays, GatheringErrorSummary& summary) {
  const BackgroundSettings& b = scene.background;
  if (b.estimator == BackgroundSettings::Estimator::Exact) {
    return buildExactTransport(scene, tracer, b.nearFieldRatio, stats, showProgress);
  }
  return buildSceneGatheringTransport(scene, tracer, E_dir, E_sky, gatheringRays, stats, showProgress, summary);
}

// Largest share of a bounce (sun + sky parts) in any facet's total irradiance, over
// facets and channels.
double largestShare(const SpectralField& sun, const SpectralField& sky, const SpectralField& total) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, total.values.size(), 1 << 16), 0.0,
      [&](const auto& range, double share) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          if (total.values[i] > 0) share = std::max(share, double(sun.values[i] + sky.values[i]) / total.values[i]);
        }
        return share;
      },
      [](double a, double b) { return std::max(a, b); });
}

void addInto(SpectralField& sum, const SpectralField& term) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sum.values.size(), 1 << 16), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) sum.values[i] += term.values[i];
  });
}

}  // namespace

namespace {

// Radiance of source s toward target t for one term (formula 6 for bounce 1, the same
// with the previous bounce's irradiance after), from the source's reflectance model.
// Isotropic (Lambertian) sources send the same radiance toward every target: their model
// is evaluated without the direction toward the target.
class SourceRadiance {
 public:
  SourceRadiance(const Scene& scene, const std::vector<BounceTerm>& terms) : scene_(scene), terms_(terms) {
    const FacetTable& facets = scene.facets;
    for (const Material& m : scene.materials) isotropicMaterial_.push_back(m.reflectance->isotropic());
    bool fromSun = false;
    for (const BounceTerm& term : terms) fromSun |= term.fromSun;
    // The sun's direction in each source's frame, once per source rather than per entry.
    if (fromSun) {
      const Vec3d towardSun = scene.sun.towardSun();
      toSun_local_.resize(facets.size());
      tbb::parallel_for(std::size_t{0}, facets.size(), [&](std::size_t s) {
        toSun_local_[s] = LocalFrame::fromNormal(toDouble(facets.normal[s])).localFromWorld(towardSun);
      });
    }
  }

  // Writes L per channel of term k, source s, toward target t into `L`.
  void operator()(std::size_t k, std::uint32_t s, std::size_t t, float* L) const {
    const FacetTable& facets = scene_.facets;
    if (isotropicMaterial_[facets.material[s]]) return evaluate(k, s, Vec3d(0, 0, 1), L);
    const LocalFrame frame = LocalFrame::fromNormal(toDouble(facets.normal[s]));
    evaluate(k, s, frame.localFromWorld((toDouble(facets.centroid_m[t]) - toDouble(facets.centroid_m[s])).normalized()),
             L);  // (8)
  }

 private:
  void evaluate(std::size_t k, std::uint32_t s, const Vec3d& toTarget_local, float* L) const {
    const ReflectanceModel& model = *scene_.materials[scene_.facets.material[s]].reflectance;
    const BounceTerm& term = terms_[k];
    if (term.fromSun) {
      model.radianceFromDirectional(term.E_source->row(s), toSun_local_[s], toTarget_local, L);
    } else {
      model.radianceFromDiffuse(term.E_source->row(s), toTarget_local, L);
    }
  }

  const Scene& scene_;
  const std::vector<BounceTerm>& terms_;
  std::vector<std::uint8_t> isotropicMaterial_;
  std::vector<Vec3d> toSun_local_;
};

// Gathers rows rowAt(0), ..., rowAt(count − 1) of one bounce, in parallel.
template <typename RowAt>
void gatherRows(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                SpectralField* stderr_out, std::size_t count, RowAt rowAt) {
  const std::size_t channels = scene.grid.size();
  const bool withError = stderr_out && !matrix.raysOfRow.empty();
  const SourceRadiance radiance(scene, terms);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 64), [&](const auto& range) {
    std::vector<float> scratch(channels), sampleSum(channels);
    std::vector<double> sum(channels), sumOfSquares(channels);
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t t = rowAt(i);
      for (const BounceTerm& term : terms) std::fill_n(term.E_out->row(t), channels, 0.f);
      std::fill(sum.begin(), sum.end(), 0.0);
      std::fill(sumOfSquares.begin(), sumOfSquares.end(), 0.0);
      const double K = withError ? matrix.raysOfRow[t] : 0;
      for (std::uint64_t e = matrix.rowStart[t]; e < matrix.rowStart[t + 1]; ++e) {
        const std::uint32_t s = matrix.source[e];
        const float w = matrix.weightOf(t, e);
        if (withError) std::fill(sampleSum.begin(), sampleSum.end(), 0.f);
        for (std::size_t k = 0; k < terms.size(); ++k) {
          radiance(k, s, t, scratch.data());
          const float* L = scratch.data();
          float* out = terms[k].E_out->row(t);
          for (std::size_t c = 0; c < channels; ++c) out[c] += w * L[c];  // (9)–(12): L_b,i · cos θ_i · Ω_i, over i
          if (withError) {
            for (std::size_t c = 0; c < channels; ++c) sampleSum[c] += L[c];
          }
        }
        if (withError) {
          for (std::size_t c = 0; c < channels; ++c) {
            const double x = double(w) * K * sampleSum[c];  // one sample of the estimator
            sum[c] += x;
            sumOfSquares[c] += x * x;
          }
        }
      }
      if (!withError || K < 2) continue;
      float* out = stderr_out->row(t);  // rays that hit nothing are samples of value 0
      for (std::size_t c = 0; c < channels; ++c) {
        const double mean = sum[c] / K;
        const double variance = std::max(0.0, sumOfSquares[c] / K - mean * mean) * K / (K - 1);
        out[c] = static_cast<float>(std::sqrt(variance / K));
      }
    }
  });
}

}  // namespace

void gatherBounce(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                  SpectralField* stderr_out, WorkRange targets) {
  const WorkRange rows = targets.clippedTo(matrix.rows());
  gatherRows(scene, matrix, terms, stderr_out, rows.size(), [&](std::size_t i) { return rows.begin + i; });
}

void gatherBounce(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                  SpectralField* stderr_out, const std::vector<std::uint32_t>& rows) {
  gatherRows(scene, matrix, terms, stderr_out, rows.size(), [&](std::size_t i) { return std::size_t{rows[i]}; });
}

BackgroundResult noBackground(const Scene& scene) {
  const std::size_t n = scene.facets.size();
  const std::string unit = "W m-2 nm-1";
  BackgroundResult r;
  r.E_bkg_sun = SpectralField("E_bkg_sun", unit, scene.grid, n);
  r.E_bkg_sky = SpectralField("E_bkg_sky", unit, scene.grid, n);
  r.E_bkg = SpectralField("E_bkg", unit, scene.grid, n);
  r.E_bkg_stderr = SpectralField("E_bkg_stderr", unit, scene.grid, n);
  return r;
}

BackgroundResult computeBackgroundIrradiance(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                                             const SpectralField& E_sky, bool showProgress,
                                             const RayFilter* gatheringRays) {
  const std::size_t n = scene.facets.size();
  const std::string unit = "W m-2 nm-1";
  BackgroundResult r = noBackground(scene);
  const BackgroundSettings& settings = scene.background;
  if (settings.estimator == BackgroundSettings::Estimator::None) return r;

  r.stages.emplace_back();
  const double transportCpu0 = processCpuSeconds();
  TransportMatrix matrix =
      buildTransport(scene, tracer, E_dir, E_sky, r.stages.back(), showProgress, gatheringRays, r.gatheringError);
  r.stages.back().cpuSeconds = processCpuSeconds() - transportCpu0;
  r.stages.back().residentMiB = residentMemory_MiB();
  r.matrixEntries = matrix.entries();
  r.matrixBytes = matrix.bytes();

  const auto start = std::chrono::steady_clock::now();
  const double bouncesCpu0 = processCpuSeconds();
  const BounceBounds bounds(scene, matrix);
  SpectralField total = E_dir;  // E_dir + E_sky + the bounces so far
  addInto(total, E_sky);
  // Sky via background: computed unless forced off, or its bound is below the tolerance.
  const EffectMode skyMode = settings.skyViaBackground ? scene.effects.skyViaBackground : EffectMode::Off;
  r.skyViaBackgroundBound = bounds.skyViaBackground(E_sky, total);
  r.skyViaBackground = skyMode == EffectMode::On ||
                       (skyMode == EffectMode::Auto && !r.skyViaBackgroundBound.below(scene.effects.tolerance));
  // Further bounces: a fixed count; or until the bound on the rest is below the tolerance
  // (auto), none (off), or up to max_bounces (on).
  const EffectMode further = scene.effects.furtherBounces;
  const int limit = settings.bounces > 0 ? settings.bounces : (further == EffectMode::Off ? 1 : settings.maxBounces);
  // Ping-pong buffers: bounce n reads the irradiance of bounce n − 1 and writes its own.
  SpectralField buffers[4] = {{"sun", unit, scene.grid, n},
                              {"sky", unit, scene.grid, n},
                              {"sun", unit, scene.grid, n},
                              {"sky", unit, scene.grid, n}};
  const SpectralField* previousSun = &E_dir;
  const SpectralField* previousSky = &E_sky;
  for (int bounce = 1; bounce <= limit; ++bounce) {
    SpectralField& sun = buffers[2 * (bounce % 2)];
    SpectralField& sky = buffers[2 * (bounce % 2) + 1];
    std::vector<BounceTerm> terms{{previousSun, bounce == 1, &sun}};
    if (r.skyViaBackground) terms.push_back({previousSky, false, &sky});
    gatherBounce(scene, matrix, terms, bounce == 1 ? &r.E_bkg_stderr : nullptr);
    addInto(r.E_bkg_sun, sun);
    addInto(r.E_bkg_sky, sky);
    addInto(total, sun);
    addInto(total, sky);
    r.bounces = bounce;
    r.lastBounceShare = largestShare(sun, sky, total);
    r.furtherBouncesBound = bounds.furtherBounces(sun, sky, total);
    r.residualBound = r.furtherBouncesBound.absolute;
    if (settings.bounces == 0 && further == EffectMode::Auto && r.furtherBouncesBound.below(settings.tolerance)) break;
    if (settings.bounces == 0 && r.furtherBouncesBound.absolute == 0) break;  // nothing more can arrive
    previousSun = &sun;
    previousSky = &sky;
  }
  r.E_bkg = r.E_bkg_sun;
  r.E_bkg.name = "E_bkg";
  addInto(r.E_bkg, r.E_bkg_sky);
  if (settings.estimator == BackgroundSettings::Estimator::Gathering) {
    summariseGatheringError(scene, matrix, relativeGatheringError(scene, r.E_bkg_stderr, E_dir, E_sky, r.E_bkg),
                            r.gatheringError);
  }
  StageStats bounces;
  bounces.name = "background bounces";
  bounces.method = settings.bounces > 0
                       ? std::to_string(settings.bounces) + " bounce(s)"
                       : "further bounces " + nameOf(further) + ", tolerance " + std::to_string(settings.tolerance);
  bounces.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bounces.cpuSeconds = processCpuSeconds() - bouncesCpu0;
  bounces.residentMiB = residentMemory_MiB();
  r.stages.push_back(bounces);
  r.transport = std::move(matrix);
  return r;
}

}  // namespace plenoscene
