// Sweep 1 of the study: the sky integral (5) by rule and sample count (the paper's
// Table 1 counts 24, 48, 180, 720, 1620 and more) — the zenith rules of the scene file
// (rectangle, trapezoid, Gauss–Legendre, each × the periodic azimuth rule), the
// Fibonacci lattice, and adaptive refinement at visibility edges
// (irradiance/adaptive_sky_irradiance.h). Each setting runs on every
// facet (its wall time) and is read at the probes, with their true visibility, and at
// the first probe with V = 1 (the smooth integrand of an unoccluded facet). References
// come from the same run: adaptive refinement far finer than any row, checked on another
// cell grid; for V = 1, Gauss 400 × 1600 checked against the rectangle rule.
#pragma once

#include "study/study_context.h"
#include "study/study_section.h"

#include <cstdint>
#include <string>
#include <vector>

namespace plenoscene {

struct SkySweepValue {
  double value = 0;        // E_sky, W m-2 nm-1, at the context's channel
  double error = 0;        // relative to the reference (to the open reference where the reference is 0)
  std::uint64_t rays = 0;  // visibility rays (for V = 1: sky directions evaluated)
};

struct SkySweepRow {
  std::string series;                 // the rule family: one line per series in the plots and the order table
  long samples = 0;                   // nominal count N (base cells for the adaptive rule)
  std::string layout;                 // e.g. "6 x 30", "lattice", "6 x 30, depth 3"
  int zenithNodes = 0;                // n_θ of the product rule or cells; 0 for the lattice
  std::vector<SkySweepValue> probes;  // per probe, true visibility
  SkySweepValue open;                 // first probe, V = 1
  double meanRaysPerFacet = 0;
  double seconds = 0;  // the stage on every facet
};

struct SkyQuadratureSweep {
  std::vector<Probe> probes;
  std::string channelLabel;
  std::vector<double> reference, referenceCheck;  // per probe
  double openReference = 0, openReferenceCheck = 0;
  std::string referenceMethod, checkMethod, openReferenceMethod, openCheckMethod;
  std::vector<SkySweepRow> rows;

  StudySection section() const;
};

SkyQuadratureSweep runSkyQuadratureSweep(const StudyContext& context);

}  // namespace plenoscene
