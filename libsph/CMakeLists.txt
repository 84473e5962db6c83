# libsph: the solver core (parameters, particles, kernels, neighbour search, physics, I/O).
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sph STATIC ${SPH_SOURCES})
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sph SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES})
