#pragma once
// The files of an sphrun output directory that a run writes: frames/, checkpoints/, monitors/,
// energy.csv, bodies.csv (run.log aside). A fresh start deletes those of an earlier run, so they
// never mix with the new one's; a restart deletes the frames written after its checkpoint.
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

std::vector<std::string> run_outputs(const std::string& run_dir);  // the paths above
void remove_run_outputs(const std::string& run_dir);
// Delete frames/frame_N.h5 for N >= first, and any "<name>.tmp" of an interrupted write.
void remove_frames_from(const std::string& run_dir, std::int64_t first);

// The CSV series of a run, named in run.log so that `sphpost check` finds one that is missing:
// the line sphrun writes ("series: energy.csv monitors/gauge.csv"), and the files named by the
// last such line of RUN/run.log (empty when there is none).
std::string series_line(const std::vector<std::string>& files);
std::vector<std::string> series_in_log(const std::string& run_dir);
// "" when `file` (relative to the run directory) is a name sphrun gives a series: energy.csv,
// bodies.csv or monitors/NAME.csv with NAME a valid name; else why not (a checkpoint's names
// are checked with it before a restart cuts any file).
std::string series_file_problem(const std::string& file);

}  // namespace sph
