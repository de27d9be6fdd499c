#pragma once
// The state a solver carries from one step to the next, for checkpoints: one function per class,
// state(StateArchive&), names each array and value once, and the same function writes a checkpoint
// (the archive reads the arrays) or restores one (the archive fills them). So what is saved and what
// is restored cannot drift apart. The HDF5 archive is drivers/checkpoint.cpp.
#include <cstddef>
#include <string>
#include <vector>

namespace leap::lbm {

class StateArchive {
 public:
  virtual ~StateArchive() = default;
  // A fixed-size array: written as is, or filled (a restore throws when the stored size differs).
  virtual void array(const std::string& name, double* data, std::size_t n) = 0;
  virtual void array(const std::string& name, float* data, std::size_t n) = 0;
  // A vector whose size is part of the state (restored with the stored size).
  virtual void vector(const std::string& name, std::vector<double>& v) = 0;
  virtual void value(const std::string& name, long& v) = 0;
  virtual void value(const std::string& name, double& v) = 0;
  virtual bool restoring() const = 0;  // filling the state (a restart), not saving it
  void text(const std::string& name, std::string& s) {
    std::vector<double> codes(s.begin(), s.end());
    vector(name, codes);
    s.assign(codes.begin(), codes.end());
  }
  void flag(const std::string& name, bool& b) {
    long v = b ? 1 : 0;
    value(name, v);
    b = v != 0;
  }
};

}  // namespace leap::lbm
