// The fluid's rows for a distributed run's exchange (simulation.hpp, parallel/slab_exchange.hpp):
// a row is one particle's element of every array that follows it, in the order of
// for_each_row_array, as raw bytes (the ranks run the same binary).
#include <cstring>

#include "solver/simulation.hpp"

namespace sph {

template <int D>
std::size_t Simulation<D>::fluid_row_bytes() {
  std::size_t b = 0;
  for_each_row_array([&](auto& a, bool) { b += sizeof(a[0]); });
  return b;
}

template <int D>
void Simulation<D>::pack_fluid(const std::vector<std::uint32_t>& idx, Bytes& out) {
  const std::size_t row = fluid_row_bytes(), at = out.size();
  out.resize(at + row * idx.size());
  std::size_t off = 0;
  for_each_row_array([&](auto& a, bool) {
    constexpr std::size_t e = sizeof(a[0]);
    std::byte* dst = out.data() + at + off;
    for (std::size_t k = 0; k < idx.size(); ++k) std::memcpy(dst + k * row, &a[idx[k]], e);
    off += e;
  });
}

template <int D>
void Simulation<D>::replace_fluid(const std::vector<const std::byte*>& rows, std::vector<std::uint8_t> halo) {
  replace_fluid(std::vector<std::uint32_t>(rows.size(), 0), rows, std::move(halo));
}

template <int D>
void Simulation<D>::replace_fluid(const std::vector<std::uint32_t>& keep, const std::vector<const std::byte*>& rows,
                                  std::vector<std::uint8_t> halo, const std::array<double, D>* origin) {
  const std::size_t n = rows.size(), old = this->nf, tail = this->P.size() - old;
  std::size_t off = 0;
  for_each_row_array([&](auto& a, bool shared) {
    using T = std::decay_t<decltype(a[0])>;
    std::vector<T> b;
    b.reserve(n + (shared ? tail : 0));
    for (std::size_t k = 0; k < n; ++k) {
      if (rows[k]) {
        T v;
        std::memcpy(&v, rows[k] + off, sizeof(T));
        b.push_back(v);
      } else {
        b.push_back(a[keep[k]]);
      }
    }
    if (shared) b.insert(b.end(), a.begin() + static_cast<std::ptrdiff_t>(old), a.end());
    a.swap(b);
    off += sizeof(T);
  });
  this->nstatic = this->nstatic - old + n;
  this->nf = n;
  for (auto& b : xsph_new_) b.resize(n);
  this->halo = std::move(halo);
  build_boundary_grid();
  sort_particles(/*with_rates=*/true, origin);
}

template std::size_t Simulation<2>::fluid_row_bytes();
template std::size_t Simulation<3>::fluid_row_bytes();
template void Simulation<2>::pack_fluid(const std::vector<std::uint32_t>&, Bytes&);
template void Simulation<3>::pack_fluid(const std::vector<std::uint32_t>&, Bytes&);
template void Simulation<2>::replace_fluid(const std::vector<const std::byte*>&, std::vector<std::uint8_t>);
template void Simulation<3>::replace_fluid(const std::vector<const std::byte*>&, std::vector<std::uint8_t>);
template void Simulation<2>::replace_fluid(const std::vector<std::uint32_t>&, const std::vector<const std::byte*>&,
                                           std::vector<std::uint8_t>, const std::array<double, 2>*);
template void Simulation<3>::replace_fluid(const std::vector<std::uint32_t>&, const std::vector<const std::byte*>&,
                                           std::vector<std::uint8_t>, const std::array<double, 3>*);

}  // namespace sph
