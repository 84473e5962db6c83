// Comm on MPI_COMM_WORLD (mpi_comm.hpp). Byte messages travel as MPI_BYTE with 64-bit counts
// split into the int counts MPI takes (a rank's share stays far below 2 GiB per message).
#include "parallel/mpi_comm.hpp"

#include <limits>
#include <stdexcept>

#include <mpi.h>

namespace sph {

namespace {
int count_of(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI message above 2 GiB: use more ranks");
  return static_cast<int>(n);
}
}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
}
MpiSession::~MpiSession() { MPI_Finalize(); }

MpiComm::MpiComm() {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

void MpiComm::min(double* a, std::size_t n) const {
  MPI_Allreduce(MPI_IN_PLACE, a, count_of(n), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}
void MpiComm::max(double* a, std::size_t n) const {
  MPI_Allreduce(MPI_IN_PLACE, a, count_of(n), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
void MpiComm::sum(std::int64_t* a, std::size_t n) const {
  MPI_Allreduce(MPI_IN_PLACE, a, count_of(n), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
}

void MpiComm::broadcast(Bytes& b) const {
  std::int64_t n = static_cast<std::int64_t>(b.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  b.resize(static_cast<std::size_t>(n));
  MPI_Bcast(b.data(), count_of(b.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
}

std::vector<Bytes> MpiComm::exchange(std::vector<Bytes> to) const {
  to.resize(static_cast<std::size_t>(size_));
  std::vector<int> sc(size_), rc(size_), sd(size_), rd(size_);
  for (int r = 0; r < size_; ++r) sc[r] = count_of(to[r].size());
  MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, MPI_COMM_WORLD);
  Bytes send, recv;
  std::size_t s = 0, q = 0;
  for (int r = 0; r < size_; ++r) {
    sd[r] = count_of(s);
    rd[r] = count_of(q);
    s += static_cast<std::size_t>(sc[r]);
    q += static_cast<std::size_t>(rc[r]);
  }
  send.reserve(s);
  for (const auto& b : to) send.insert(send.end(), b.begin(), b.end());
  recv.resize(q);
  MPI_Alltoallv(send.data(), sc.data(), sd.data(), MPI_BYTE, recv.data(), rc.data(), rd.data(), MPI_BYTE,
                MPI_COMM_WORLD);
  std::vector<Bytes> from(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r)
    from[r].assign(recv.begin() + rd[r], recv.begin() + rd[r] + rc[r]);
  return from;
}

std::vector<Bytes> MpiComm::gather(Bytes mine) const {
  int n = count_of(mine.size());
  std::vector<int> counts(size_), displ(size_);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  Bytes all;
  if (rank_ == 0) {
    std::size_t t = 0;
    for (int r = 0; r < size_; ++r) {
      displ[r] = count_of(t);
      t += static_cast<std::size_t>(counts[r]);
    }
    all.resize(t);
  }
  MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  std::vector<Bytes> from;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) from.emplace_back(all.begin() + displ[r], all.begin() + displ[r] + counts[r]);
  return from;
}

void MpiComm::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

}  // namespace sph
