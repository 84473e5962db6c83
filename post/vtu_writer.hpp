#pragma once
// One frame as a VTK XML unstructured grid (.vtu) for ParaView.
#include <string>

#include "io/frame.hpp"

namespace sph::post {

// Writes `f` as an unstructured grid of VTK_VERTEX cells (one per particle). Points are 3D
// (z = 0 for 2D frames). Point-data arrays: velocity (Float64, 3 components; 0 in z for 2D),
// speed (Float64), density (Float64), pressure (Float64), id (Int64), kind (UInt8: 0 fluid,
// 1 fixed boundary, 2 rigid body), tag (Int32, -1 for fluid); of these, the arrays whose field
// the frame holds (output.fields; velocity and speed need "v"). Field data: tag_names (String,
// the frame's part names, entry k = the name of tag k, e.g. house_roof). Binary appended data, zlib
// compressed. Written to "<path>.tmp" and renamed, so an existing file is complete.
// Throws sph::InputError naming the file if it cannot be written.
void write_vtu(const sph::Frame& f, const std::string& path);

}  // namespace sph::post
