#include "compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "toml_reader.hpp"

namespace leap::drivers {

namespace {

// What LEAP measures, by the reference file's quantity name: the dotted key of summary.json and
// the SI unit it is written in. A new comparison is one line here.
struct Measured {
  const char* quantity;
  const char* summary_key;
  const char* unit;
};
constexpr Measured kMeasured[] = {
    {"vertical_velocity_initial", "jump.v_G_initial_m_s", "m/s"},
    {"vertical_velocity_at_tI_plus", "jump.v_G_at_tI_plus_m_s", "m/s"},
    {"pitch_after_reentry", "jump.pitch_after_reentry_deg", "deg"},
    {"time_com_at_surface", "jump.time_at_surface_s", "s"},
    {"time_com_at_yI_plus_0.6", "jump.time_at_tI_plus_s", "s"},
    {"time_com_at_yI_plus_0.8", "jump.time_at_ballistic_s", "s"},
    {"air_drag_force_in_flight", "jump.mean_air_force_N", "N"},
    {"body_mass", "body.mass_kg", "kg"},
    {"body_length", "body.length_m", "m"},
};

// Reference units converted to LEAP's SI unit before the comparison.
struct UnitConversion {
  const char* from;
  const char* to;
  double factor;
};
constexpr UnitConversion kConversions[] = {{"ms", "s", 1e-3}, {"mm", "m", 1e-3}, {"cm", "m", 1e-2}};

// The rows of every jump case, beside those of its own reference case.
constexpr const char* kGenericCase = "dolphin_jump";

class JsonParser {
 public:
  JsonParser(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  JsonValue document() {
    JsonValue v = value();
    skip_space();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& msg) const {
    int line = 1, column = 1;
    for (std::size_t k = 0; k < i_ && k < s_.size(); ++k) {
      if (s_[k] == '\n')
        ++line, column = 1;
      else
        ++column;
    }
    throw CaseError(fmt::format("{}:{}:{}: malformed JSON: {}", file_, line, column, msg));
  }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  bool take(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(fmt::format("expected '{}'", c));
  }
  bool take_word(const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (s_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }

  JsonValue value() {
    skip_space();
    if (i_ >= s_.size()) fail("unexpected end of the text");
    JsonValue v;
    const char c = s_[i_];
    if (c == '{') {
      v.type = JsonValue::Type::object;
      ++i_;
      if (take('}')) return v;
      do {
        skip_space();
        if (i_ >= s_.size() || s_[i_] != '"') fail("expected a member name in double quotes");
        std::string key = string();
        expect(':');
        v.object.emplace_back(std::move(key), value());
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      v.type = JsonValue::Type::array;
      ++i_;
      if (take(']')) return v;
      do v.array.push_back(value());
      while (take(','));
      expect(']');
    } else if (c == '"') {
      v.type = JsonValue::Type::string;
      v.string = string();
    } else if (take_word("true")) {
      v.type = JsonValue::Type::boolean;
      v.boolean = true;
    } else if (take_word("false")) {
      v.type = JsonValue::Type::boolean;
    } else if (take_word("null")) {
      v.type = JsonValue::Type::null;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.type = JsonValue::Type::number;
      v.number = number();
    } else {
      fail(fmt::format("unexpected character '{}'", c));
    }
    return v;
  }

  double number() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                              s_[i_] == '+' || s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E'))
      ++i_;
    double x = 0.0;
    const auto [end, ec] = std::from_chars(s_.data() + start, s_.data() + i_, x);
    if (ec != std::errc() || end != s_.data() + i_) {
      i_ = start;
      fail("malformed number");
    }
    return x;
  }

  // A string at s_[i_] == '"'; \uXXXX escapes (with surrogate pairs) become UTF-8.
  std::string string() {
    std::string out;
    ++i_;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated string");
      const char e = s_[i_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && s_.compare(i_, 2, "\\u") == 0) {
            i_ += 2;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (hex4() - 0xDC00);
          }
          append_utf8(out, cp);
          break;
        }
        default:
          fail(fmt::format("unknown escape '\\{}'", e));
      }
    }
  }
  unsigned hex4() {
    if (i_ + 4 > s_.size()) fail("short \\u escape");
    unsigned cp = 0;
    const auto [end, ec] = std::from_chars(s_.data() + i_, s_.data() + i_ + 4, cp, 16);
    if (ec != std::errc() || end != s_.data() + i_ + 4) fail("malformed \\u escape");
    i_ += 4;
    return cp;
  }
  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  const std::string& s_;
  const std::string& file_;
  std::size_t i_ = 0;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(file.string() + ": cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string number_text(double x) {
  return fmt::format("{:.4g}", x);
}

// A Markdown cell: '|' would end it.
std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

const JsonValue* JsonValue::find(const std::string& key) const {
  if (type != Type::object) return nullptr;
  for (const auto& [k, v] : object)
    if (k == key) return &v;
  return nullptr;
}

const JsonValue* JsonValue::at_path(const std::string& dotted) const {
  const JsonValue* v = this;
  std::size_t start = 0;
  while (v) {
    const std::size_t dot = dotted.find('.', start);
    v = v->find(dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return v;
    start = dot + 1;
  }
  return nullptr;
}

JsonValue parse_json(const std::string& text, const std::string& file) {
  return JsonParser(text, file).document();
}

JsonValue read_json_file(const std::filesystem::path& file) {
  return parse_json(read_text(file), file.string());
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  const std::size_t n = (!line.empty() && line.back() == '\r') ? line.size() - 1 : line.size();
  while (true) {
    std::string field;
    if (i < n && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= n) throw std::invalid_argument("unterminated quoted field");
        if (line[i] == '"') {
          if (i + 1 < n && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += line[i++];
      }
      if (i < n && line[i] != ',') throw std::invalid_argument("text after a closing quote");
    } else {
      while (i < n && line[i] != ',') field += line[i++];
    }
    fields.push_back(std::move(field));
    if (i >= n) return fields;
    ++i;  // the comma
  }
}

std::vector<ReferenceRow> read_reference_csv(std::istream& in, const std::string& file) {
  static const std::vector<std::string> header = {"case", "quantity", "value", "unit", "where"};
  std::vector<ReferenceRow> rows;
  std::string line;
  bool have_header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fail = [&](const std::string& msg) {
      throw CaseError(fmt::format("{}:{}: {}", file, number, msg));
    };
    std::vector<std::string> f;
    try {
      f = split_csv_line(line);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    for (auto& x : f) x = trim(x);
    if (!have_header) {
      if (f != header) fail("expected the header line \"case,quantity,value,unit,where\"");
      have_header = true;
      continue;
    }
    if (f.size() != header.size())
      fail(fmt::format("expected 5 fields (case,quantity,value,unit,where), found {}", f.size()));
    ReferenceRow r{f[0], f[1], 0.0, f[3], f[4], number};
    const auto [end, ec] = std::from_chars(f[2].data(), f[2].data() + f[2].size(), r.value);
    if (f[2].empty() || ec != std::errc() || end != f[2].data() + f[2].size() ||
        !std::isfinite(r.value))
      fail("value \"" + f[2] + "\" is not a number");
    if (r.case_name.empty() || r.quantity.empty()) fail("empty case or quantity");
    rows.push_back(std::move(r));
  }
  if (!have_header) throw CaseError(file + ": no header line \"case,quantity,value,unit,where\"");
  return rows;
}

std::vector<ReferenceRow> read_reference_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw CaseError(file.string() + ": cannot read the file");
  return read_reference_csv(in, file.string());
}

std::optional<double> CompareRow::difference() const {
  if (!leap) return std::nullopt;
  return *leap - reference;
}

std::optional<double> CompareRow::relative_percent() const {
  if (!leap || reference == 0.0) return std::nullopt;
  return 100.0 * (*leap - reference) / std::abs(reference);
}

std::string reference_case(const JsonValue& summary) {
  const JsonValue* v = summary.at_path("jump.reference_case");
  return v && v->type == JsonValue::Type::string ? v->string : std::string();
}

std::vector<CompareRow> compare_rows(const JsonValue& summary,
                                     const std::vector<ReferenceRow>& reference,
                                     const std::string& summary_file,
                                     const std::string& reference_file) {
  const std::string own = reference_case(summary);
  std::vector<CompareRow> rows;
  for (const ReferenceRow& r : reference) {
    if (r.case_name != kGenericCase && (own.empty() || r.case_name != own)) continue;
    CompareRow c{r.quantity, std::nullopt, r.value, r.unit, r.where, "not measured"};
    const auto m = std::find_if(std::begin(kMeasured), std::end(kMeasured),
                                [&](const Measured& x) { return r.quantity == x.quantity; });
    if (m != std::end(kMeasured)) {
      if (r.unit != m->unit) {
        const auto u = std::find_if(std::begin(kConversions), std::end(kConversions),
                                    [&](const UnitConversion& x) {
                                      return r.unit == x.from && std::string(x.to) == m->unit;
                                    });
        if (u == std::end(kConversions))
          throw CaseError(fmt::format("{}:{}: {}: unit \"{}\" cannot be converted to LEAP's \"{}\"",
                                      reference_file, r.line, r.quantity, r.unit, m->unit));
        c.reference = r.value * u->factor;
        c.unit = m->unit;
        c.where += fmt::format(" [given as {:g} {}]", r.value, r.unit);
      }
      const JsonValue* v = summary.at_path(m->summary_key);
      if (!v || v->type == JsonValue::Type::null) {
        c.note = "not reached";
      } else if (v->type == JsonValue::Type::number) {
        c.leap = v->number;
        c.note.clear();
      } else {
        throw CaseError(
            fmt::format("{}: {}: expected a number or null", summary_file, m->summary_key));
      }
    }
    rows.push_back(std::move(c));
  }
  return rows;
}

std::string format_comparison(const std::vector<CompareRow>& rows, bool markdown) {
  std::vector<std::vector<std::string>> cells = {
      {"quantity", "LEAP", "reference", "difference", "relative", "unit", "where"}};
  for (const CompareRow& r : rows) {
    const auto d = r.difference();
    const auto p = r.relative_percent();
    cells.push_back({r.quantity, r.leap ? number_text(*r.leap) : "-",
                     fmt::format("{:g}", r.reference), d ? fmt::format("{:+.4g}", *d) : r.note,
                     p ? fmt::format("{:+.1f}%", *p) : "-", r.unit, r.where});
  }
  std::string out;
  if (markdown) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      for (const std::string& c : cells[k]) out += "| " + markdown_cell(c) + " ";
      out += "|\n";
      if (k == 0) out += "| --- | --- | --- | --- | --- | --- | --- |\n";
    }
    return out;
  }
  std::vector<std::size_t> width(cells[0].size(), 0);
  for (const auto& row : cells)
    for (std::size_t j = 0; j < row.size(); ++j) width[j] = std::max(width[j], row[j].size());
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t j = 0; j < row.size(); ++j)
      line += j + 1 < row.size() ? fmt::format("{:<{}}  ", row[j], width[j]) : row[j];
    out += line + "\n";
  }
  return out;
}

int compare_run(const std::filesystem::path& run_dir, const std::filesystem::path& reference_csv,
                bool markdown, std::ostream& out) {
  const std::filesystem::path summary_file = run_dir / "summary.json";
  const JsonValue summary = read_json_file(summary_file);
  if (summary.type != JsonValue::Type::object)
    throw CaseError(summary_file.string() + ": expected a JSON object");
  const std::vector<ReferenceRow> reference = read_reference_csv(reference_csv);
  const std::vector<CompareRow> rows =
      compare_rows(summary, reference, summary_file.string(), reference_csv.string());
  const JsonValue* name = summary.find("case");
  const JsonValue* status = summary.find("status");
  const std::string own = reference_case(summary);
  out << fmt::format("run {} (case {}, status {}) against {}, rows of {}{}\n\n", run_dir.string(),
                     name && name->type == JsonValue::Type::string ? name->string : "?",
                     status && status->type == JsonValue::Type::string ? status->string : "?",
                     reference_csv.string(), kGenericCase, own.empty() ? "" : " and " + own);
  if (rows.empty()) {
    out << "no reference rows for this run\n";
    return 0;
  }
  out << format_comparison(rows, markdown);
  return 0;
}

}  // namespace leap::drivers
