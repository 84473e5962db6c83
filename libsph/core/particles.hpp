#pragma once
// Particles as a structure of arrays. Fluid and boundary particles share the arrays; `kind`
// tells them apart. Boundary particles only exert the repulsive force of eq. (6).
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/vec.hpp"

namespace sph {

enum class Kind : std::uint8_t { Fluid = 0, Boundary = 1, Body = 2 };

// Gather: element i of the result is element idx[i] of a. A permutation reorders; a shorter,
// increasing list of indices compacts (removes the others).
template <class T>
void gather(std::vector<T>& a, const std::vector<std::uint32_t>& idx) {
  std::vector<T> tmp(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) tmp[i] = a[idx[i]];
  a.swap(tmp);
}

template <int D>
struct Particles {
  std::array<std::vector<double>, D> x, v;  // position [m], velocity [m/s]
  std::vector<double> rho, p, m;            // density [kg/m^3], pressure [Pa], mass [kg] (kg/m in 2D)
  std::vector<std::uint8_t> kind;           // Kind
  std::vector<std::int32_t> tag;            // boundary group (index into the case's tag names); -1 for fluid
  std::vector<std::int64_t> id;             // stable id, kept through reorderings

  std::size_t size() const { return rho.size(); }
  Vec<D> pos(std::size_t i) const {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = x[d][i];
    return r;
  }
  Vec<D> vel(std::size_t i) const {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = v[d][i];
    return r;
  }
  void push(const Vec<D>& pos, const Vec<D>& vel, double mass, double density, Kind k, std::int32_t t) {
    for (int d = 0; d < D; ++d) {
      x[d].push_back(pos[d]);
      v[d].push_back(vel[d]);
    }
    rho.push_back(density);
    p.push_back(0.0);
    m.push_back(mass);
    kind.push_back(static_cast<std::uint8_t>(k));
    tag.push_back(t);
    id.push_back(static_cast<std::int64_t>(id.size()));
  }
  std::size_t count(Kind k) const {
    std::size_t n = 0;
    for (auto c : kind) n += (c == static_cast<std::uint8_t>(k));
    return n;
  }
  // f(a) for every array, in a fixed order (what a reorder, an insertion or an exchange between
  // ranks carries).
  template <class F>
  void for_each_array(F&& f) {
    for (int d = 0; d < D; ++d) {
      f(x[d]);
      f(v[d]);
    }
    f(rho); f(p); f(m); f(kind); f(tag); f(id);
  }
  // Insert the particles of q before index at, in every array.
  void insert(std::size_t at, const Particles& q) {
    std::vector<const void*> from;  // q's arrays, in the same order
    const_cast<Particles&>(q).for_each_array([&](auto& b) { from.push_back(&b); });
    std::size_t k = 0;
    for_each_array([&](auto& a) {
      const auto& b = *static_cast<const std::decay_t<decltype(a)>*>(from[k++]);
      a.insert(a.begin() + static_cast<std::ptrdiff_t>(at), b.begin(), b.end());
    });
  }
  // Reorder or compact every array (see gather()).
  void permute(const std::vector<std::uint32_t>& perm) {
    for_each_array([&](auto& a) { gather(a, perm); });
  }
};

}  // namespace sph
