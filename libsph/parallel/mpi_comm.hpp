#pragma once
// Comm on MPI_COMM_WORLD (built where Open MPI is found: CMake's SPH_MPI). The process's MPI
// lifetime: MpiSession initialises MPI in main() and finalises it on exit.
#include "parallel/comm.hpp"

namespace sph {

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

class MpiComm : public Comm {
 public:
  MpiComm();
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void min(double* a, std::size_t n) const override;
  void max(double* a, std::size_t n) const override;
  void sum(std::int64_t* a, std::size_t n) const override;
  void broadcast(Bytes& b) const override;
  std::vector<Bytes> exchange(std::vector<Bytes> to) const override;
  std::vector<Bytes> gather(Bytes mine) const override;
  // End every rank at once (an error on one rank that the others cannot see).
  [[noreturn]] static void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace sph
