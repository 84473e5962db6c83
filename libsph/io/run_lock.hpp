#pragma once
// The lock a run holds on its output folder: flock on RUN/sphrun.lock, which holds the pid.
// A second sphrun into the same folder is refused naming the holder, so two runs never write
// one folder's CSV rows and frames at once. The kernel drops the lock with the process, also
// on SIGKILL, so a killed run leaves no stale lock (the file stays; only the flock counts).
#include <string>

namespace sph {

class RunLock {
 public:
  // Takes the lock of `run_dir` (which must exist); throws InputError naming the holder's pid
  // when another process holds it, OutputError when the lock file cannot be made.
  explicit RunLock(const std::string& run_dir);
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();  // releases the lock (closing the file)

  static std::string file_name() { return "sphrun.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace sph
