# sphpostlib: ParaView output (VTU per frame, PVD series, free-surface VTP series) for sphpost.
find_package(VTK 9 COMPONENTS CommonCore CommonDataModel IOXML FiltersCore QUIET)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "SPH_WITH_VTK is ON but VTK 9 (CommonCore CommonDataModel IOXML FiltersCore) was not found: "
                      "install libvtk9-dev or configure with -DSPH_WITH_VTK=OFF")
endif()

add_library(sphpostlib STATIC vtu_writer.cpp pvd_writer.cpp frame_series.cpp isosurface.cpp)
target_include_directories(sphpostlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# VTK is PUBLIC so that tests can read the files back with VTK's own readers.
target_link_libraries(sphpostlib PUBLIC sph VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore)
vtk_module_autoinit(TARGETS sphpostlib MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore)

# tests/CMakeLists.txt builds tests/post into test_post when this target exists.
