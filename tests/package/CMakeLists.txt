# The installed package used from outside the tree: cmake --install to a temporary prefix,
# then C, C++ and Fortran programs built against it with find_package and pkg-config
# (install_test.sh; docs/install.md shows the same command lines). It installs what the
# build holds, so it needs the libraries (and strata_fortran) built: a full build has them.
# Not in the sanitizer build: its libraries need the sanitizers' runtime at every link, which
# a user's build does not have (the release build runs this test).
if(STRATA_SANITIZE)
  return()
endif()
set(package_fortran_compiler "")
if(STRATA_FORTRAN)
  set(package_fortran_compiler ${CMAKE_Fortran_COMPILER})
endif()
add_test(NAME package_install
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_COMMAND} ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} ${package_fortran_compiler})
# (COST: one of the longer tests, started early; see tests/interop.)
set_tests_properties(package_install PROPERTIES LABELS "package;insitu;mpi" TIMEOUT 300 COST 20 PROCESSORS 2
                                                 ENVIRONMENT "${STRATA_MPI_ENV}")

# A serial strata (STRATA_MPI=OFF, STRATA_PARTITIONERS=OFF) from the same source, built in a
# sibling tree with this build's compiler, flags and ccache, then used: its CLI, its installed
# package, a C and the C++ solver of docs/insitu.md (serial_test.sh). Mostly ccache hits.
string(TOUPPER "${CMAKE_BUILD_TYPE}" package_build_type)
add_test(NAME package_serial_build
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/serial_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_COMMAND} ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} ${CMAKE_BUILD_TYPE}
                 "${CMAKE_CXX_FLAGS_${package_build_type}}" ${STRATA_WERROR} ${STRATA_EXODUS})
set_tests_properties(package_serial_build PROPERTIES LABELS "package;insitu" TIMEOUT 900 COST 20 PROCESSORS 2)
