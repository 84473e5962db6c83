#pragma once
// The forces on the boundary groups (eq. 8) of a distributed run: each rank's exact sums over its
// own particles (neighbour/pair_loop.hpp), added over the ranks in integers: the same bits as one
// process, on every rank (so that the bodies move alike everywhere).
#include <vector>

#include "core/exact_sum.hpp"
#include "parallel/comm.hpp"

namespace sph {

template <int D>
std::vector<Vec<D>> group_sums_of_all_ranks(const std::vector<ExactVec<D>>& mine, const Comm& comm) {
  Bytes b(mine.size() * D * ExactSum::kBytes);
  for (std::size_t t = 0; t < mine.size(); ++t)
    for (int d = 0; d < D; ++d) mine[t].c[d].put(b.data() + (t * D + d) * ExactSum::kBytes);
  std::vector<Bytes> to(static_cast<std::size_t>(comm.size()), b);
  const std::vector<Bytes> from = comm.exchange(std::move(to));
  std::vector<ExactVec<D>> all(mine.size());
  for (const Bytes& m : from)
    for (std::size_t t = 0; t < mine.size(); ++t)
      for (int d = 0; d < D; ++d) all[t].c[d].add(ExactSum::from(m.data() + (t * D + d) * ExactSum::kBytes));
  std::vector<Vec<D>> out(mine.size());
  for (std::size_t t = 0; t < mine.size(); ++t) out[t] = all[t].value();
  return out;
}

// One exact sum over the ranks (a serial Comm: the sum itself).
inline double sum_of_all_ranks(const ExactSum& mine, const Comm& comm) {
  std::vector<ExactVec<1>> v(1);
  v[0].c[0] = mine;
  return group_sums_of_all_ranks<1>(v, comm)[0][0];
}

}  // namespace sph
