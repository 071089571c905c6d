// What the background sweeps of the study (and bench_background) compare: a reference
// transport matrix built once — the exact pair sum where the scene is small enough, else
// gathering with many rays — one bounce through any matrix, and how far a field lies
// from a reference field over the whole scene.
#pragma once

#include "core/spectral_field.h"
#include "irradiance/background_irradiance.h"
#include "study/study_context.h"

#include <string>

namespace plenoscene {

// Scenes up to this many facets get the exact pair sum (O(N²) pairs) as reference.
inline constexpr std::size_t kExactReferenceFacets = 60000;

// A transport matrix with what it cost.
struct BackgroundReference {
  std::string method;  // e.g. "exact pair sum", "gathering, K = 4096"
  TransportMatrix matrix;
  double buildSeconds = 0;
  std::uint64_t rays = 0;
};

BackgroundReference buildBackgroundReference(const StudyContext& context);

// The scene's own estimator settings as gathering (accuracy.background.rays and seed).
BackgroundReference buildSceneGathering(const StudyContext& context);

// Bounce 1 through a matrix: the sun part from E_dir and, when E_sky is given, the sky
// part (formula 6), apart; the wall time of the bounce.
struct OneBounce {
  SpectralField sun, sky, total;
  SpectralField stderr_;  // gathering matrices: standard error of the total
  double seconds = 0;
};
OneBounce bounceOnce(const Scene& scene, const TransportMatrix& matrix, const SpectralField& E_dir,
                     const SpectralField* E_sky);

// A field against a reference at one channel, relative to the reference's largest value.
struct FieldError {
  double rms = 0;         // area-weighted RMS of (E − E_ref) / max E_ref, over facets with E_ref > 0
  double total = 0;       // relative error of Σ s·E over the scene
  double meanStderr = 0;  // area-weighted mean of the stated standard error / max E_ref (0 without one)
  double largest = 0;     // max E_ref
};
FieldError errorAgainst(const Scene& scene, const SpectralField& E, const SpectralField& reference,
                        const SpectralField* stderr_, std::size_t channel);

}  // namespace plenoscene
