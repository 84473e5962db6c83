#pragma once
// The ranks of a distributed run (issue 25) as the solver sees them: who am I, how many are we,
// and the few collective operations the slab decomposition needs. One process is the serial
// implementation (every operation the identity); mpi_comm.hpp implements it on MPI. The solver
// and its tests depend on this interface only, so a build without MPI has the same code path.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace sph {

using Bytes = std::vector<std::byte>;

class Comm {
 public:
  virtual ~Comm() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  bool root() const { return rank() == 0; }
  // Element-wise over the ranks, in place (min and max are exact: the same bits in any order).
  virtual void min(double* a, std::size_t n) const {}
  virtual void max(double* a, std::size_t n) const {}
  virtual void sum(std::int64_t* a, std::size_t n) const {}
  // Root's bytes to every rank.
  virtual void broadcast(Bytes& b) const {}
  // to[r]: what this rank sends to rank r; returns from[r], what rank r sent to this one.
  virtual std::vector<Bytes> exchange(std::vector<Bytes> to) const { return to; }
  // Every rank's bytes to root (from[r] on root, empty elsewhere).
  virtual std::vector<Bytes> gather(Bytes mine) const { return {std::move(mine)}; }

  double min(double a) const { this->min(&a, 1); return a; }
  double max(double a) const { this->max(&a, 1); return a; }
  // Root's text (or none), on every rank.
  std::optional<std::string> agree(const std::optional<std::string>& v) const {
    if (size() == 1) return v;
    Bytes b;
    if (v) {
      b.push_back(std::byte{1});
      for (char c : *v) b.push_back(static_cast<std::byte>(c));
    }
    broadcast(b);
    if (b.empty()) return std::nullopt;
    std::string out;
    for (std::size_t i = 1; i < b.size(); ++i) out.push_back(static_cast<char>(b[i]));
    return out;
  }
  // A trivially copyable value of root's, on every rank.
  template <class T>
  T agree(const T& v) const {
    if (size() == 1) return v;
    Bytes b(sizeof(T));
    std::memcpy(b.data(), &v, sizeof(T));
    broadcast(b);
    T out;
    std::memcpy(&out, b.data(), sizeof(T));
    return out;
  }
};

// The process alone (a run without MPI, or an MPI run on one rank).
inline const Comm& serial_comm() {
  static const Comm c;
  return c;
}

}  // namespace sph
