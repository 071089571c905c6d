#include "irradiance/background_irradiance.h"

#include "core/local_frame.h"
#include "core/units.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_transport.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace plenoscene {
namespace {

Vec3d toDouble(const Vec3f& v) { return Vec3d(v.x, v.y, v.z); }

TransportMatrix buildTransport(const Scene& scene, const RayTracer& tracer, StageStats& stats, bool showProgress) {
  const BackgroundSettings& b = scene.background;
  if (b.estimator == BackgroundSettings::Estimator::Exact) {
    return buildExactTransport(scene, tracer, b.nearFieldRatio, stats, showProgress);
  }
  return buildGatheringTransport(scene, tracer, b.raysPerFacet, b.seed, stats, showProgress);
}

double largest(const SpectralField& f, std::size_t channel) {
  double m = 0;
  for (std::size_t t = 0; t < f.facetCount; ++t) m = std::max(m, double(f.at(t, channel)));
  return m;
}

// Largest share of a bounce in any facet's total irradiance, over facets and channels.
double largestShare(const SpectralField& bounce, const SpectralField& total) {
  double share = 0;
  for (std::size_t i = 0; i < bounce.values.size(); ++i) {
    if (total.values[i] > 0) share = std::max(share, double(bounce.values[i]) / total.values[i]);
  }
  return share;
}

// Per channel, q = max over targets of Σ_e w_e·a(source_e)/π, a the source's largest
// albedo: a bounce never exceeds q times the largest value of the bounce before it
// (E_t = Σ w·L_s and L_s <= a·max E/π), so q bounds the operator's ∞-norm.
std::vector<double> contractionFactors(const Scene& scene, const TransportMatrix& matrix) {
  const std::size_t channels = scene.grid.size();
  std::vector<double> q(channels, 0.0), row(channels);
  for (std::size_t t = 0; t < matrix.rows(); ++t) {
    std::fill(row.begin(), row.end(), 0.0);
    for (std::uint64_t e = matrix.rowStart[t]; e < matrix.rowStart[t + 1]; ++e) {
      const ReflectanceModel& model = *scene.materials[scene.facets.material[matrix.source[e]]].reflectance;
      for (std::size_t c = 0; c < channels; ++c) row[c] += matrix.weight[e] * model.largestAlbedo(c) / kPi;
    }
    for (std::size_t c = 0; c < channels; ++c) q[c] = std::max(q[c], row[c]);
  }
  return q;
}

// What all bounces after `latest` can add at most: Σ_k latest·q^k = latest·q/(1 − q).
double residualBound(const SpectralField& latest, const std::vector<double>& q) {
  double bound = 0;
  for (std::size_t c = 0; c < latest.channels(); ++c) {
    const double now = largest(latest, c);
    if (now <= 0) continue;
    bound = std::max(bound, q[c] < 1 ? now * q[c] / (1 - q[c]) : INFINITY);
  }
  return bound;
}

void addInto(SpectralField& sum, const SpectralField& term) {
  for (std::size_t i = 0; i < sum.values.size(); ++i) sum.values[i] += term.values[i];
}

}  // namespace

namespace {

// Radiance of source s toward target t for one term (formula 6 for bounce 1, the same
// with the previous bounce's irradiance after), from the source's reflectance model.
class SourceRadiance {
 public:
  SourceRadiance(const Scene& scene, const std::vector<BounceTerm>& terms) : scene_(scene), terms_(terms) {
    bool allIsotropic = true;
    for (const Material& m : scene.materials) allIsotropic &= m.reflectance->isotropic();
    if (!allIsotropic) return;
    // Every source sends the same radiance in every direction: evaluate it once per source.
    const std::size_t n = scene.facets.size();
    precomputed_.resize(terms.size());
    for (std::size_t k = 0; k < terms.size(); ++k) {
      precomputed_[k] = SpectralField("L", "W m-2 sr-1 nm-1", scene.grid, n);
      tbb::parallel_for(std::size_t{0}, n, [&](std::size_t s) {
        if (!scene.facets.valid[s]) return;
        evaluate(k, s, Vec3d(0, 0, 1), precomputed_[k].row(s));
      });
    }
  }

  // L per channel of term k, source s, toward target t.
  const float* operator()(std::size_t k, std::uint32_t s, std::size_t t, float* scratch) const {
    if (!precomputed_.empty()) return precomputed_[k].row(s);
    const FacetTable& facets = scene_.facets;
    const LocalFrame frame = LocalFrame::fromNormal(toDouble(facets.normal[s]));
    const Vec3d toTarget = (toDouble(facets.centroid_m[t]) - toDouble(facets.centroid_m[s])).normalized();  // (8)
    evaluate(k, s, frame.localFromWorld(toTarget), scratch);
    return scratch;
  }

 private:
  void evaluate(std::size_t k, std::uint32_t s, const Vec3d& toTarget_local, float* L) const {
    const FacetTable& facets = scene_.facets;
    const ReflectanceModel& model = *scene_.materials[facets.material[s]].reflectance;
    const BounceTerm& term = terms_[k];
    if (term.fromSun) {
      const LocalFrame frame = LocalFrame::fromNormal(toDouble(facets.normal[s]));
      model.radianceFromDirectional(term.E_source->row(s), frame.localFromWorld(scene_.sun.towardSun()),
                                    toTarget_local, L);
    } else {
      model.radianceFromDiffuse(term.E_source->row(s), toTarget_local, L);
    }
  }

  const Scene& scene_;
  const std::vector<BounceTerm>& terms_;
  std::vector<SpectralField> precomputed_;
};

}  // namespace

void gatherBounce(const Scene& scene, const TransportMatrix& matrix, const std::vector<BounceTerm>& terms,
                  SpectralField* stderr_out) {
  const std::size_t channels = scene.grid.size();
  const bool withError = stderr_out && matrix.samplesPerRow > 1;
  const SourceRadiance radiance(scene, terms);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, matrix.rows(), 64), [&](const auto& range) {
    std::vector<float> scratch(channels), sampleSum(channels);
    std::vector<double> sum(channels), sumOfSquares(channels);
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      for (const BounceTerm& term : terms) std::fill_n(term.E_out->row(t), channels, 0.f);
      std::fill(sum.begin(), sum.end(), 0.0);
      std::fill(sumOfSquares.begin(), sumOfSquares.end(), 0.0);
      for (std::uint64_t e = matrix.rowStart[t]; e < matrix.rowStart[t + 1]; ++e) {
        const std::uint32_t s = matrix.source[e];
        const float w = matrix.weight[e];
        std::fill(sampleSum.begin(), sampleSum.end(), 0.f);
        for (std::size_t k = 0; k < terms.size(); ++k) {
          const float* L = radiance(k, s, t, scratch.data());
          float* out = terms[k].E_out->row(t);
          for (std::size_t c = 0; c < channels; ++c) {
            out[c] += w * L[c];  // (9)–(12): L_b,i · cos θ_i · Ω_i, summed over i
            sampleSum[c] += L[c];
          }
        }
        if (withError) {
          for (std::size_t c = 0; c < channels; ++c) {
            const double x = double(w) * matrix.samplesPerRow * sampleSum[c];  // one sample of the estimator
            sum[c] += x;
            sumOfSquares[c] += x * x;
          }
        }
      }
      if (withError) {
        const double K = matrix.samplesPerRow;  // rays that missed are samples of value 0
        float* out = stderr_out->row(t);
        for (std::size_t c = 0; c < channels; ++c) {
          const double mean = sum[c] / K;
          const double variance = std::max(0.0, sumOfSquares[c] / K - mean * mean) * K / (K - 1);
          out[c] = static_cast<float>(std::sqrt(variance / K));
        }
      }
    }
  });
}

BackgroundResult computeBackgroundIrradiance(const Scene& scene, const RayTracer& tracer, const SpectralField& E_dir,
                                             const SpectralField& E_sky, bool showProgress) {
  const std::size_t n = scene.facets.size();
  const std::string unit = "W m-2 nm-1";
  BackgroundResult r;
  r.E_bkg_sun = SpectralField("E_bkg_sun", unit, scene.grid, n);
  r.E_bkg_sky = SpectralField("E_bkg_sky", unit, scene.grid, n);
  r.E_bkg = SpectralField("E_bkg", unit, scene.grid, n);
  r.E_bkg_stderr = SpectralField("E_bkg_stderr", unit, scene.grid, n);
  const BackgroundSettings& settings = scene.background;
  if (settings.estimator == BackgroundSettings::Estimator::None) return r;

  r.stages.emplace_back();
  const TransportMatrix matrix = buildTransport(scene, tracer, r.stages.back(), showProgress);
  r.matrixEntries = matrix.entries();
  r.matrixBytes = matrix.bytes();

  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> q = contractionFactors(scene, matrix);
  SpectralField total("E_in", unit, scene.grid, n);  // E_dir + E_sky + bounces so far
  addInto(total, E_dir);
  addInto(total, E_sky);
  SpectralField sun("sun", unit, scene.grid, n), sky("sky", unit, scene.grid, n);
  SpectralField previousSun = E_dir, previousSky = E_sky;
  const int limit = settings.bounces > 0 ? settings.bounces : settings.maxBounces;
  for (int bounce = 1; bounce <= limit; ++bounce) {
    std::vector<BounceTerm> terms{{&previousSun, bounce == 1, &sun}};
    if (settings.skyViaBackground) terms.push_back({&previousSky, false, &sky});
    gatherBounce(scene, matrix, terms, bounce == 1 ? &r.E_bkg_stderr : nullptr);
    SpectralField added = sun;
    addInto(added, sky);
    addInto(r.E_bkg_sun, sun);
    addInto(r.E_bkg_sky, sky);
    addInto(total, added);
    r.bounces = bounce;
    r.lastBounceShare = largestShare(added, total);
    r.residualBound = residualBound(added, q);
    if (settings.bounces == 0 && r.lastBounceShare < settings.tolerance) break;
    std::swap(previousSun, sun);
    std::swap(previousSky, sky);
  }
  r.E_bkg = r.E_bkg_sun;
  r.E_bkg.name = "E_bkg";
  addInto(r.E_bkg, r.E_bkg_sky);
  StageStats bounces;
  bounces.name = "background bounces";
  bounces.method = settings.bounces > 0 ? std::to_string(settings.bounces) + " bounce(s)"
                                        : "auto, tolerance " + std::to_string(settings.tolerance);
  bounces.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.stages.push_back(bounces);
  return r;
}

}  // namespace plenoscene
