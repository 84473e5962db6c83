#pragma once
// `sphpost check RUN`: the whole output of a run, every gap found (issue 20), not only the
// first: each frame readable, complete (flagged so), finite and after the one before; no
// frame missing from the numbered sequence (nor after the last, when run.log says how many
// there are); every series named in run.log present; every CSV series complete with its time
// never going back; energy.csv with a row for every frame from t = 0.
#include <string>
#include <vector>

namespace sph {

struct RunCheck {
  std::vector<std::string> summary;   // one line per part (frames, each series)
  std::vector<std::string> problems;  // one line per problem, naming the file
  bool ok() const { return problems.empty(); }
};

RunCheck check_run_dir(const std::string& run_dir);

}  // namespace sph
