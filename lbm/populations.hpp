#pragma once
// One population array per lattice, streamed in place with the AA pattern (Bailey et al. 2009,
// ICPP "Accelerating lattice Boltzmann fluid flow simulations using graphics processors"):
//  even step: read f_i from the cell's own slot i, collide, write back into slot opp(i);
//  odd step:  read f_i from slot opp(i) of the upstream cell x - c_i, collide, write into slot i
//             of the downstream cell x + c_i.
// After an odd step the array is in natural order (slot i of x holds the f_i arriving at x).
// Storage is structure of arrays over the padded block: slot i at data()[i * padded_cells()].
#include <cstddef>
#include <memory>

#include "block.hpp"
#include "state.hpp"

namespace leap::lbm {

template <class D, class T>
class Populations {
 public:
  explicit Populations(const Block& b)
      : block_(b), n_(b.padded_cells()), data_(new T[std::size_t(D::Q) * n_]) {
    // First touch in the kernels' schedule, so pages land on the thread that streams them.
    const std::ptrdiff_t planes = b.nz + 2, plane = b.sxy();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t z = 0; z < planes; ++z)
      for (int i = 0; i < D::Q; ++i)
        for (std::ptrdiff_t k = 0; k < plane; ++k) data_[std::size_t(i) * n_ + std::size_t(z * plane + k)] = T(0);
  }

  const Block& block() const { return block_; }
  std::size_t stride() const { return n_; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& at(int slot, std::size_t cell) { return data_[std::size_t(slot) * n_ + cell]; }
  T at(int slot, std::size_t cell) const { return data_[std::size_t(slot) * n_ + cell]; }

  // True when the next step is odd (the array holds post-collision values in reversed slots).
  bool odd_next() const { return odd_next_; }
  void flip() { odd_next_ = !odd_next_; }
  // The whole padded array (ghost slots included: an even step's incoming values sit there) and
  // the step parity.
  void state(StateArchive& a, const std::string& name) {
    a.array(name, data_.get(), std::size_t(D::Q) * n_);
    a.flag(name + "_odd_next", odd_next_);
  }

 private:
  Block block_;
  std::size_t n_;
  std::unique_ptr<T[]> data_;
  bool odd_next_ = false;
};

}  // namespace leap::lbm
