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
  double after_setup = 0;     // of those, allocated once the set-up is done: the output copy, a body's solid field
  double setup_temporaries = 0;  // the set-up's own per-cell arrays (initial fields, the capillary start's solve)
  std::string breakdown;      // "populations 168 + ..." (bytes per cell)
};

StorageEstimate storage_per_cell(const CaseSpec& c);

// The memory a run of the case needs at its peak: the per-cell arrays, the per-cell temporaries of
// the diagnostics (the air's component labels, the phase field masked by the body), and the program
// as it is now (libraries, the case, a body's mesh as read) with its threads.
struct MemoryNeed {
  double cells = 0;
  double per_cell = 0;            // B, storage_per_cell
  double transient_per_cell = 0;  // B, the larger of the diagnostics' and the set-up's temporaries
  double program = 0;             // B, resident before any allocation, and the threads' start
  double boundary = 0;            // B, the boundary links and ghost-cell lists of the walls
  double total = 0;               // B
  std::string text;               // the breakdown, for leap check and leap run
};
MemoryNeed memory_needed(const CaseSpec& c);

// The memory this process may still take: MemAvailable, or less where a cgroup limit says so; 0
// where neither is readable (then nothing is refused).
std::size_t available_bytes();

// Throws CaseError, naming the key that sets the grid, when the case needs more memory than is
// available; the message says what would fit (float storage, a coarser dx).
void check_memory(const CaseSpec& c);

// Resident set size of this process now (VmRSS) and at its peak (VmHWM, set-up included), bytes;
// 0 where /proc is not readable.
std::size_t resident_bytes();
std::size_t peak_resident_bytes();

}  // namespace leap::drivers
