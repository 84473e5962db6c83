# Fuzz targets (libFuzzer). NOT part of the normal build: a standalone project, built with
# clang by fuzz/build.sh (or `make -f Makefile.cases fuzz`):
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz-clang && cmake --build build-fuzz-clang
# Targets: case_parser_fuzz (case-file parser and case builder), mesh_loader_fuzz (CAD import),
# hdf5_reader_fuzz (the case-file and frame readers), checkpoint_reader_fuzz (the checkpoint
# reader of sphrun --restart), run_check_fuzz (the run-folder checker of sphpost check).
cmake_minimum_required(VERSION 3.20)
project(sphfuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): CC=clang CXX=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(SPH_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

set(SAN -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${SAN})
add_link_options(-fsanitize=address,undefined)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP)

# the core library and the case builder, instrumented
file(GLOB_RECURSE LIBSPH_SOURCES CONFIGURE_DEPENDS ${SPH_ROOT}/libsph/*.cpp)
add_library(sph_fuzz STATIC ${LIBSPH_SOURCES} ${SPH_ROOT}/geometry/case_builder.cpp
            ${SPH_ROOT}/geometry/solid_provider.cpp ${SPH_ROOT}/geometry/mesh_part_name.cpp)
target_include_directories(sph_fuzz PUBLIC ${SPH_ROOT}/libsph ${SPH_ROOT}/geometry)
target_include_directories(sph_fuzz SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(sph_fuzz PUBLIC Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES})
if(OpenMP_CXX_FOUND)
  target_link_libraries(sph_fuzz PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(case_parser_fuzz case_parser_fuzz.cpp)
target_link_libraries(case_parser_fuzz PRIVATE sph_fuzz)
target_link_options(case_parser_fuzz PRIVATE -fsanitize=fuzzer)

# the HDF5 readers of case files and frames (the library itself is Debian's, not instrumented)
add_executable(hdf5_reader_fuzz hdf5_reader_fuzz.cpp)
target_link_libraries(hdf5_reader_fuzz PRIVATE sph_fuzz)
target_link_options(hdf5_reader_fuzz PRIVATE -fsanitize=fuzzer)

find_package(assimp)
if(assimp_FOUND)
  add_executable(mesh_loader_fuzz mesh_loader_fuzz.cpp
                 ${SPH_ROOT}/geometry/mesh/mesh_import.cpp ${SPH_ROOT}/geometry/mesh/mesh_precheck.cpp
                 ${SPH_ROOT}/geometry/mesh/mesh_topology.cpp ${SPH_ROOT}/geometry/mesh/tri_mesh.cpp
                 ${SPH_ROOT}/geometry/mesh/obj_writer.cpp)
  target_include_directories(mesh_loader_fuzz PRIVATE ${SPH_ROOT}/geometry/mesh)
  target_link_libraries(mesh_loader_fuzz PRIVATE sph_fuzz assimp::assimp)
  target_link_options(mesh_loader_fuzz PRIVATE -fsanitize=fuzzer)
else()
  message(WARNING "assimp not found: mesh_loader_fuzz is not built")
endif()

# the checkpoint reader (sphrun --restart) into a small 2D simulation
add_executable(checkpoint_reader_fuzz checkpoint_reader_fuzz.cpp)
target_link_libraries(checkpoint_reader_fuzz PRIVATE sph_fuzz)
target_compile_definitions(checkpoint_reader_fuzz PRIVATE SPH_SOURCE_DIR="${SPH_ROOT}")
target_link_options(checkpoint_reader_fuzz PRIVATE -fsanitize=fuzzer)

# sphpost check's run-folder checker (run.log, energy.csv, a frame)
add_executable(run_check_fuzz run_check_fuzz.cpp)
target_link_libraries(run_check_fuzz PRIVATE sph_fuzz)
target_link_options(run_check_fuzz PRIVATE -fsanitize=fuzzer)
