// STL and OBJ readers (mesh_readers.hpp).
#include "mesh_readers.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace leap::body {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& msg) { throw MeshError(name + ": " + msg); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens with their line numbers.
class Tokens {
 public:
  explicit Tokens(const std::string& s) : s_(s) {}
  bool next(std::string_view& tok, int& line) {
    while (pos_ < s_.size() && is_space(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= s_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
    tok = std::string_view(s_).substr(start, pos_ - start);
    line = line_;
    return true;
  }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

bool parse_double(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);  // from_chars takes no leading '+'
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool parse_long(std::string_view t, long& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool equals_nocase(std::string_view a, const char* b) {
  const std::size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return true;
}

void read_binary_stl(const std::string& s, std::uint32_t n, RawMesh& m) {
  m.vertices.reserve(3 * std::size_t(n));
  m.faces.reserve(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* rec = s.data() + 84 + 50 * std::size_t(f) + 12;  // skip the facet normal
    const int base = int(m.vertices.size());
    for (int k = 0; k < 3; ++k) {
      float x[3];
      std::memcpy(x, rec + 12 * k, 12);  // little-endian float32 (x86-64)
      m.vertices.emplace_back(double(x[0]), double(x[1]), double(x[2]));
    }
    m.faces.push_back({base, base + 1, base + 2});
  }
}

void read_ascii_stl(const std::string& s, const std::string& name, RawMesh& m) {
  Tokens t(s);
  std::string_view tok;
  int line = 0, in_facet = 0, facet_line = 0;
  std::vector<Vec3> loop;
  while (t.next(tok, line)) {
    if (equals_nocase(tok, "facet")) {
      if (in_facet) fail(name, "line " + std::to_string(line) + ": a facet starts inside the facet of line " + std::to_string(facet_line));
      in_facet = 1;
      facet_line = line;
      loop.clear();
    } else if (equals_nocase(tok, "vertex")) {
      if (!in_facet) fail(name, "line " + std::to_string(line) + ": a vertex outside a facet");
      double x[3];
      for (double& c : x) {
        std::string_view num;
        if (!t.next(num, line) || !parse_double(num, c))
          fail(name, "line " + std::to_string(line) + ": a vertex needs three numbers");
      }
      if (loop.size() == 3) fail(name, "line " + std::to_string(line) + ": a facet with more than three vertices");
      loop.emplace_back(x[0], x[1], x[2]);
    } else if (equals_nocase(tok, "endfacet")) {
      if (!in_facet) fail(name, "line " + std::to_string(line) + ": endfacet without facet");
      if (loop.size() != 3) fail(name, "line " + std::to_string(facet_line) + ": a facet needs three vertices, it has " + std::to_string(loop.size()));
      const int base = int(m.vertices.size());
      for (const Vec3& v : loop) m.vertices.push_back(v);
      m.faces.push_back({base, base + 1, base + 2});
      in_facet = 0;
    }
    // solid NAME, normal nx ny nz, outer loop, endloop, endsolid: structure only
  }
  if (in_facet) fail(name, "line " + std::to_string(facet_line) + ": the file ends inside a facet");
}

}  // namespace

std::string read_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MeshError(file.string() + ": cannot open it");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw MeshError(file.string() + ": read error");
  return s;
}

RawMesh read_stl(const std::string& s, const std::string& name) {
  RawMesh m;
  if (s.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, s.data() + 80, 4);
    if (s.size() == 84 + 50 * std::uint64_t(n)) {
      read_binary_stl(s, n, m);
      return m;
    }
  }
  std::size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  if (s.size() - i < 5 || !equals_nocase(std::string_view(s).substr(i, 5), "solid"))
    fail(name, "neither binary STL (size 84 + 50 n for n triangles: " + std::to_string(s.size()) +
                   " bytes) nor ASCII STL (starting with \"solid\")");
  read_ascii_stl(s, name, m);
  return m;
}

RawMesh read_obj(const std::string& s, const std::string& name) {
  RawMesh m;
  struct Face {
    int line;
    long a, b, c;  // 1-based (or relative, resolved below) vertex numbers
  };
  std::vector<Face> faces;
  std::size_t pos = 0;
  int line = 0;
  std::vector<long> poly;
  while (pos < s.size()) {
    ++line;
    std::size_t end = s.find('\n', pos);
    if (end == std::string::npos) end = s.size();
    std::string_view l = std::string_view(s).substr(pos, end - pos);
    pos = end + 1;
    if (const std::size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    std::vector<std::string_view> tok;
    for (std::size_t i = 0; i < l.size();) {
      while (i < l.size() && is_space(l[i])) ++i;
      const std::size_t st = i;
      while (i < l.size() && !is_space(l[i])) ++i;
      if (i > st) tok.push_back(l.substr(st, i - st));
    }
    if (tok.empty()) continue;
    const std::string where = "line " + std::to_string(line) + ": ";
    if (tok[0] == "v") {
      if (tok.size() < 4) fail(name, where + "a vertex needs three coordinates");
      double x[3];
      for (int k = 0; k < 3; ++k)
        if (!parse_double(tok[std::size_t(k) + 1], x[k])) fail(name, where + "not a number: " + std::string(tok[std::size_t(k) + 1]));
      if (m.vertices.size() >= std::size_t(std::numeric_limits<int>::max() / 2)) fail(name, where + "too many vertices");
      m.vertices.emplace_back(x[0], x[1], x[2]);
    } else if (tok[0] == "f") {
      if (tok.size() < 4) fail(name, where + "a face needs three vertices");
      poly.clear();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view v = tok[k].substr(0, tok[k].find('/'));  // v, v/t, v//n, v/t/n
        long i = 0;
        if (!parse_long(v, i) || i == 0) fail(name, where + "not a vertex number: " + std::string(tok[k]));
        if (i < 0) {  // relative to the vertices read so far
          if (-i > long(m.vertices.size())) fail(name, where + "vertex " + std::to_string(i) + " before the first vertex");
          i = long(m.vertices.size()) + i + 1;
        }
        poly.push_back(i);
      }
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) faces.push_back({line, poly[0], poly[k], poly[k + 1]});  // a fan
    }
    // vt, vn, o, g, s, usemtl, mtllib, l, p: not part of a closed surface's geometry
  }
  const long nv = long(m.vertices.size());
  m.faces.reserve(faces.size());
  for (const Face& f : faces) {
    for (long i : {f.a, f.b, f.c})
      if (i > nv) fail(name, "line " + std::to_string(f.line) + ": vertex " + std::to_string(i) + " of " + std::to_string(nv));
    m.faces.push_back({int(f.a - 1), int(f.b - 1), int(f.c - 1)});
  }
  return m;
}

}  // namespace leap::body
