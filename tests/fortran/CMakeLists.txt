# The Fortran module, used as a Fortran solver would (use strata), when STRATA_FORTRAN is on.
#  fortran_node: the node and Blueprint functions only.
#  fortran_heat_example_mpi_2: a session on 2 ranks rendering 3 steps (needs MPI's Fortran
#    module, and the Session's entry points strata_open ... strata_close).
add_executable(fortran_node_test node_test.f90)
target_link_libraries(fortran_node_test PRIVATE strata_fortran)
target_compile_options(fortran_node_test PRIVATE -Wall -Wextra $<$<BOOL:${STRATA_WERROR}>:-Werror>)
add_test(NAME fortran_node COMMAND fortran_node_test)
set_tests_properties(fortran_node PROPERTIES LABELS "insitu;fortran")

add_executable(fortran_heat_example heat_example.f90)
target_link_libraries(fortran_heat_example PRIVATE strata_fortran MPI::MPI_Fortran)
target_compile_options(fortran_heat_example PRIVATE -Wall -Wextra $<$<BOOL:${STRATA_WERROR}>:-Werror>)
add_test(NAME fortran_heat_example_mpi_2
         COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_PROGRAM} -DEXAMPLE=$<TARGET_FILE:fortran_heat_example>
                 -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/heat_images -P ${CMAKE_CURRENT_SOURCE_DIR}/run_heat_example.cmake)
set_tests_properties(fortran_heat_example_mpi_2 PROPERTIES LABELS "insitu;fortran;mpi" PROCESSORS 2
                     ENVIRONMENT "${STRATA_MPI_ENV}" TIMEOUT 400)
