#include "toml_reader.hpp"

#include <cmath>
#include <sstream>

namespace leap::drivers {

std::string case_message(const std::string& file, int line, const std::string& where,
                         const std::string& msg) {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ":" << line;
  s << ": " << where << ": " << msg;
  return s.str();
}

Section::Section(const toml::table* t, std::string name, std::string file, int line,
                 const std::set<std::string>* overridden)
    : table_(t), name_(std::move(name)), file_(std::move(file)), line_(line), overridden_(overridden) {}

bool Section::has(const std::string& key) const { return table_ && table_->contains(key); }

int Section::line_of(const std::string& key) const {
  if (!table_) return line_;
  const toml::node* n = table_->get(key);
  return n ? int(n->source().begin.line) : line_;
}

void Section::fail(const std::string& key, const std::string& msg) const {
  if (overridden_ && overridden_->count(name_ + "." + key))
    throw CaseError("--set " + name_ + "." + key + " (overriding " + file_ + "): [" + name_ + "] " + key + ": " + msg);
  std::string file = file_;
  int line = line_;
  if (table_) {
    if (const toml::node* n = table_->get(key)) {
      line = int(n->source().begin.line);
      if (n->source().path && *n->source().path != file_) file = *n->source().path;
    }
  }
  throw CaseError(case_message(file, line, "[" + name_ + "] " + key, msg));
}

std::string Section::origin(const std::string& key) const {
  if (overridden_ && overridden_->count(name_ + "." + key)) return "--set " + name_ + "." + key;
  return file_ + ":" + std::to_string(line_of(key));
}

const toml::node* Section::node(const std::string& key) {
  if (!table_) return nullptr;
  const toml::node* n = table_->get(key);
  if (n) used_.insert(key);
  return n;
}

static std::string fmt_num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

static double as_number(Section& s, const std::string& key, const toml::node* n) {
  if (auto v = n->value_exact<double>()) return *v;
  if (auto v = n->value_exact<int64_t>()) return double(*v);
  std::ostringstream t;
  t << n->type();
  s.fail(key, "expected a number, got " + t.str());
}

std::optional<double> Section::number(const std::string& key, double lo, double hi, bool open_lo,
                                      const char* unit) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const double v = as_number(*this, key, n);
  const bool bad_lo = open_lo ? !(v > lo) : !(v >= lo);
  if (!std::isfinite(v) || bad_lo || !(v <= hi)) {
    std::string range = (open_lo ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) + "]";
    fail(key, "value " + fmt_num(v) + " " + unit + " is outside the allowed range " + range);
  }
  return v;
}

double Section::number(const std::string& key, double def, double lo, double hi, bool open_lo,
                       const char* unit) {
  return number(key, lo, hi, open_lo, unit).value_or(def);
}

double Section::required_number(const std::string& key, double lo, double hi, bool open_lo,
                                const char* unit) {
  auto v = number(key, lo, hi, open_lo, unit);
  if (!v) fail(key, std::string("missing required key (a number") + (*unit ? std::string(", in ") + unit : "") + ")");
  return *v;
}

std::optional<long> Section::integer(const std::string& key, long lo, long hi) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  auto v = n->value_exact<int64_t>();
  if (!v) fail(key, "expected an integer");
  if (*v < lo || *v > hi)
    fail(key, "value " + std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return long(*v);
}

std::optional<std::string> Section::string(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, "expected a string");
  return *v;
}

std::string Section::choice(const std::string& key, const std::vector<std::string>& allowed,
                            const std::string& def) {
  auto v = string(key);
  if (!v) return def;
  for (const auto& a : allowed)
    if (*v == a) return *v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, "\"" + *v + "\" is not one of " + list);
}

std::optional<std::array<double, 3>> Section::vec3(const std::string& key, const char* unit) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(key, std::string("expected an array of three numbers") + (*unit ? std::string(" (") + unit + ")" : ""));
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(std::size_t(i));
    if (auto v = e.value_exact<double>()) out[i] = *v;
    else if (auto w = e.value_exact<int64_t>()) out[i] = double(*w);
    else fail(key, "element " + std::to_string(i) + " is not a number");
    if (!std::isfinite(out[i])) fail(key, "element " + std::to_string(i) + " is not finite");
  }
  return out;
}

std::optional<std::array<long, 3>> Section::ivec3(const std::string& key, long lo, long hi) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(key, "expected an array of three integers");
  std::array<long, 3> out{};
  for (int i = 0; i < 3; ++i) {
    auto v = a->get(std::size_t(i))->value_exact<int64_t>();
    if (!v) fail(key, "element " + std::to_string(i) + " is not an integer");
    if (*v < lo || *v > hi)
      fail(key, "element " + std::to_string(i) + " = " + std::to_string(*v) + " is outside [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out[i] = long(*v);
  }
  return out;
}

std::optional<std::vector<std::string>> Section::strings(const std::string& key,
                                                         const std::vector<std::string>& allowed) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *a) {
    auto v = e.value_exact<std::string>();
    if (!v) fail(key, "expected an array of strings");
    bool ok = false;
    for (const auto& s : allowed) ok = ok || s == *v;
    if (!ok) {
      std::string list;
      for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + ("\"" + s + "\"");
      fail(key, "\"" + *v + "\" is not one of " + list);
    }
    out.push_back(*v);
  }
  return out;
}

Section Section::table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return Section(nullptr, name_ + "." + key, file_, line_);
  const toml::table* t = n->as_table();
  if (!t) fail(key, "expected a table");
  return Section(t, name_ + "." + key, file_, int(t->source().begin.line), overridden_);
}

void Section::check_unused() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (!used_.count(key)) fail(key, "unknown key (see docs/case-format.md for the keys of [" + name_ + "])");
  }
}

namespace {
// Every key of `from` into `into`: tables merged key by key, anything else replaced.
void merge_into(toml::table& into, const toml::table& from) {
  for (const auto& [k, v] : from) {
    toml::table* sub = into[k].as_table();
    if (sub && v.is_table()) merge_into(*sub, *v.as_table());
    else into.insert_or_assign(k, v);
  }
}
}  // namespace

CaseReader::CaseReader(const std::string& path, const std::vector<std::string>& overrides, const std::string& preset)
    : file_(path) {
  try {
    root_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw CaseError(path + ":" + std::to_string(src.begin.line) + ":" + std::to_string(src.begin.column) +
                    ": malformed TOML: " + std::string(e.description()));
  }
  if (const toml::node* ps = root_.get("presets")) {
    const toml::table* t = ps->as_table();
    if (!t) throw CaseError(case_message(file_, int(ps->source().begin.line), "presets", "expected a [presets] table of [presets.NAME] tables"));
    for (const auto& [k, v] : *t)
      if (!v.is_table())
        throw CaseError(case_message(file_, int(v.source().begin.line), "presets." + std::string(k.str()),
                                     "expected a table of keys: [presets." + std::string(k.str()) + "]"));
    if (!preset.empty()) {
      const toml::table* chosen = t->get_as<toml::table>(preset);
      if (!chosen) {
        std::string names;
        for (const auto& [k, v] : *t) names += (names.empty() ? "" : ", ") + std::string(k.str());
        throw CaseError(file_ + ": --preset " + preset + ": no [presets." + preset + "] in the case (it has: " +
                        (names.empty() ? "none" : names) + ")");
      }
      const toml::table copy = *chosen;
      root_.erase("presets");
      merge_into(root_, copy);
    } else {
      root_.erase("presets");
    }
  } else if (!preset.empty()) {
    throw CaseError(file_ + ": --preset " + preset + ": the case has no [presets] table");
  }
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string path_key = o.substr(0, eq);
    if (eq == std::string::npos || path_key.empty())
      throw CaseError("--set " + o + ": expected section.key=value");
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t dot; (dot = path_key.find('.', start)) != std::string::npos; start = dot + 1)
      parts.push_back(path_key.substr(start, dot - start));
    parts.push_back(path_key.substr(start));
    if (parts.size() < 2) throw CaseError("--set " + o + ": expected section.key=value");
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + o.substr(eq + 1), std::string_view("--set " + path_key));
    } catch (const toml::parse_error& e) {
      throw CaseError("--set " + o + ": malformed value: " + std::string(e.description()));
    }
    toml::table* t = &root_;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!t->contains(parts[i])) t->insert(parts[i], toml::table{});
      t = (*t)[parts[i]].as_table();
      if (!t) throw CaseError("--set " + o + ": " + parts[i] + " is not a table");
    }
    overridden_.insert(path_key);
    parsed.get("v")->visit([&](auto& v) { t->insert_or_assign(parts.back(), v); });
  }
}

Section& CaseReader::section(const std::string& name) {
  used_sections_.insert(name);
  const toml::node* n = root_.get(name);
  const toml::table* t = nullptr;
  if (n) {
    t = n->as_table();
    if (!t) throw CaseError(case_message(file_, int(n->source().begin.line), name, "expected a [" + name + "] table"));
  }
  sections_.emplace_back(t, name, file_, t ? int(t->source().begin.line) : 0, &overridden_);
  return sections_.back();
}

void CaseReader::check_unused() {
  for (const auto& s : sections_) s.check_unused();
  for (const auto& [k, v] : root_) {
    const std::string key(k.str());
    if (!used_sections_.count(key)) {
      for (const std::string& o : overridden_)
        if (o.rfind(key + ".", 0) == 0)
          throw CaseError("--set " + o + " (overriding " + file_ + "): " + key + ": unknown section (see docs/case-format.md)");
      throw CaseError(case_message(file_, int(v.source().begin.line), key,
                                   "unknown section or key (see docs/case-format.md)"));
    }
  }
}

}  // namespace leap::drivers
