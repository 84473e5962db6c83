# sphpostlib: ParaView output (VTU per frame, PVD series) for sphpost.
find_package(VTK 9 COMPONENTS CommonCore CommonDataModel IOXML QUIET)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "SPH_WITH_VTK is ON but VTK 9 (CommonCore CommonDataModel IOXML) was not found: "
                      "install libvtk9-dev or configure with -DSPH_WITH_VTK=OFF")
endif()

add_library(sphpostlib STATIC vtu_writer.cpp pvd_writer.cpp frame_series.cpp)
target_include_directories(sphpostlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# VTK is PUBLIC so that tests can read the files back with VTK's own readers.
target_link_libraries(sphpostlib PUBLIC sph VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS sphpostlib MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# tests/CMakeLists.txt builds tests/post into test_post when this target exists.
