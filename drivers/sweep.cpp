#include "sweep.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <toml++/toml.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <set>
#include <stdexcept>

#include "toml_reader.hpp"

namespace leap::drivers {

namespace {

// Reads body.csv of the chosen runs (x_m, y_m: the centre of mass) and draws them on one set of
// axes with the free surface y_I (jump.surface_m, where the runs have it), like the paper's
// fig. 12.
constexpr const char* kPlotScript =
    R"py("""Trajectories of the runs of a leap sweep, like the paper's fig. 12.

Usage: plot_sweep.py SWEEP_CSV OUT_PNG [RUN ...]
Plots y_m against x_m from RUN/body.csv next to SWEEP_CSV for each RUN (default: every run of
SWEEP_CSV that has a body.csv), labelled by its varied values, with the free surface y_I
(jump.surface_m) as a horizontal line.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sweep_csv, out_png = sys.argv[1], sys.argv[2]
chosen = set(sys.argv[3:])
base = os.path.dirname(os.path.abspath(sweep_csv))
with open(sweep_csv, newline="") as f:
    reader = csv.reader(f)
    header = next(reader)
    rows = [dict(zip(header, r)) for r in reader]
varied = header[1:header.index("exit_code")]

fig, ax = plt.subplots(figsize=(9, 5))
surfaces = set()
plotted = 0
for row in rows:
    if chosen and row["run"] not in chosen:
        continue
    path = os.path.join(base, row["run"], "body.csv")
    if not os.path.exists(path):
        continue
    with open(path, newline="") as f:
        body = list(csv.DictReader(f))
    if not body:
        continue
    x = np.array([float(r["x_m"]) for r in body])
    y = np.array([float(r["y_m"]) for r in body])
    ax.plot(x, y, label=", ".join(f"{k} = {row[k]}" for k in varied))
    plotted += 1
    if row.get("jump.surface_m"):
        surfaces.add(float(row["jump.surface_m"]))
for k, s in enumerate(sorted(surfaces)):
    ax.axhline(s, color="0.4", linestyle="--", linewidth=0.8, label="surface $y_I$" if k == 0 else None)
ax.set_aspect("equal", adjustable="datalim")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_title("centre of mass of the body")
ax.grid(True, linewidth=0.3)
if plotted:
    ax.legend(fontsize="small")
fig.tight_layout()
fig.savefig(out_png, dpi=150)
print(f"wrote {out_png} ({plotted} trajectories)")
)py";

constexpr const char* kPython = "/usr/bin/python3";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void flatten_into(const JsonValue& v, const std::string& prefix,
                  std::map<std::string, double>& out) {
  for (const auto& [k, m] : v.object) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (m.type == JsonValue::Type::number)
      out[key] = m.number;
    else if (m.type == JsonValue::Type::object)
      flatten_into(m, key, out);
  }
}

// "key=v1, key=v2" for one combination.
std::string describe(const std::vector<VariedKey>& keys, const std::vector<std::string>& values) {
  std::string s;
  for (std::size_t j = 0; j < keys.size(); ++j)
    s += (j ? "  " : "") + keys[j].key + "=" + values[j];
  return s;
}

// The status of a finished run from the summary.json it wrote; a file older than the run's start
// is a previous sweep's and is left out (the margin covers coarse file time stamps).
void read_summary(const std::filesystem::path& dir, std::filesystem::file_time_type started,
                  SweepRun& r) {
  const std::filesystem::path file = dir / "summary.json";
  std::error_code ec;
  const auto written = std::filesystem::last_write_time(file, ec);
  if (ec || written < started - std::chrono::seconds(2)) return;
  try {
    const JsonValue s = read_json_file(file);
    r.have_summary = true;
    r.numbers = flatten_numbers(s);
    if (const JsonValue* st = s.find("status"); st && st->type == JsonValue::Type::string)
      r.status = st->string;
  } catch (const CaseError& e) {
    r.status = std::string("unreadable summary.json: ") + e.what();
  }
}

// Writes and runs the plotting script; a warning, not a failure, when python3 is missing or fails.
void plot(const std::filesystem::path& out_dir, const std::vector<SweepRun>& runs,
          std::ostream& out, std::ostream& err) {
  const std::filesystem::path script = out_dir / "plot_sweep.py";
  {
    std::ofstream f(script);
    f << kPlotScript;
    if (!f) {
      err << "leap sweep: warning: cannot write " << script.string() << ": no plot\n";
      return;
    }
  }
  std::string command = std::string(kPython) + " " + shell_quote(script.string()) + " " +
                        shell_quote((out_dir / "sweep.csv").string()) + " " +
                        shell_quote((out_dir / "trajectories.png").string());
  int chosen = 0;
  for (const SweepRun& r : runs)
    if (r.have_summary) {
      command.append(" ").append(shell_quote(r.name));  // append, not +: GCC 12's -Wrestrict misfires on the + chain
      ++chosen;
    }
  if (chosen == 0) {
    err << "leap sweep: warning: no run wrote a summary.json: no plot\n";
    return;
  }
  if (!std::filesystem::exists(kPython)) {
    err << "leap sweep: warning: " << kPython << " not found: no plot (run " << script.string()
        << " by hand)\n";
    return;
  }
  out << "sweep: " << command << "\n" << std::flush;
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    err << "leap sweep: warning: the plot failed (" << command << "); needs numpy and matplotlib\n";
}

}  // namespace

std::vector<std::string> split_top_level(const std::string& values) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;
  char quote = 0;  // '"' or '\'' inside a TOML string
  for (std::size_t i = 0; i < values.size(); ++i) {
    const char c = values[i];
    if (quote) {
      current += c;
      if (c == '\\' && quote == '"' && i + 1 < values.size())
        current += values[++i];
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;
    else if (c == '[' || c == '{')
      ++depth;
    else if (c == ']' || c == '}')
      --depth;
    if (depth < 0) throw CaseError("--vary: unbalanced '" + std::string(1, c) + "' in " + values);
    if (c == ',' && depth == 0) {
      parts.push_back(trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (quote) throw CaseError("--vary: unterminated string in " + values);
  if (depth != 0) throw CaseError("--vary: unbalanced brackets in " + values);
  parts.push_back(trim(current));
  return parts;
}

VariedKey parse_vary(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos)
    throw CaseError("--vary " + arg + ": expected KEY=V1,V2,... (no '=')");
  VariedKey v{trim(arg.substr(0, eq)), {}};
  if (v.key.empty()) throw CaseError("--vary " + arg + ": empty key");
  if (trim(arg.substr(eq + 1)).empty()) throw CaseError("--vary " + arg + ": no values");
  v.values = split_top_level(arg.substr(eq + 1));
  for (const std::string& value : v.values) {
    if (value.empty()) throw CaseError("--vary " + arg + ": an empty value");
    try {
      (void)toml::parse("value = " + value);
    } catch (const toml::parse_error& e) {
      throw CaseError("--vary " + v.key + ": " + value +
                      " is not a TOML value: " + std::string(e.description()));
    }
  }
  return v;
}

std::vector<std::vector<std::string>> combinations(const std::vector<VariedKey>& keys) {
  std::vector<std::vector<std::string>> out;
  if (keys.empty()) return out;
  for (const VariedKey& k : keys)
    if (k.values.empty()) return out;
  std::vector<std::size_t> index(keys.size(), 0);
  while (true) {
    std::vector<std::string> c;
    for (std::size_t j = 0; j < keys.size(); ++j) c.push_back(keys[j].values[index[j]]);
    out.push_back(std::move(c));
    // An odometer: the last key turns fastest.
    std::size_t j = keys.size();
    while (j > 0 && ++index[j - 1] == keys[j - 1].values.size()) index[--j] = 0;
    if (j == 0) return out;
  }
}

std::map<std::string, double> flatten_numbers(const JsonValue& summary) {
  std::map<std::string, double> out;
  flatten_into(summary, "", out);
  return out;
}

void write_sweep_csv(const std::filesystem::path& file, const std::vector<VariedKey>& keys,
                     const std::vector<SweepRun>& runs) {
  std::set<std::string> columns;
  for (const SweepRun& r : runs)
    for (const auto& [k, v] : r.numbers) columns.insert(k);
  std::ofstream f(file);
  f << "run";
  for (const VariedKey& k : keys) f << "," << csv_field(k.key);
  f << ",exit_code,status";
  for (const std::string& c : columns) f << "," << csv_field(c);
  f << "\n";
  for (const SweepRun& r : runs) {
    f << r.name;
    for (const std::string& v : r.values) f << "," << csv_field(v);
    f << "," << r.exit_code << "," << csv_field(r.status);
    for (const std::string& c : columns) {
      f << ",";
      if (const auto it = r.numbers.find(c); it != r.numbers.end())
        f << fmt::format("{}", it->second);
    }
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

const char* sweep_plot_script() {
  return kPlotScript;
}

int run_sweep(const SweepOptions& o, std::ostream& out, std::ostream& err, const CaseRunner& run) {
  if (o.vary.empty())
    throw CaseError("leap sweep: nothing to vary: give at least one --vary KEY=V1,V2,...");
  std::vector<VariedKey> keys;
  for (const std::string& a : o.vary) {
    VariedKey k = parse_vary(a);
    for (const VariedKey& seen : keys)
      if (seen.key == k.key) throw CaseError("--vary " + k.key + ": the key is varied twice");
    for (const std::string& s : o.overrides)
      if (const auto eq = s.find('='); eq != std::string::npos && trim(s.substr(0, eq)) == k.key)
        throw CaseError("--vary " + k.key + ": the key is also given with --set " + s);
    keys.push_back(std::move(k));
  }
  const std::vector<std::vector<std::string>> combos = combinations(keys);
  const std::filesystem::path out_dir = o.output.value_or(o.case_dir / "sweep");

  out << fmt::format("sweep of {}: {} runs into {}\n", o.case_dir.string(), combos.size(),
                     out_dir.string());
  for (std::size_t k = 0; k < combos.size(); ++k)
    out << fmt::format("  run_{}  {}  -> {}\n", k, describe(keys, combos[k]),
                       (out_dir / fmt::format("run_{}", k)).string());
  out << std::flush;

  std::filesystem::create_directories(out_dir);
  std::vector<SweepRun> runs;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    SweepRun r;
    r.name = fmt::format("run_{}", k);
    r.values = combos[k];
    RunOptions ro;
    ro.output = out_dir / r.name;
    ro.overrides = o.overrides;
    for (std::size_t j = 0; j < keys.size(); ++j)
      ro.overrides.push_back(keys[j].key + "=" + combos[k][j]);
    ro.preset = o.preset;
    ro.steps = o.steps;
    ro.until = o.until;
    out << fmt::format("\nsweep: {} of {}: {}\n", k + 1, combos.size(), describe(keys, combos[k]))
        << std::flush;
    const auto started = std::filesystem::file_time_type::clock::now();
    std::string error;
    try {
      r.exit_code = run(o.case_dir, ro);
    } catch (const CaseError& e) {
      r.exit_code = 2;
      error = e.what();
    } catch (const std::exception& e) {
      r.exit_code = 1;
      error = e.what();
    }
    if (!error.empty()) err << "leap sweep: " << r.name << ": error: " << error << "\n";
    read_summary(*ro.output, started, r);
    if (r.status.empty())
      r.status = !error.empty() ? "error: " + error : r.have_summary ? "done" : "no summary.json";
    out << fmt::format("sweep: {} exit {} ({})\n", r.name, r.exit_code, r.status) << std::flush;
    const bool stopped = r.exit_code == 130 || r.exit_code == 143;
    runs.push_back(std::move(r));
    // SIGINT / SIGTERM stop the run after its checkpoint (run_case): the whole sweep stops too.
    if (stopped && k + 1 < combos.size()) {
      err << fmt::format("leap sweep: stopped by a signal: run_{} to run_{} not started\n", k + 1,
                         combos.size() - 1);
      break;
    }
  }

  write_sweep_csv(out_dir / "sweep.csv", keys, runs);
  out << "\nsweep: wrote " << (out_dir / "sweep.csv").string() << "\n";
  if (o.plot) plot(out_dir, runs, out, err);

  int failed = 0;
  for (const SweepRun& r : runs) failed += r.exit_code != 0;
  out << fmt::format("sweep: {} of {} runs exited 0\n", runs.size() - failed, runs.size());
  return failed ? 1 : 0;
}

}  // namespace leap::drivers
