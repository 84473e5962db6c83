#pragma once
// A sum of doubles that does not depend on the order of its terms: each term is rounded once to a
// fixed point of 2^-80 (below a yoctonewton for a force) and the integers are added exactly. The
// forces on the boundary groups (eq. 8) are summed so: the same bits on any number of threads and
// of MPI ranks, whatever the work sharing. Terms up to 2^46 in magnitude (7e13).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/vec.hpp"

namespace sph {

class ExactSum {
 public:
  static constexpr int kShift = 80;
  void add(double x) {
    if (!(std::abs(x) < 0x1p46)) {  // beyond the range, or NaN: the sum is NaN
      bad_ = true;
      return;
    }
    v_ += static_cast<__int128>(std::ldexp(x, kShift));  // (truncated towards zero: exact above 2^-27)
  }
  void add(const ExactSum& o) {
    v_ += o.v_;
    bad_ = bad_ || o.bad_;
  }
  double value() const { return bad_ ? std::numeric_limits<double>::quiet_NaN() : std::ldexp(static_cast<double>(v_), -kShift); }
  // 17 bytes: the integer and the flag (for a sum across ranks)
  static constexpr std::size_t kBytes = 17;
  void put(std::byte* b) const {
    std::memcpy(b, &v_, 16);
    b[16] = static_cast<std::byte>(bad_);
  }
  static ExactSum from(const std::byte* b) {
    ExactSum s;
    std::memcpy(&s.v_, b, 16);
    s.bad_ = b[16] != std::byte{0};
    return s;
  }

 private:
  __int128 v_ = 0;
  bool bad_ = false;
};

template <int D>
struct ExactVec {
  ExactSum c[D];
  void add(const Vec<D>& v) {
    for (int d = 0; d < D; ++d) c[d].add(v[d]);
  }
  void add(const ExactVec& o) {
    for (int d = 0; d < D; ++d) c[d].add(o.c[d]);
  }
  Vec<D> value() const {
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = c[d].value();
    return v;
  }
};

}  // namespace sph
