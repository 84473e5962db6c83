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
  // Insert the particles of q before index at, in every array.
  void insert(std::size_t at, const Particles& q) {
    auto put = [&](auto& a, const auto& b) { a.insert(a.begin() + static_cast<std::ptrdiff_t>(at), b.begin(), b.end()); };
    for (int d = 0; d < D; ++d) {
      put(x[d], q.x[d]);
      put(v[d], q.v[d]);
    }
    put(rho, q.rho); put(p, q.p); put(m, q.m); put(kind, q.kind); put(tag, q.tag); put(id, q.id);
  }
  // Reorder or compact every array (see gather()).
  void permute(const std::vector<std::uint32_t>& perm) {
    for (int d = 0; d < D; ++d) {
      gather(x[d], perm);
      gather(v[d], perm);
    }
    gather(rho, perm); gather(p, perm); gather(m, perm); gather(kind, perm); gather(tag, perm); gather(id, perm);
  }
};

}  // namespace sph
