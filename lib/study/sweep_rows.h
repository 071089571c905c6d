// What the sweeps of the study share in building their rows: a value's error against its
// reference, the columns repeated once per probe, the pair of tables every sweep fills row
// by row (every figure for its CSV file, fewer and formatted for people for study.md), and
// one plot series per probe of the error's magnitude.
#pragma once

#include "study/probes.h"
#include "study/study_section.h"
#include "study/study_table.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

// value / reference − 1, or value / fallback where the reference is not positive (0 where
// neither is).
double errorAgainstReference(double value, double reference, double fallback);

// At each probe: `valueAt(facet)` and its error against the probe's reference (against
// `fallback` where that is 0).
struct ProbeValues {
  std::vector<double> value, error;
};
ProbeValues valuesAtProbes(const std::vector<Probe>& probes, const std::function<double(std::size_t facet)>& valueAt,
                           const std::vector<double>& reference, double fallback);

// `leading`, then for every probe its key followed by each suffix, then `trailing`.
std::vector<std::string> csvHeadersPerProbe(std::vector<std::string> leading, const std::vector<Probe>& probes,
                                            const std::vector<std::string>& suffixes,
                                            const std::vector<std::string>& trailing);
// `leading`, then prefix + label + suffix for every probe, then `trailing`.
std::vector<std::string> shownHeadersPerProbe(std::vector<std::string> leading, const std::vector<Probe>& probes,
                                              const std::string& prefix, const std::string& suffix,
                                              const std::vector<std::string>& trailing);

// A sweep's rows twice: every figure (the CSV file) and the columns shown in study.md.
struct SweepTables {
  SweepTables(std::vector<std::string> csvHeaders, std::vector<std::string> shownHeaders)
      : csv(std::move(csvHeaders)), shown(std::move(shownHeaders)) {}
  void addRow(std::vector<StudyTable::Cell> full, std::vector<StudyTable::Cell> brief);

  StudyTable csv, shown;
};

// One series per probe, "|error| <label>", to which each row adds its point.
std::vector<PlotSeries> probeErrorSeries(const std::vector<Probe>& probes);
void addProbeErrors(std::vector<PlotSeries>& series, double x, const std::vector<double>& errors);

}  // namespace plenoscene
