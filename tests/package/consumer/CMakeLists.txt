# An out-of-tree project that uses an installed strata through find_package
# (tests/package/install_test.sh configures it with CMAKE_PREFIX_PATH=<prefix>).
# C is enabled with C++ in every case: FindMPI's C component needs C, and the libraries are
# C++, so CMake links with the C++ driver. STRATA_EXAMPLE_FORTRAN adds the Fortran example.
cmake_minimum_required(VERSION 3.20)
project(strata_consumer LANGUAGES C CXX)
option(STRATA_EXAMPLE_FORTRAN "Build the Fortran example too" OFF)
set(STRATA_EXAMPLES "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "strata's tests/ directory")
set(STRATA_DOC_EXAMPLES "" CACHE PATH "the C++ examples extracted from docs/ (build/<kind>/tests/docs/examples)")

find_package(strata 0.1 REQUIRED)

add_executable(c_example ${STRATA_EXAMPLES}/c_api/node_example.c)
set_target_properties(c_example PROPERTIES C_STANDARD 11)
target_link_libraries(c_example PRIVATE strata::strata)

# The solvers of docs/insitu.md, instrumented with the Session: C (run under mpiexec, where
# strata has MPI: strata_HAS_MPI) and C++; and a C solver without MPI.
if(strata_HAS_MPI)
  add_executable(c_session ${STRATA_EXAMPLES}/c_api/session_example.c)
  set_target_properties(c_session PROPERTIES C_STANDARD 11)
  target_link_libraries(c_session PRIVATE strata::strata m)
endif()
add_executable(c_serial_session ${STRATA_EXAMPLES}/c_api/serial_session_example.c)
set_target_properties(c_serial_session PROPERTIES C_STANDARD 11)
target_link_libraries(c_serial_session PRIVATE strata::strata m)
if(STRATA_DOC_EXAMPLES)
  add_executable(cpp_session ${STRATA_DOC_EXAMPLES}/insitu_session.cpp)
  target_compile_features(cpp_session PRIVATE cxx_std_20)
  target_link_libraries(cpp_session PRIVATE strata::strata)
endif()

add_executable(cpp_example ${STRATA_EXAMPLES}/package/example.cpp)
target_compile_features(cpp_example PRIVATE cxx_std_20)
target_link_libraries(cpp_example PRIVATE strata::strata)

if(STRATA_EXAMPLE_FORTRAN)
  enable_language(Fortran)
  add_executable(fortran_example ${STRATA_EXAMPLES}/fortran/node_test.f90)
  target_link_libraries(fortran_example PRIVATE strata::fortran)
  find_package(MPI REQUIRED COMPONENTS Fortran)
  add_executable(fortran_session ${STRATA_EXAMPLES}/fortran/heat_example.f90)
  target_link_libraries(fortran_session PRIVATE strata::fortran MPI::MPI_Fortran)
endif()
