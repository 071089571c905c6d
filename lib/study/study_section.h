// One sweep's part of the study: its markdown (intro, tables, findings), the CSV files
// holding its rows, and its plots; lib/study/study.cpp writes them into the output folder.
#pragma once

#include "io/plot.h"
#include "study/study_table.h"

#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

// Error against cost on log–log axes (io/plot.h): one line with markers per series and a
// legend. Points with a value ≤ 0 on either axis cannot be drawn and are left out, and so
// is a series with no point left.
struct LogLogPlot {
  std::string file;  // PNG file name, e.g. "sky_below_occluder.png"
  std::string title;
  std::string xLabel;  // with the unit
  std::string yLabel;
  std::vector<PlotSeries> series;
};

struct StudySection {
  std::string title;
  std::string markdown;                                      // plots are appended after it
  std::vector<std::pair<std::string, StudyTable>> csvFiles;  // file name, table
  std::vector<LogLogPlot> plots;
};

}  // namespace plenoscene
