#pragma once
// `leap bench`: STREAM triad bandwidth and the fused collide-stream kernel on a periodic box.
#include <string>
#include <vector>

namespace leap::drivers {

struct BenchOptions {
  std::vector<int> sizes{128, 256};
  std::vector<std::string> lattices{"D3Q19", "D3Q27"};
  std::vector<std::string> precisions{"double", "float"};
  std::vector<std::string> collisions{"bgk", "central_moment"};
  std::vector<int> threads{1, 2};
  std::vector<std::string> models{"single-phase", "two-phase"};
  double min_time = 1.0;  // s of timed stepping per configuration
  bool json = false;
};

int run_bench(const BenchOptions& o);

}  // namespace leap::drivers
