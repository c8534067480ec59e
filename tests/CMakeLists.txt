# The tests run mpiexec (the parallel layer at 2 to 5 ranks, the sessions, the package): a
# serial build (STRATA_MPI=OFF) builds none, and is checked from a build with MPI instead
# (package/serial_test.sh).
if(NOT STRATA_MPI)
  message(WARNING "The tests need MPI: a build with STRATA_MPI=OFF builds none (configure it with -DSTRATA_TESTS=OFF "
                  "to silence this); a build with MPI checks the serial one (test package_serial_build)")
  return()
endif()
# One GoogleTest binary per layer, built from the *_test.cpp files beside the sources.
# Each binary runs whole, split into GoogleTest shards (GTEST_TOTAL_SHARDS/GTEST_SHARD_INDEX)
# that CTest runs side by side: a process per test case (gtest_discover_tests) cost more
# than the cases themselves under the sanitizers, 527 process starts for 95 s of CPU where
# the whole binaries take 48. The filters' cases are the longest, so they get more shards.
set(STRATA_TEST_SHARDS_filters 4)
set(STRATA_TEST_SHARDS_parallel 2)
set(STRATA_TEST_SHARDS_mesh 2)
foreach(layer IN LISTS STRATA_LAYERS)
  if(NOT STRATA_TEST_SOURCES_${layer})
    continue()
  endif()
  add_executable(strata_${layer}_test ${STRATA_TEST_SOURCES_${layer}})
  if(layer STREQUAL "parallel")  # its own main: MPI under mpiexec, one rank without
    target_sources(strata_parallel_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mpi_gtest_main.cpp)
    target_link_libraries(strata_${layer}_test PRIVATE strata strata_warnings GTest::gtest)
  else()
    target_link_libraries(strata_${layer}_test PRIVATE strata strata_warnings GTest::gtest_main)
  endif()
  target_compile_definitions(strata_${layer}_test PRIVATE STRATA_CLI="$<TARGET_FILE:strata_cli>")
  target_compile_definitions(strata_${layer}_test PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(strata_${layer}_test PRIVATE ${STRATA_TEST_OPTIMIZE})  # (see build_speed.cmake)
  strata_speed_up(strata_${layer}_test)
  set(shards 1)
  if(STRATA_TEST_SHARDS_${layer})
    set(shards ${STRATA_TEST_SHARDS_${layer}})
  endif()
  math(EXPR last "${shards} - 1")
  foreach(shard RANGE ${last})
    set(name unit_${layer})
    if(shards GREATER 1)
      math(EXPR number "${shard} + 1")
      set(name unit_${layer}_${number}_of_${shards})
    endif()
    add_test(NAME ${name} COMMAND strata_${layer}_test --gtest_color=no)
    set_tests_properties(${name} PROPERTIES LABELS "${layer};unit"
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${shard}" COST 10)
  endforeach()
endforeach()
# The Exodus reader's tests write their files with the Exodus library itself.
if(STRATA_EXODUS AND TARGET strata_io_test)
  target_link_libraries(strata_io_test PRIVATE strata_exodus)
  target_compile_definitions(strata_io_test PRIVATE STRATA_EXODUS=1)
endif()

# The parallel layer's tests again under mpiexec, at 2 to 5 ranks on however few cores
# (oversubscribed); Open MPI refuses root without the two variables. mpiexec's own timeout
# bounds a hang, which then fails the test instead of stalling CI.
# Under the sanitizers, processes started by mpiexec run without LeakSanitizer: Open MPI
# leaves its once-per-process allocations to the exit and unloads the components that made
# them first, so they can be neither freed nor told apart (suppressions see "<unknown
# module>"). strata's own code is leak-checked by the one-rank runs of the same tests.
# Ranks that wait yield the core (mpi_yield_when_idle): with more ranks than cores, a rank
# spinning in MPI_Wait takes the core from the rank it waits for, which doubled these tests.
# One host: Open MPI's shared-memory path (ob1 + vader) rather than probing UCX at every
# start, 0.2 s per mpiexec. (PT-Scotch's folding threads call MPI, so strata initialises
# MPI_THREAD_MULTIPLE: under FUNNELED they crashed inside ob1 one run in several.)
set(STRATA_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
    OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader ASAN_OPTIONS=detect_leaks=0)
if(TARGET strata_parallel_test)
  foreach(ranks 2 3 4 5)
    add_test(NAME parallel_mpi_${ranks}
             COMMAND ${MPIEXEC_PROGRAM} -n ${ranks} --oversubscribe --timeout 600 $<TARGET_FILE:strata_parallel_test>)
    set_tests_properties(parallel_mpi_${ranks} PROPERTIES ENVIRONMENT "${STRATA_MPI_ENV}" LABELS "parallel;mpi"
                         PROCESSORS 2)
  endforeach()
endif()

# Tests that cross processes or check strata against its peers (VTK, Gmsh), the C API
# compiled as C, the Fortran module, and the installed package used from outside the tree.
add_subdirectory(c_api)
if(STRATA_FORTRAN)
  add_subdirectory(fortran)
endif()
add_subdirectory(package)
add_subdirectory(interop)
add_subdirectory(cli)
add_subdirectory(docs)
add_subdirectory(mpi)
add_subdirectory(insitu)
