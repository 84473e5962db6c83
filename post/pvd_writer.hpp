#pragma once
// A ParaView collection (.pvd): the time series of the per-frame .vtu files.
#include <string>
#include <utility>
#include <vector>

namespace sph::post {

// Writes a .pvd listing (time, file) pairs in the given order, one DataSet each. File names
// are stored relative to the directory of `path` (absolute names are made relative to it),
// so the series can be moved as a whole. Written to "<path>.tmp" and renamed.
// Throws sph::InputError naming the file if it cannot be written.
void write_pvd(const std::vector<std::pair<double, std::string>>& time_file, const std::string& path);

}  // namespace sph::post
