#pragma once
// The XDMF index of a run's frames (issue 24): RUN/frames/series.xdmf, a temporal collection of
// the HDF5 frames (frame.hpp's layout), so that ParaView, VisIt and h5py open the solver's own
// output. Rewritten whole (atomically) after every frame; the part names (the frame's /tags) are
// an Information element "tag_names" (comma-separated, index = tag number). The cells (one
// vertex per particle) come from a side-car, RUN/frames/vertices.h5, as the frames hold none.
#include <cstddef>
#include <string>
#include <vector>

#include "io/frame.hpp"

namespace sph {

// What the index says of one frame file.
struct XdmfFrame {
  std::string file;  // file name, relative to the index's folder
  double time = 0;
  std::size_t n = 0;
  int dim = 0;
  std::vector<std::string> fields;
};

XdmfFrame xdmf_frame(const std::string& file, const FrameView& f);
// The entry of an existing frame file (its attributes and particle count only); InputError if unreadable.
XdmfFrame read_xdmf_frame(const std::string& path);
// The XDMF 3 document of `frames` (in order); `vertices`: the length of the side-car's /vertices.
std::string xdmf_text(const std::vector<XdmfFrame>& frames, const std::vector<std::string>& tag_names,
                      std::size_t vertices);

// The index of the frames in `frames_dir`, kept while a run writes them.
class XdmfIndex {
 public:
  static constexpr const char* kFileName = "series.xdmf";
  // The side-car of the cells: /vertices = 0, 1, ..., n - 1 (int64) for the largest frame's n.
  static constexpr const char* kVertexFile = "vertices.h5";
  // first: frames 0 .. first-1 already there (a restart), read from their files (one missing or
  // unreadable is left out); the index is then rewritten at once (the frames after them are
  // gone). tag_names: the case's part names.
  XdmfIndex(std::string frames_dir, std::int64_t first, std::vector<std::string> tag_names);
  // After frame file `file` (name in frames_dir) was written from `f`: the index rewritten.
  void add(const std::string& file, const FrameView& f);

 private:
  void write();  // the side-car if it is too short, then the index
  std::string dir_;
  std::size_t vertices_ = 0;
  std::vector<XdmfFrame> frames_;
  std::vector<std::string> tags_;
};

}  // namespace sph
