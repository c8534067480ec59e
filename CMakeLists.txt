cmake_minimum_required(VERSION 3.25)
project(strata VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STRATA_WERROR "Treat warnings in strata's own code as errors" OFF)
option(STRATA_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(STRATA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(STRATA_TESTS "Build the tests" ON)
option(STRATA_BENCH "Build the benchmarks" ON)
# The Fortran module (include/strata/strata.f90): on where a Fortran compiler is found, so a
# machine without gfortran still builds everything else.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  set(strata_fortran_default ON)
else()
  set(strata_fortran_default OFF)
endif()
option(STRATA_FORTRAN "Build the Fortran module strata (strata_fortran)" ${strata_fortran_default})
if(STRATA_FORTRAN)
  enable_language(Fortran)
endif()

include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)
include(cmake/build_speed.cmake)

# The library: one static library per layer (see DESIGN.md), each linking only the layers
# listed before it, so the build enforces the layering. Sources are found by name so that
# a new file needs no CMake edit; unit tests (*_test.cpp) sit beside their sources.
set(STRATA_LAYERS core mesh io filters render parallel insitu)
# The optional parts (cmake/dependencies.cmake) are chosen by file, one per variant: the
# sources of the parts a build leaves out.
set(strata_left_out)
if(STRATA_MPI)
  list(APPEND strata_left_out parallel/communicator_serial.cpp)
else()
  list(APPEND strata_left_out parallel/communicator_mpi.cpp parallel/composite_exchange_mpi.cpp)
endif()
if(STRATA_PARTITIONERS)
  list(APPEND strata_left_out parallel/partitioners_off.cpp)
else()
  list(APPEND strata_left_out parallel/metis_partition.cpp)
endif()
if(STRATA_PARTITIONERS AND STRATA_MPI)
  list(APPEND strata_left_out parallel/scotch_partition_off.cpp)
else()
  list(APPEND strata_left_out parallel/scotch_partition.cpp)
endif()
list(TRANSFORM strata_left_out PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
set(STRATA_LIBRARIES)
set(previous_layer)
foreach(layer IN LISTS STRATA_LAYERS)
  file(GLOB layer_sources CONFIGURE_DEPENDS src/${layer}/*.cpp)
  set(sources)
  list(REMOVE_ITEM layer_sources ${strata_left_out})
  foreach(source IN LISTS layer_sources)
    if(source MATCHES "_test\\.cpp$")
      list(APPEND STRATA_TEST_SOURCES_${layer} ${source})
    else()
      list(APPEND sources ${source})
    endif()
  endforeach()
  add_library(strata_${layer} STATIC ${sources})
  add_library(strata::${layer} ALIAS strata_${layer})
  set_target_properties(strata_${layer} PROPERTIES EXPORT_NAME ${layer})
  # Installed, src/ is include/strata/detail (cmake/install.cmake): the same include lines work.
  target_include_directories(strata_${layer} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:include/strata/detail> $<INSTALL_INTERFACE:include>)
  target_link_libraries(strata_${layer} PRIVATE $<BUILD_INTERFACE:strata_warnings>)
  if(previous_layer)
    target_link_libraries(strata_${layer} PUBLIC strata_${previous_layer})
  endif()
  strata_speed_up(strata_${layer})
  list(APPEND STRATA_LIBRARIES strata_${layer})
  set(previous_layer ${layer})
endforeach()

# What each layer needs of the outside world; public where its headers include it.
target_link_libraries(strata_core PUBLIC fmt::fmt PRIVATE TBB::tbb)  # core/error.hpp formats with fmt
target_compile_definitions(strata_core PUBLIC STRATA_VERSION="${PROJECT_VERSION}")
target_link_libraries(strata_io PRIVATE ZLIB::ZLIB PNG::PNG pugixml::pugixml)
# libdeflate: private (only io/vtk_compression.cpp includes it); installed, strata-config.cmake
# finds the library again as strata::libdeflate.
target_link_libraries(strata_io PRIVATE $<BUILD_INTERFACE:strata_libdeflate> $<INSTALL_INTERFACE:strata::libdeflate>)
# Exodus II: private (only io/exodus_*.cpp include exodusII.h); installed, strata-config.cmake
# finds the library again as strata::exodus.
if(STRATA_EXODUS)
  target_link_libraries(strata_io PRIVATE $<BUILD_INTERFACE:strata_exodus> $<INSTALL_INTERFACE:strata::exodus>)
  target_compile_definitions(strata_io PRIVATE STRATA_EXODUS=1)
endif()
target_link_libraries(strata_filters PRIVATE TBB::tbb)  # parallel_sort
target_link_libraries(strata_render PRIVATE TBB::tbb nlohmann_json::nlohmann_json Freetype::Freetype)
# parallel/: MPI is public (communicator.hpp includes mpi.h); the partitioners are private.
# The partitioners are plain libraries (no imported targets); installed, strata-config.cmake
# finds them again as strata::partitioners (cmake/strata-config.cmake.in). Without MPI,
# STRATA_WITHOUT_MPI tells parallel/'s headers so, for this layer and those after it only:
# the layers before it compile exactly as in a build with MPI (and share its ccache objects).
# The layers whose compile lines differ without MPI may be compiled at another level
# (STRATA_UPPER_OPTIMIZE, e.g. -O0): the serial-build test (tests/package/serial_test.sh)
# checks what they do, not how fast, and so compiles only them afresh, quickly; the layers
# before them still come from the calling build's ccache objects.
set(STRATA_UPPER_OPTIMIZE "" CACHE STRING "Optimization flag for parallel/, insitu/ and the CLI (empty: the build's own)")
if(STRATA_UPPER_OPTIMIZE)
  target_compile_options(strata_parallel PRIVATE ${STRATA_UPPER_OPTIMIZE})
  target_compile_options(strata_insitu PRIVATE ${STRATA_UPPER_OPTIMIZE})
endif()
if(STRATA_MPI)
  target_link_libraries(strata_parallel PUBLIC MPI::MPI_C)
  target_compile_definitions(strata_parallel PUBLIC OMPI_SKIP_MPICXX=1)  # the C API only; no MPI C++ bindings
else()
  target_compile_definitions(strata_parallel PUBLIC STRATA_WITHOUT_MPI=1)
endif()
target_link_libraries(strata_parallel PRIVATE TBB::tbb ZLIB::ZLIB)
if(STRATA_PARTITIONERS)
  target_link_libraries(strata_parallel PRIVATE $<BUILD_INTERFACE:strata_partitioners>
                        $<INSTALL_INTERFACE:strata::partitioners>)
endif()
target_link_libraries(strata_insitu PRIVATE nlohmann_json::nlohmann_json)

# `strata`: every layer, for the programs, tests and benchmarks that use them all.
add_library(strata INTERFACE)
add_library(strata::strata ALIAS strata)
target_link_libraries(strata INTERFACE ${STRATA_LIBRARIES})

# The Fortran module `strata` over the C API; its strata.mod goes to build/fortran (installed
# to include/strata/fortran).
if(STRATA_FORTRAN)
  add_library(strata_fortran STATIC include/strata/strata.f90 include/strata/strata_tree.f90)
  add_library(strata::fortran ALIAS strata_fortran)
  set_target_properties(strata_fortran PROPERTIES EXPORT_NAME fortran Fortran_MODULE_DIRECTORY ${CMAKE_BINARY_DIR}/fortran)
  target_include_directories(strata_fortran PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/fortran>
                             $<INSTALL_INTERFACE:include/strata/fortran>)
  target_compile_options(strata_fortran PRIVATE -Wall -Wextra $<$<BOOL:${STRATA_WERROR}>:-Werror>)
  target_link_libraries(strata_fortran PUBLIC strata)
endif()

include(cmake/install.cmake)
add_library(strata_cli_includes INTERFACE)
target_include_directories(strata_cli_includes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB STRATA_CLI_SOURCES CONFIGURE_DEPENDS apps/strata/*.cpp)
add_executable(strata_cli ${STRATA_CLI_SOURCES})
set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(strata_cli PRIVATE strata strata_warnings strata_cli_includes CLI11::CLI11 nlohmann_json::nlohmann_json)
strata_speed_up(strata_cli)
# One unity batch for the whole CLI: each batch compiles its own copy of the CLI11 code the
# commands use, and that code, not the commands, is most of the CLI's compile time.
set_target_properties(strata_cli PROPERTIES UNITY_BUILD_BATCH_SIZE 0)
if(STRATA_UPPER_OPTIMIZE)
  target_compile_options(strata_cli PRIVATE ${STRATA_UPPER_OPTIMIZE})
endif()

if(STRATA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STRATA_BENCH)
  add_subdirectory(bench)
endif()
if(STRATA_FUZZ)
  add_subdirectory(fuzz)
endif()
