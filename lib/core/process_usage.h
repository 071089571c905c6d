// What the process has used so far, for stage reports and benchmarks (Linux): processor
// time of all threads (getrusage) and resident memory (/proc/self/status).
#pragma once

namespace plenoscene {

// User + system processor seconds of every thread of the process since it started.
double processCpuSeconds();

// Resident memory now (VmRSS) and the most it has been (VmHWM), MiB; 0 where unknown.
double residentMemory_MiB();
double peakResidentMemory_MiB();

// Starts the peak (VmHWM) afresh from the current resident memory (Linux ≥ 4.0:
// /proc/self/clear_refs); returns false where that is not possible.
bool resetPeakResidentMemory();

}  // namespace plenoscene
