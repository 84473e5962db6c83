# sphmesh: CAD import (assimp), surface sampling, inside/distance queries and lattice fill
# (CGAL), and the house models of Liang et al. (2010), Table 2.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)

file(GLOB MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MESH_SOURCES EXCLUDE REGEX "_main\\.cpp$")
add_library(sphmesh STATIC ${MESH_SOURCES})
target_include_directories(sphmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphmesh PUBLIC sphgeometry PRIVATE assimp::assimp CGAL::CGAL fmt::fmt)

add_executable(sph_make_houses ${CMAKE_CURRENT_SOURCE_DIR}/make_houses_main.cpp)
target_link_libraries(sph_make_houses PRIVATE sphmesh fmt::fmt)

# Regenerates the committed house models in meshes/ (then review and commit the diff).
add_custom_target(houses_meshes
  COMMAND sph_make_houses ${PROJECT_SOURCE_DIR}/meshes
  DEPENDS sph_make_houses
  COMMENT "Writing meshes/house_{traditional,original,modified}.obj"
  VERBATIM)
