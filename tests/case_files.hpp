#pragma once
// Helpers of the tests that go through case files: a case directory written to the temporary
// directory, and TOML pieces several tests share.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace leap::tests {

// TMPDIR/leap_<group>_<name>/case.toml with the given text; returns the directory.
inline std::filesystem::path write_case(const std::string& group, const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("leap_" + group + "_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  return dir;
}

// D3Q27 in a box periodic on all six faces.
inline const std::string kPeriodicD3Q27 = R"([lattice]
velocity_set = "D3Q27"
[boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "periodic"
y_max = "periodic"
z_min = "periodic"
z_max = "periodic"
)";

// The three numbers of "key": [a, b, c] in summary JSON text. (Plain parsing: std::regex here tripped
// a false -Wmaybe-uninitialized of GCC 12 in the sanitizer build.)
inline std::array<double, 3> json_vec(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": [";
  const std::size_t p = json.find(tag);
  EXPECT_NE(p, std::string::npos) << key << " in " << json;
  std::array<double, 3> v{0, 0, 0};
  if (p == std::string::npos) return v;
  const char* c = json.c_str() + p + tag.size();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    v[std::size_t(k)] = std::strtod(c, &end);
    c = end + (k < 2 ? 2 : 0);  // skip ", "
  }
  return v;
}

}  // namespace leap::tests
