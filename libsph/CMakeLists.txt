# libsph: the solver core (parameters, particles, kernels, neighbour search, physics, I/O).
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The pair passes are compiled once per SIMD path (neighbour/simd_path.hpp), below.
set(SPH_PASS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/solver/rate_passes_2d.cpp ${CMAKE_CURRENT_SOURCE_DIR}/solver/rate_passes_3d.cpp)
list(REMOVE_ITEM SPH_SOURCES ${SPH_PASS_SOURCES})
# MPI (parallel/mpi_comm.cpp) only in sph_mpi, built where Open MPI is found (SPH_MPI).
list(REMOVE_ITEM SPH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/parallel/mpi_comm.cpp)
add_library(sph STATIC ${SPH_SOURCES})
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sph SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt tomlplusplus::tomlplusplus
                      $<IF:$<BOOL:$<TARGET_PROPERTY:SPH_STATIC_HDF5>>,sph_hdf5_static,sph_hdf5_shared>)

# SIMD paths: on x86-64 with GCC or Clang, scalar (x86-64-v2), avx2 (x86-64-v3: AVX2, FMA) and
# avx512 (x86-64-v4: AVX-512 F, VL, BW, DQ, CD), chosen at run time; elsewhere the scalar one
# alone, with the build's flags.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(SPH_SIMD_PATHS "Scalar:x86-64-v2;Avx2:x86-64-v3;Avx512:x86-64-v4")
  target_compile_definitions(sph PRIVATE SPH_SIMD_PATHS=1)
else()
  set(SPH_SIMD_PATHS "Scalar:")
endif()
foreach(entry ${SPH_SIMD_PATHS})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 enum)
  string(TOLOWER ${enum} path)
  list(LENGTH parts len)
  add_library(sph_passes_${path} OBJECT ${SPH_PASS_SOURCES})
  target_link_libraries(sph_passes_${path} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt tomlplusplus::tomlplusplus)
  target_include_directories(sph_passes_${path} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(sph_passes_${path} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(sph_passes_${path} PRIVATE SPH_SIMD_PATH_ENUM=${enum})
  if(len GREATER 1)
    list(GET parts 1 march)
    if(march)
      # after the build's own -march (the last one counts); the tuning stays the build's
      target_compile_options(sph_passes_${path} PRIVATE -march=${march} $<IF:$<BOOL:${SPH_NATIVE}>,-mtune=native,-mtune=generic>)
    endif()
  endif()
  # their objects, with symbols of their own (own_symbols.sh), into libsph
  set(outs ${CMAKE_CURRENT_BINARY_DIR}/simd_${path}/rate_passes_2d.cpp.o ${CMAKE_CURRENT_BINARY_DIR}/simd_${path}/rate_passes_3d.cpp.o)
  add_custom_command(OUTPUT ${outs}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/own_symbols.sh ${CMAKE_NM} ${CMAKE_OBJCOPY} ${path}
            ${CMAKE_CURRENT_BINARY_DIR}/simd_${path} $<TARGET_OBJECTS:sph_passes_${path}>
    DEPENDS sph_passes_${path} $<TARGET_OBJECTS:sph_passes_${path}> ${CMAKE_CURRENT_SOURCE_DIR}/own_symbols.sh
    COMMAND_EXPAND_LISTS VERBATIM)
  set_source_files_properties(${outs} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  target_sources(sph PRIVATE ${outs})
endforeach()

if(SPH_MPI)
  add_library(sph_mpi STATIC parallel/mpi_comm.cpp)
  target_link_libraries(sph_mpi PUBLIC sph MPI::MPI_CXX)
  target_compile_definitions(sph_mpi PUBLIC SPH_HAVE_MPI=1)
endif()
