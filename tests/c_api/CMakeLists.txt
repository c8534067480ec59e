# The C API compiled as C: each example is a C11 program (no warnings under -Wall -Wextra
# -pedantic, as errors in the release build) that links the library as a solver would, and
# passes when it returns 0. Linked as C++: the library needs the C++ runtime.
foreach(example node_example)
  add_executable(c_api_${example} ${example}.c)
  set_target_properties(c_api_${example} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                    LINKER_LANGUAGE CXX)
  target_link_libraries(c_api_${example} PRIVATE strata_insitu strata_warnings)
  add_test(NAME c_api_${example} COMMAND c_api_${example})
  set_tests_properties(c_api_${example} PROPERTIES LABELS "insitu;c_api")
endforeach()

# docs/blueprint.md shows node_example.c: the page's copy must be the file.
add_test(NAME c_api_doc_example_matches
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_example_matches.py ${PROJECT_SOURCE_DIR}/docs/blueprint.md
                 ${CMAKE_CURRENT_SOURCE_DIR}/node_example.c)
set_tests_properties(c_api_doc_example_matches PROPERTIES LABELS "insitu;c_api;docs")

# A C solver without MPI: one process, a session without a communicator (a build without MPI
# runs the same program from tests/package/serial_test.sh, also checking that mpi_comm is refused).
add_executable(c_api_serial_session_example serial_session_example.c)
set_target_properties(c_api_serial_session_example PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                              LINKER_LANGUAGE CXX)
target_link_libraries(c_api_serial_session_example PRIVATE strata_insitu strata_warnings m)
add_test(NAME c_api_serial_session_example
         COMMAND /bin/sh -c "rm -rf serial_out && $<TARGET_FILE:c_api_serial_session_example> serial_out"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(c_api_serial_session_example PROPERTIES LABELS "insitu;c_api")

# The C solver of docs/insitu.md, instrumented with the session, under mpiexec on 2 ranks;
# then its images and its extract series are where the page says.
add_executable(c_api_session_example session_example.c)
set_target_properties(c_api_session_example PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                       LINKER_LANGUAGE CXX)
target_link_libraries(c_api_session_example PRIVATE strata_insitu strata_warnings MPI::MPI_C m)
add_test(NAME c_api_session_example_mpi_2
         COMMAND /usr/bin/env ${STRATA_MPI_ENV} /bin/sh -c
                 "rm -rf heat_out && ${MPIEXEC_PROGRAM} -n 2 --oversubscribe --timeout 120 $<TARGET_FILE:c_api_session_example> heat_out && test -f heat_out/heat_0010.png && test -f heat_out/heat_000010.pvtu && grep -q heat_000005.pvtu heat_out/heat.pvd"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(c_api_session_example_mpi_2 PROPERTIES LABELS "insitu;c_api;mpi" PROCESSORS 2)
add_test(NAME c_api_doc_session_example_matches
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_example_matches.py ${PROJECT_SOURCE_DIR}/docs/insitu.md
                 ${CMAKE_CURRENT_SOURCE_DIR}/session_example.c)
set_tests_properties(c_api_doc_session_example_matches PROPERTIES LABELS "insitu;c_api;docs")
