// A remedy for visibility edges in the sky integral (5). A product rule misjudges an
// occluder's silhouette by up to a node spacing, so where geometry hides part of the sky
// its error falls only as N^-1/2 however smooth Ls is. Here the sky is split in two:
//   E_sky = ∫ Ls cos θ dω  −  ∫ (1 − V) Ls cos θ dω.
// The first term, the sky as if nothing blocked it, needs no ray: the Gauss product rule
// n_θ × n_φ (with its fast convergence for smooth Ls; the world horizon across a tilted
// facet stays its edge). The second, the sky that geometry hides, runs over n_θ × n_φ
// cells of equal steps in zenith and azimuth whose corners are traced:
//   - a cell whose corners agree is hidden or not; a hidden one is integrated by 2 × 2
//     Gauss points (no rays: Ls is known there);
//   - a cell whose corners differ holds an edge and is split 2 × 2 at its midpoints,
//     tracing only the new corners, down to `maxDepth` levels;
//   - where a last-level cell's corners still differ, the edge's crossing of each such
//     side is found by `edgeSteps` bisection rays, and the hidden part is the polygon of
//     the hidden corners and the crossings (the edge straight within the cell), with Ls
//     at the cell's centre.
// Rays go where the edge is: a level halves the cells along it, a bisection step the
// uncertainty of each crossing (docs/accuracy.md compares both at equal rays). An open facet gets the Gauss
// rule's value; a feature smaller than a cell that no corner sees is missed, as by any
// rule of that spacing. Nodes differ per facet, so this serves E_sky, not the kept sky
// visibility of formula (13).
#pragma once

#include "core/spectral_field.h"
#include "core/stage_stats.h"
#include "scene/scene.h"
#include "trace/ray_tracer.h"

#include <cstdint>
#include <memory>
#include <string>

namespace plenoscene {

struct AdaptiveSkySettings {
  int zenithCells = 6;    // n_θ over [0, 90°]: cells, and Gauss nodes of the open sky
  int azimuthCells = 30;  // n_φ over [0, 360°)
  int maxDepth = 3;       // 2 × 2 splits of a mixed cell, at most
  int edgeSteps = 4;      // bisection rays per side of a last-level mixed cell

  std::string description() const;  // e.g. "cells 6 x 30, depth 3, 4 edge steps"
};

// E_sky of one facet at a time; holds per-facet scratch, so one integrator per thread.
// The scene and tracer are shared read-only. Throws InputError for settings out of range.
class AdaptiveSkyIntegrator {
 public:
  AdaptiveSkyIntegrator(const Scene& scene, const RayTracer& tracer, const AdaptiveSkySettings& settings);
  ~AdaptiveSkyIntegrator();
  AdaptiveSkyIntegrator(AdaptiveSkyIntegrator&&) noexcept;

  // Writes E_sky (W m-2 nm-1) per channel of facet f into out[0..channels); returns the
  // visibility rays traced.
  std::uint64_t integrate(std::size_t facet, float* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// E_sky on every facet, thread-parallel over facets.
SpectralField computeAdaptiveSkyIrradiance(const Scene& scene, const RayTracer& tracer,
                                           const AdaptiveSkySettings& settings, StageStats& stats, bool showProgress);

}  // namespace plenoscene
