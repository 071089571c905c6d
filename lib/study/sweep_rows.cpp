#include "study/sweep_rows.h"

#include <cmath>

namespace plenoscene {

double errorAgainstReference(double value, double reference, double fallback) {
  return reference > 0 ? value / reference - 1 : (fallback > 0 ? value / fallback : 0.0);
}

ProbeValues valuesAtProbes(const std::vector<Probe>& probes, const std::function<double(std::size_t facet)>& valueAt,
                           const std::vector<double>& reference, double fallback) {
  ProbeValues v;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    v.value.push_back(valueAt(probes[i].facet));
    v.error.push_back(errorAgainstReference(v.value.back(), reference[i], fallback));
  }
  return v;
}

std::vector<std::string> csvHeadersPerProbe(std::vector<std::string> leading, const std::vector<Probe>& probes,
                                            const std::vector<std::string>& suffixes,
                                            const std::vector<std::string>& trailing) {
  for (const Probe& p : probes) {
    for (const std::string& suffix : suffixes) leading.push_back(p.key + suffix);
  }
  leading.insert(leading.end(), trailing.begin(), trailing.end());
  return leading;
}

std::vector<std::string> shownHeadersPerProbe(std::vector<std::string> leading, const std::vector<Probe>& probes,
                                              const std::string& prefix, const std::string& suffix,
                                              const std::vector<std::string>& trailing) {
  for (const Probe& p : probes) leading.push_back(prefix + p.label + suffix);
  leading.insert(leading.end(), trailing.begin(), trailing.end());
  return leading;
}

void SweepTables::addRow(std::vector<StudyTable::Cell> full, std::vector<StudyTable::Cell> brief) {
  csv.addRow(std::move(full));
  shown.addRow(std::move(brief));
}

std::vector<PlotSeries> probeErrorSeries(const std::vector<Probe>& probes) {
  std::vector<PlotSeries> series;
  for (const Probe& p : probes) series.push_back({"|error| " + p.label, {}});
  return series;
}

void addProbeErrors(std::vector<PlotSeries>& series, double x, const std::vector<double>& errors) {
  for (std::size_t i = 0; i < series.size(); ++i) series[i].points.emplace_back(x, std::abs(errors[i]));
}

}  // namespace plenoscene
