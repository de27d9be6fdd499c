#pragma once
// Memory per cell: what a case's solver keeps resident (an estimate from the arrays it allocates,
// printed by `leap check` and `leap run` before any compute) and what a run used (the peak resident
// set size, printed when it ends).
#include <cstddef>
#include <string>

#include "case_spec.hpp"

namespace leap::drivers {

struct StorageEstimate {
  double bytes_per_cell = 0;  // all per-cell arrays of the solver and the run loop
  std::string breakdown;      // "populations 168 + ..." (bytes per cell)
};

StorageEstimate storage_per_cell(const CaseSpec& c);

// Resident set size of this process now (VmRSS) and at its peak (VmHWM, set-up included), bytes;
// 0 where /proc is not readable.
std::size_t resident_bytes();
std::size_t peak_resident_bytes();

}  // namespace leap::drivers
