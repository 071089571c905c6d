// One sweep's part of the study: its markdown (intro, tables, findings), the CSV files
// holding its rows, and its plots; lib/study/study.cpp writes them into the output folder.
#pragma once

#include "study/log_log_plot.h"
#include "study/study_table.h"

#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

struct StudySection {
  std::string title;
  std::string markdown;                                      // plots are appended after it
  std::vector<std::pair<std::string, StudyTable>> csvFiles;  // file name, table
  std::vector<LogLogPlot> plots;
};

}  // namespace plenoscene
