#pragma once
// The reorder of the fluid arrays after a cell sort (SortedCells::order(), moved()): a[q] =
// a[order[q]] for the moved positions q only, through a buffer of kSlot bytes per moved
// position, by every thread of one parallel region on the positions [lo, hi) of its share of the
// static fluid loops (whose data are in its cache): gather() into the buffer, then put_back().
// Where a source order[q] lies in another thread's share (gather() says so, for the first array),
// a barrier between the two keeps it from being overwritten before it is read; the put-back needs
// none, since the next array's gather writes only the parts of the buffer the calling thread has
// already put back. Most steps no source crosses a share (particles that change places do so
// within a few positions), and then no thread waits for another.
// The buffer is two parts, which the caller lends (arrays that hold nothing during the sort),
// element k at byte kSlot k whatever its type, so that float and double arrays share the bytes.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbour/sorted_cells.hpp"

namespace sph {

template <int D>
class CellReorder {
 public:
  static constexpr std::size_t kSlot = 8;  // bytes per element in the buffer, whatever its type
  struct Buffer {
    std::array<std::byte*, 2> part{};
    std::size_t half = 0;  // slots in the first part
  };

  // The buffer for `moved` slots: the two lent parts of `lent_bytes` each, or scratch where they
  // cannot hold every moved slot.
  Buffer buffer(std::size_t moved, std::byte* lent0, std::byte* lent1, std::size_t lent_bytes) {
    const std::size_t half = lent_bytes / kSlot;
    if (moved <= 2 * half) return {{lent0, lent1}, half};
    if (scratch_.size() < moved * kSlot) scratch_.resize(moved * kSlot);
    return {{scratch_.data(), nullptr}, moved};
  }

  // Into the buffer; true when a source lies outside [lo, hi).
  template <class T>
  static bool gather(const SortedCells<D>& g, const Buffer& buf, const std::vector<T>& a, std::size_t lo,
                     std::size_t hi) {
    static_assert(kSlot % sizeof(T) == 0);
    constexpr std::size_t stride = kSlot / sizeof(T);
    const T* const src = a.data();
    const std::uint32_t* const o = g.order().data();
    bool outside = false;
    for_each_moved<T>(g, buf, lo, hi, [&](std::size_t q0, std::size_t q1, T* t) {
      for (std::size_t q = q0; q < q1; ++q) {
        outside |= o[q] < lo || o[q] >= hi;
        t[stride * (q - q0)] = src[o[q]];
      }
    });
    return outside;
  }
  template <class T>
  static void put_back(const SortedCells<D>& g, const Buffer& buf, std::vector<T>& a, std::size_t lo, std::size_t hi) {
    constexpr std::size_t stride = kSlot / sizeof(T);
    T* const dst = a.data();
    for_each_moved<T>(g, buf, lo, hi, [&](std::size_t q0, std::size_t q1, const T* t) {
      for (std::size_t q = q0; q < q1; ++q) dst[q] = t[stride * (q - q0)];
    });
  }
  // Both, with the barrier between them when a source crosses the shares.
  template <class T>
  static void reorder(const SortedCells<D>& g, const Buffer& buf, std::vector<T>& a, std::size_t lo, std::size_t hi,
                      bool crossing) {
    gather(g, buf, a, lo, hi);
    if (crossing) {
#pragma omp barrier
    }
    put_back(g, buf, a, lo, hi);
  }

  std::size_t memory_bytes() const { return scratch_.capacity(); }

 private:
  // f(q0, q1, t) for the moved positions [q0, q1) in [lo, hi) whose slots lie in one part of the
  // buffer, t pointing at the slot of q0 (as T, kSlot bytes apart).
  template <class T, class F>
  static void for_each_moved(const SortedCells<D>& g, const Buffer& buf, std::size_t lo, std::size_t hi, F&& f) {
    constexpr std::size_t stride = kSlot / sizeof(T);
    T* const part0 = reinterpret_cast<T*>(buf.part[0]);
    T* const part1 = reinterpret_cast<T*>(buf.part[1]);
    const std::size_t half = buf.half;
    const auto& runs = g.moved();
    const std::size_t* off = g.moved_offset().data();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::size_t b = std::max<std::size_t>(runs[k].begin, lo), e = std::min<std::size_t>(runs[k].end, hi);
      if (b >= e) continue;
      const std::size_t s = off[k] + (b - runs[k].begin);  // slot of b
      const std::size_t split = s < half ? std::min(e, b + (half - s)) : b;  // first q in the second part
      if (b < split) f(b, split, part0 + stride * s);
      if (split < e) f(split, e, part1 + stride * (s + (split - b) - half));
    }
  }

  std::vector<std::byte> scratch_;
};

}  // namespace sph
