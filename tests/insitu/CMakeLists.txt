# The Session under mpiexec, as a solver runs it: images from several ranks against one
# rank's, seams kept for a static topology, and every failure agreed by all ranks with the
# solver stepping on (session_ranks.cpp). mpiexec's timeout and the program's alarm() bound
# a hang.
add_executable(insitu_session_ranks session_ranks.cpp)
target_link_libraries(insitu_session_ranks PRIVATE strata strata_warnings)
target_compile_options(insitu_session_ranks PRIVATE ${STRATA_TEST_OPTIMIZE})
foreach(ranks 2 3)
  add_test(NAME insitu_session_mpi_${ranks}
           COMMAND ${MPIEXEC_PROGRAM} -n ${ranks} --oversubscribe --timeout 150 $<TARGET_FILE:insitu_session_ranks>
                   ${CMAKE_CURRENT_BINARY_DIR}/session_ranks_${ranks})
  set_tests_properties(insitu_session_mpi_${ranks} PROPERTIES ENVIRONMENT "${STRATA_MPI_ENV}" LABELS "insitu;mpi"
                       PROCESSORS 2)
endforeach()
