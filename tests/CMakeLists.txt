# One GoogleTest executable per test folder; every *_test.cpp in the folder is part of it.
include(GoogleTest)
function(sph_test_folder folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${folder} ${srcs})
  target_link_libraries(test_${folder} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${folder} PRIVATE
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # one thread per test: ctest runs tests side by side, and OpenMP barriers stall when the
  # second core is busy
  gtest_discover_tests(test_${folder} PROPERTIES LABELS ${folder} ENVIRONMENT "OMP_NUM_THREADS=1"
                       DISCOVERY_TIMEOUT 60)
endfunction()

sph_test_folder(core sph)
sph_test_folder(geometry sphgeometry)
sph_test_folder(validation sphgeometry)
sph_test_folder(solver sphgeometry)
sph_test_folder(stability sphgeometry)
sph_test_folder(symmetry sphgeometry)
if(TARGET sphmesh)
  sph_test_folder(mesh sphmesh)
endif()
if(TARGET sphpostlib)
  if(TARGET sphmesh)
    # the house-preview test reads sphgeom's VTU preview and checks it against the mesh
    sph_test_folder(post sphpostlib sphmesh)
    target_compile_definitions(test_post PRIVATE SPH_HAVE_MESH=1)
    add_dependencies(test_post sphgeom)
  else()
    sph_test_folder(post sphpostlib)
  endif()
endif()
sph_test_folder(tools sph)

# tests/post: the XDMF index and isosurface tests run sphgeom, sphrun and sphpost
if(TARGET test_post)
  add_dependencies(test_post sphgeom sphrun sphpost)
endif()
# tests/stability/time_step_test.cpp runs sphgeom and sphrun
if(TARGET test_stability)
  add_dependencies(test_stability sphgeom sphrun)
endif()
# tests/tools/*_test.cpp run the three executables
if(TARGET test_tools)
  add_dependencies(test_tools sphgeom sphrun sphpost)
  if(TARGET sphpostlib)
    target_compile_definitions(test_tools PRIVATE SPH_HAVE_VTK=1)  # sphpost has its vtk subcommand
  endif()
endif()

# tests/pipelines: shell checks of Makefile.cases and the scripts (no build of their own)
add_test(NAME pipelines.tools_only_build
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/tools_only_build_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipelines.tools_only_build PROPERTIES LABELS pipelines)
# scripts/install-deps.sh beside ParaView's Python (fakes of dpkg-query and apt-get)
add_test(NAME pipelines.install_deps_conflict
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/install_deps_conflict_test.sh ${PROJECT_SOURCE_DIR})
# pipelines/paraview/house_view.py under Debian's pvbatch, unpacked into the build folder; skipped
# (exit 77) where apt cannot fetch it or xvfb-run is missing
add_test(NAME pipelines.paraview_house_view
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/paraview_view_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# pipelines/wavemaker's analyses (two-gauge separation, a gauge's solitary wave) on synthetic records
add_test(NAME pipelines.wavemaker_analysis
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/wavemaker_analysis_test.sh ${PROJECT_SOURCE_DIR})
# pipelines/current/current_summary.sh (the steady current's table) on a made-up run
add_test(NAME pipelines.current_summary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/current_summary_test.sh ${PROJECT_SOURCE_DIR})
# pipelines/houses/nest_sets.sh (the 2D wave nested into the 3D house scene) on a made-up 2D run
add_test(NAME pipelines.house_nest_sets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/nest_sets_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# pipelines/houses/study_summary.sh (the loads' convergence bands) on a made-up study with a known limit
add_test(NAME pipelines.house_study_summary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/study_summary_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(pipelines.install_deps_conflict pipelines.paraview_house_view pipelines.wavemaker_analysis
                     pipelines.current_summary pipelines.house_nest_sets pipelines.house_study_summary
                     PROPERTIES LABELS pipelines)
set_tests_properties(pipelines.paraview_house_view PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# tests/mpi: a distributed run against one process, under mpiexec on 2, 3 and 4 ranks (SPH_MPI; the
# allow-run-as-root settings for CI, which runs as root; --oversubscribe: more ranks than cores)
if(SPH_MPI)
  file(GLOB mpi_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*_test.cpp)
  add_executable(test_mpi ${mpi_srcs})
  target_link_libraries(test_mpi PRIVATE sphgeometry sph_mpi GTest::gtest)
  target_compile_definitions(test_mpi PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(ranks 2 3 4)
    add_test(NAME mpi.slab_exchange_${ranks}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe $<TARGET_FILE:test_mpi>)
    set_tests_properties(mpi.slab_exchange_${ranks}_ranks PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 300
      ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
  add_test(NAME mpi.restart_on_other_rank_counts
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart_ranks.sh $<TARGET_FILE_DIR:sphrun> ${PROJECT_SOURCE_DIR}
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi.restart_on_other_rank_counts PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
