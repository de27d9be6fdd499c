#pragma once
// Helpers of the tests that go through case files: a case directory written to the temporary
// directory, and TOML pieces several tests share.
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

}  // namespace leap::tests
