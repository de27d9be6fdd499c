#pragma once
// `leap compare RUN_DIR REFERENCE.csv [--markdown]`: a run's measured figures (summary.json) next
// to the paper's numbers (a CSV with one row per quantity and the section each comes from). Also
// the small JSON reader that `leap sweep` uses on the same files.
#include <filesystem>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace leap::drivers {

// A parsed JSON value. Objects keep their members in file order.
struct JsonValue {
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;

  // The member named key of an object; nullptr when absent or when this is not an object.
  const JsonValue* find(const std::string& key) const;
  // The value at a dotted path ("jump.apex_height_m"); nullptr when any step is absent.
  const JsonValue* at_path(const std::string& dotted) const;
};

// Parses JSON text (RFC 8259: objects, arrays, numbers, strings, true, false, null). Throws
// CaseError "file:line:column: malformed JSON: ..." where the text is not JSON.
JsonValue parse_json(const std::string& text, const std::string& file);
// Reads and parses a file; CaseError naming the file when it cannot be read.
JsonValue read_json_file(const std::filesystem::path& file);

// One line of a CSV file split into fields: separated by commas; a field in double quotes may hold
// commas, and "" inside it is one quote (RFC 4180). Throws std::invalid_argument on an unterminated
// quote or text after a closing quote.
std::vector<std::string> split_csv_line(const std::string& line);

// One row of the reference file: case,quantity,value,unit,where.
struct ReferenceRow {
  std::string case_name;
  std::string quantity;
  double value = 0.0;
  std::string unit;
  std::string where;  // the section, figure or paper the number comes from
  int line = 0;       // line in the file (1-based)
};

// Lines starting with '#' and blank lines are skipped; the first other line must be the header
// "case,quantity,value,unit,where". Throws CaseError "file:line: ..." on a malformed line.
std::vector<ReferenceRow> read_reference_csv(std::istream& in, const std::string& file);
std::vector<ReferenceRow> read_reference_csv(const std::filesystem::path& file);

// One line of the comparison table.
struct CompareRow {
  std::string quantity;
  std::optional<double> leap;  // the run's value; nullopt: not measured or not reached
  double reference = 0.0;      // in unit (converted to SI where the file gives ms, mm or cm)
  std::string unit;
  std::string where;
  std::string note;  // "not measured", "not reached", or empty when leap has a value

  std::optional<double> difference() const;  // leap - reference
  std::optional<double> relative_percent()
      const;  // 100 (leap - reference) / |reference|, reference != 0
};

// The reference case of a jump run: summary.json's jump.reference_case, or empty.
std::string reference_case(const JsonValue& summary);

// The rows of reference whose case is the run's reference case or the generic "dolphin_jump", in
// file order, with the run's values. Throws CaseError (naming file) where the summary holds a
// non-number for a mapped quantity, or a reference unit that cannot be converted to LEAP's unit
// (naming the reference file's line).
std::vector<CompareRow> compare_rows(const JsonValue& summary,
                                     const std::vector<ReferenceRow>& reference,
                                     const std::string& summary_file = "summary.json",
                                     const std::string& reference_file = "reference");

// Aligned plain text, or a Markdown table.
std::string format_comparison(const std::vector<CompareRow>& rows, bool markdown);

// The whole command: prints the table to out; returns 0. Throws CaseError (exit 2 in main) naming
// the file on a missing or malformed summary.json or reference file.
int compare_run(const std::filesystem::path& run_dir, const std::filesystem::path& reference_csv,
                bool markdown, std::ostream& out);

}  // namespace leap::drivers
