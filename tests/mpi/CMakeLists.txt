# `strata render` / `strata partition` under mpiexec (1 to 5 ranks, oversubscribed).
add_test(NAME mpi_render COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/parallel_render_test.py
                                 --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/work
                                 --partitioners $<IF:$<BOOL:${STRATA_PARTITIONERS}>,ON,OFF>)
set_tests_properties(mpi_render PROPERTIES LABELS "mpi" PROCESSORS 2 TIMEOUT 1500 COST 40 ENVIRONMENT "${STRATA_MPI_ENV}")
