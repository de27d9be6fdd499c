#pragma once
// `leap sweep CASE_DIR --vary KEY=V1,V2,... [--vary ...] [-o OUT] [--set KEY=VALUE ...]
//  [--preset NAME] [--until T | --steps N]`: runs a case for every combination of the varied
//  values,
// one after another, as `leap run` would; tabulates the runs' summaries in OUT/sweep.csv and plots
// their trajectories together (OUT/trajectories.png, like the paper's fig. 12).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compare.hpp"
#include "run.hpp"

namespace leap::drivers {

struct SweepOptions {
  std::filesystem::path case_dir;
  std::vector<std::string> vary;  // KEY=V1,V2,... (TOML values); the first varies slowest
  std::optional<std::filesystem::path> output;  // default CASE_DIR/sweep
  std::vector<std::string> overrides;           // --set section.key=value, for every run
  std::optional<std::string> preset;  // [presets.NAME] of the case file, applied before --set
  std::optional<long> steps;
  std::optional<double> until;
  bool plot = true;  // write OUT/plot_sweep.py and run it (--no-plot: leave both out)
};

// One varied key and its values, each the TOML text of a value.
struct VariedKey {
  std::string key;
  std::vector<std::string> values;
};

// Splits at the commas outside brackets, braces and quoted strings, trimming blanks:
// "[0,3,0],[0,4,0]" -> {"[0,3,0]", "[0,4,0]"}; "1,2,3" -> {"1", "2", "3"}. Throws CaseError on an
// unbalanced bracket or an unterminated string.
std::vector<std::string> split_top_level(const std::string& values);

// "KEY=V1,V2,..." -> the key and its values; each value must parse as TOML. Throws CaseError on a
// missing '=', an empty key, an empty value or a value that is not TOML.
VariedKey parse_vary(const std::string& arg);

// Every combination of the values, the first key varying slowest: {a: 1,2} x {b: x,y} ->
// (1,x), (1,y), (2,x), (2,y). Each combination lists one value per key, in the keys' order.
std::vector<std::vector<std::string>> combinations(const std::vector<VariedKey>& keys);

// The numbers of a JSON object, at dotted keys ("jump.apex_height_m"), nested objects flattened;
// arrays, strings, booleans and nulls left out.
std::map<std::string, double> flatten_numbers(const JsonValue& summary);

// What one run of the sweep left.
struct SweepRun {
  std::string name;                 // run_<k>
  std::vector<std::string> values;  // one per varied key
  int exit_code = 0;
  std::string status;         // summary.json's status, or why there is none
  bool have_summary = false;  // a summary.json written by this run was read
  std::map<std::string, double> numbers;
};

// OUT/sweep.csv: run, the varied keys, exit_code, status, then the union of the runs' numbers in
// sorted key order (empty where a run lacks one). Throws std::runtime_error naming the file when it
// cannot be written.
void write_sweep_csv(const std::filesystem::path& file, const std::vector<VariedKey>& keys,
                     const std::vector<SweepRun>& runs);

// The plotting script written to OUT/plot_sweep.py (python3, numpy, matplotlib with Agg).
const char* sweep_plot_script();

// Runs one case; run_case, or a stand-in in tests.
using CaseRunner = std::function<int(const std::filesystem::path&, const RunOptions&)>;

// The whole command. A failed run is recorded and the next one starts; a run stopped by SIGINT or
// SIGTERM (exit 130 / 143) stops the sweep, with sweep.csv written for the runs so far. Returns 0
// when every run exited 0, 1 otherwise; throws CaseError (exit 2 in main) before any run on a bad
// --vary.
int run_sweep(const SweepOptions& options, std::ostream& out, std::ostream& err,
              const CaseRunner& run = run_case);

}  // namespace leap::drivers
