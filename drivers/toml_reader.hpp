#pragma once
// Strict reading of TOML case files: every key that is read is marked, every key that is not
// read is an error, and every error names the file, the line and the key (STYLE 6).
#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace leap::drivers {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats "file:line: [section] key: message".
std::string case_message(const std::string& file, int line, const std::string& where,
                         const std::string& msg);

class Section {
 public:
  Section(const toml::table* t, std::string name, std::string file, int line,
          const std::set<std::string>* overridden = nullptr);

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const;
  int line() const { return line_; }
  int line_of(const std::string& key) const;
  // "file:line" of the key, or "--set section.key" when an override set it.
  std::string origin(const std::string& key) const;
  const std::string& name() const { return name_; }

  // Range: lo <= v <= hi (or strict when open); nullopt if absent.
  std::optional<double> number(const std::string& key, double lo, double hi, bool open_lo = false,
                               const char* unit = "");
  double number(const std::string& key, double def, double lo, double hi, bool open_lo = false,
                const char* unit = "");
  double required_number(const std::string& key, double lo, double hi, bool open_lo = false,
                         const char* unit = "");
  std::optional<long> integer(const std::string& key, long lo, long hi);
  std::optional<std::string> string(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& def);
  std::optional<std::array<double, 3>> vec3(const std::string& key, const char* unit = "");
  std::optional<std::array<long, 3>> ivec3(const std::string& key, long lo, long hi);
  std::optional<std::vector<std::string>> strings(const std::string& key,
                                                  const std::vector<std::string>& allowed);
  // A sub-table (for keys whose value may be a table); marks it used.
  Section table(const std::string& key);
  const toml::node* node(const std::string& key);  // marks used

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;
  void check_unused() const;

 private:
  const toml::table* table_;
  std::string name_, file_;
  int line_;
  std::set<std::string> used_;
  const std::set<std::string>* overridden_;  // "section.key" paths set with --set
};

class CaseReader {
 public:
  // Parses the file; throws CaseError with the line and column of a syntax error. A non-empty
  // preset merges the file's [presets.NAME] table into the case first (its keys as if they were
  // written in their sections), then the --set overrides; the [presets] table itself is not part
  // of the case.
  explicit CaseReader(const std::string& path, const std::vector<std::string>& overrides = {},
                      const std::string& preset = "");
  // The section (possibly absent); keys read through it are marked used.
  Section& section(const std::string& name);
  void check_unused();
  const std::string& file() const { return file_; }

 private:
  toml::table root_;
  std::string file_;
  std::deque<Section> sections_;
  std::set<std::string> used_sections_;
  std::set<std::string> overridden_;
};

}  // namespace leap::drivers
