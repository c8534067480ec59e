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

include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)

# The library: one folder per layer (see DESIGN.md); sources are found by name so that
# a new file needs no CMake edit. Unit tests (*_test.cpp) sit beside their sources.
set(STRATA_LAYERS core mesh io filters render parallel ${STRATA_EXTRA_LAYERS})
list(REMOVE_DUPLICATES STRATA_LAYERS)
set(STRATA_SOURCES)
set(STRATA_TEST_SOURCES)
foreach(layer IN LISTS STRATA_LAYERS)
  file(GLOB layer_sources CONFIGURE_DEPENDS src/${layer}/*.cpp)
  foreach(source IN LISTS layer_sources)
    if(source MATCHES "_test\\.cpp$")
      list(APPEND STRATA_TEST_SOURCES_${layer} ${source})
    else()
      list(APPEND STRATA_SOURCES ${source})
    endif()
  endforeach()
endforeach()

add_library(strata_cli_includes INTERFACE)
add_library(strata STATIC ${STRATA_SOURCES})
target_include_directories(strata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(strata_cli_includes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata PUBLIC TBB::tbb fmt::fmt PRIVATE strata_warnings ZLIB::ZLIB PNG::PNG pugixml::pugixml
                      nlohmann_json::nlohmann_json)
target_link_libraries(strata PRIVATE Freetype::Freetype)  # render/font: annotation text
# parallel/: MPI is public (communicator.hpp includes mpi.h); the partitioners are private.
target_link_libraries(strata PUBLIC MPI::MPI_C PRIVATE ${METIS_LIBRARY} ${PTSCOTCH_LIBRARY} ${PTSCOTCHERR_LIBRARY}
                      ${SCOTCH_LIBRARY} ${SCOTCHERR_LIBRARY})
target_include_directories(strata PRIVATE ${METIS_INCLUDE_DIR} ${PTSCOTCH_INCLUDE_DIR})
target_compile_definitions(strata PUBLIC OMPI_SKIP_MPICXX=1)  # the C API only; no MPI C++ bindings
target_compile_definitions(strata PUBLIC STRATA_VERSION="${PROJECT_VERSION}")

file(GLOB STRATA_CLI_SOURCES CONFIGURE_DEPENDS apps/strata/*.cpp)
add_executable(strata_cli ${STRATA_CLI_SOURCES})
set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(strata_cli PRIVATE strata strata_warnings strata_cli_includes CLI11::CLI11 nlohmann_json::nlohmann_json)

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
