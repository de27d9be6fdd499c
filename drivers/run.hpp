#pragma once
// `leap run` and `leap check`: a case directory from file to results.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace leap::drivers {

struct RunOptions {
  std::optional<std::filesystem::path> output;  // overrides [output] directory
  std::vector<std::string> overrides;           // --set section.key=value
  std::optional<long> steps;                    // stop after N steps
  std::optional<double> until;                  // stop at this simulated time (s)
  std::optional<std::string> restart;           // continue from a checkpoint: a file, or "latest"
  std::optional<std::string> preset;            // [presets.NAME] of the case file, applied before --set
};

// Exit codes: 0 done, 2 bad input (nothing computed), 3 blow-up (diagnostic and fields written),
// 130 / 143 stopped by SIGINT / SIGTERM (after a checkpoint, where the case can have one).
int run_case(const std::filesystem::path& case_dir, const RunOptions& opt);
int check_case(const std::filesystem::path& case_dir, const std::vector<std::string>& overrides,
               const std::string& preset = "");

}  // namespace leap::drivers
