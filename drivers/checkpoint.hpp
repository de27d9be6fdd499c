#pragma once
// Checkpoints: the complete state of a run in one HDF5 file, from which `leap run --restart`
// continues bit for bit (docs/case-format.md, [output]). What a file holds:
//  - /case: what must match the case to restart from it (grid, dx, dt, lattice, precision, model, body);
//  - /run: the run loop's state (step, time, the first diagnostics that summary.json compares with,
//    the snapshots written so far);
//  - /state: the solver's arrays and values (lbm/state.hpp, each solver's state()).
// A checkpoint is written to a temporary file, flushed to disk, then renamed into place, so that a
// crash or a full disk never leaves a partial file under a checkpoint's name, and the last good
// checkpoint stays; the newest `keep` are kept. Before writing, the free space is checked against
// the state's size: HDF5 does not recover from a write that fails half-way (a known limit: a disk
// that fills up during the write itself can still crash the program at its exit, the last good
// checkpoint intact).
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "case_spec.hpp"
#include "model.hpp"
#include "units.hpp"

namespace leap::drivers {

struct CheckpointCase {
  std::string grid, lattice, precision, model, body;
  double dx = 0, dt = 0;
};
CheckpointCase checkpoint_case(const CaseSpec& c, const Units& u, const Model& m);

struct RunLoopState {
  long step = 0;
  double time = 0;
  double mass0 = 0, phase_volume0 = 0;  // the diagnostics at step 0 (summary.json's drifts)
  std::vector<std::pair<long, double>> snapshots;  // (step, time) of the field snapshots written
  std::array<double, 5> pinch_off{0, 0, 0, 0, 0};   // PinchOffDetector::saved()
};

// Writes DIR/checkpoint_<step>.h5 and removes all but the newest `keep`; returns the file. Throws
// std::runtime_error naming the file when a write fails (the temporary file is removed).
std::filesystem::path write_checkpoint(const std::filesystem::path& dir, const CheckpointCase& c, const RunLoopState& r,
                                       Model& m, int keep);

// "latest": the newest complete checkpoint in DIR; otherwise the file itself. Throws CaseError.
std::filesystem::path find_checkpoint(const std::filesystem::path& dir, const std::string& which);

// Restores the model from FILE and returns the run loop's state. Throws CaseError when the file
// does not match the case (naming what differs) or cannot be read.
RunLoopState read_checkpoint(const std::filesystem::path& file, const CheckpointCase& expect, Model& m);

}  // namespace leap::drivers
