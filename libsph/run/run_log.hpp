#pragma once
// RUN/run.log (never through a symlink: io/output_target.hpp): every line of a run's report, flushed as it goes; echoed on stderr unless quiet
// (say_always() even then, prefixed "sphrun: ").
#include <fstream>
#include <iostream>
#include <string>

#include "io/output_target.hpp"

namespace sph {

class RunLog {
 public:
  // append: go on with the log of a restarted run.
  RunLog(const std::string& path, bool append, bool quiet)
      : out_(open_output_stream(path, append)), quiet_(quiet) {}
  void say(const std::string& s) {
    out_ << s << "\n";
    out_.flush();
    if (!quiet_) std::cerr << s << "\n";
  }
  void say_always(const std::string& s) {
    say(s);
    if (quiet_) std::cerr << "sphrun: " << s << "\n";
  }
  // A line for the log only.
  void note(const std::string& s) {
    out_ << s << "\n";
    out_.flush();
  }

 private:
  std::ofstream out_;
  bool quiet_;
};

}  // namespace sph
