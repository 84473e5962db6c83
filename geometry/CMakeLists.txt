# geometry: turning a case file into particles (lattice fill, wall sampling, case building).
file(GLOB GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphgeometry STATIC ${GEOM_SOURCES})
target_include_directories(sphgeometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphgeometry PUBLIC sph)

# CAD import (assimp) and voxelising (CGAL) live in geometry/mesh as their own library,
# so that the rest builds without the heavy CGAL headers.
if(SPH_WITH_MESH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mesh/CMakeLists.txt)
  add_subdirectory(mesh)
endif()
