#pragma once
// The free surface of a frame as a mesh (issue 24): the kernel-interpolated fluid fraction
// C(r) = sum_j (m_j / rho_j) W(|r - r_j|) of the fluid particles (cubic spline at the run's h,
// the definition of sphpost surface, analysis/free_surface.hpp) sampled on an image grid that
// reaches 2h and two cells past the fluid, and contoured at C = 0.5. C is 0 on the grid's border,
// so the surface is closed (3D: triangles; 2D: closed polylines in the plane z = 0).
#include <string>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "io/frame.hpp"

namespace sph::post {

// spacing: of the grid [m], 0 = half the frame's dx. Throws InputError when the frame lacks
// x, kind, rho or mass, or when the grid would exceed max_points.
vtkSmartPointer<vtkPolyData> free_surface_mesh(const sph::Frame& f, double spacing = 0,
                                               double max_points = 2e8);

// Every frame of RUN_DIR as OUT_DIR/frame_NNNNNN.vtp (the surface of free_surface_mesh) and
// OUT_DIR/series.pvd; each file written through a temporary file and renamed. A bad frame
// (InputError naming it) stops the export before its .vtp; series.pvd is written last.
void export_isosurface(const std::string& run_dir, const std::string& out_dir, double spacing = 0);

}  // namespace sph::post
