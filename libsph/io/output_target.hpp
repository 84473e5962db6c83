#pragma once
// Where a tool may write (issue 20). An output is never one of the tool's inputs, a device or
// other special file, nor an existing file or folder of a kind that is not the tool's own: such
// a target is refused (OutputError naming the path and why), never replaced.
#include <fstream>
#include <string>
#include <vector>

namespace sph {

enum class OutputKind { Hdf5, Csv, Vtu };

// A file output (sphgeom -o, sphpost -o, --preview). `inputs` are files and folders the tool
// reads: the output may be none of the files and lie inside none of the folders.
void check_output_file(const std::string& out, OutputKind kind, const std::vector<std::string>& inputs);

// A folder output (sphpost vtk -o): inside none of `inputs`, and a folder if it exists.
void check_output_folder(const std::string& dir, const std::vector<std::string>& inputs);

// Writes `text` to `path` whole or not at all (path.tmp, then a rename); OutputError naming the
// path and the reason (errno) when it cannot.
void write_text_file(const std::string& path, const std::string& text);

// A stream on a file of the output folder that is not a symlink (one planted there is refused,
// not followed); OutputError with the reason when it cannot be opened.
std::ofstream open_output_stream(const std::string& path, bool append);

// sphrun's output folder: one that does not exist yet (it is created), an empty one, or one
// that holds an earlier sphrun output (run.log or sphrun.lock); never a file, a device, a
// foreign folder, or one whose output files are symlinks. Throws OutputError.
void prepare_run_dir(const std::string& run_dir);

}  // namespace sph
