cmake_minimum_required(VERSION 3.20)
project(sphcoast LANGUAGES C CXX VERSION 0.1)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(SPH_NATIVE "Tune for the build machine (-march=native)" ON)
option(SPH_WITH_VTK "Build the VTU/PVD writer of sphpost (needs VTK 9)" ON)
option(SPH_WITH_MESH "Build CAD import (assimp) and voxelising (CGAL)" ON)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
  # sqrt without errno: lets the pair loops use vector square roots (no other effect)
  add_compile_options(-fno-math-errno)
  if(SPH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# Before any find_package: CGAL's config declares option(BUILD_TESTING ... OFF).
include(CTest)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
# libhdf5 for the solver: shared, or (SPH_STATIC_HDF5, where the archive exists) its static
# archive for the executables that set the property SPH_STATIC_HDF5 (sphrun: it links no VTK,
# which brings the shared one). The shared library drags in libcurl, GnuTLS, OpenSSL, Kerberos
# and LDAP (its read-only S3 driver), 6.5 MB of a run's resident memory; the archive links only
# what is called (pipelines/bench/README.md).
add_library(sph_hdf5_shared INTERFACE)
target_link_libraries(sph_hdf5_shared INTERFACE ${HDF5_C_LIBRARIES})
find_library(SPH_HDF5_ARCHIVE NAMES libhdf5_serial.a libhdf5.a HINTS ${HDF5_C_LIBRARY_DIRS} /usr/lib/x86_64-linux-gnu)
find_library(SPH_SZ_LIBRARY NAMES sz)
find_library(SPH_AEC_LIBRARY NAMES aec)
find_package(ZLIB)
set(SPH_STATIC_HDF5_DEFAULT OFF)
if(SPH_HDF5_ARCHIVE AND SPH_SZ_LIBRARY AND SPH_AEC_LIBRARY AND ZLIB_FOUND)
  set(SPH_STATIC_HDF5_DEFAULT ON)
endif()
option(SPH_STATIC_HDF5 "link sphrun with libhdf5's static archive" ${SPH_STATIC_HDF5_DEFAULT})
add_library(sph_hdf5_static INTERFACE)
if(SPH_STATIC_HDF5)
  target_link_libraries(sph_hdf5_static INTERFACE ${SPH_HDF5_ARCHIVE} ${SPH_SZ_LIBRARY} ${SPH_AEC_LIBRARY} ZLIB::ZLIB
                        ${CMAKE_DL_LIBS} m)
  message(STATUS "sphrun links libhdf5 statically: ${SPH_HDF5_ARCHIVE}")
else()
  target_link_libraries(sph_hdf5_static INTERFACE sph_hdf5_shared)
endif()
# MPI (issue 25): sphrun on several ranks where Open MPI is found (libopenmpi-dev).
find_package(MPI COMPONENTS CXX QUIET)
option(SPH_MPI "sphrun on MPI ranks (mpiexec -n N sphrun ...)" ${MPI_CXX_FOUND})
if(SPH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SPH_MPI is on but no MPI was found (apt-get install libopenmpi-dev)")
endif()
message(STATUS "MPI ranks for sphrun: ${SPH_MPI}")
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(libsph)
add_subdirectory(geometry)
if(SPH_WITH_VTK)
  add_subdirectory(post)
endif()
add_subdirectory(tools)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
