# libFuzzer targets, one per reader (STRATA_FUZZ=ON, clang). They link the same objects as
# the sanitizer build's tests: scripts/build asan configures clang with ASan + UBSan and
# compiles the layers a reader runs (core, mesh, io) with libFuzzer's coverage as well, so
# the fuzz targets cost three small links, not a third build of the library.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STRATA_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
endif()
foreach(layer core mesh io)
  target_compile_options(strata_${layer} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
foreach(name vtu vtk_structured legacy_vtk gmsh)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE strata_io)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The Exodus reader (when built with it): not in scripts/test's list of targets to run.
if(STRATA_EXODUS)
  add_executable(fuzz_exodus fuzz_exodus.cpp)
  target_link_libraries(fuzz_exodus PRIVATE strata_io)
  target_compile_options(fuzz_exodus PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_exodus PRIVATE -fsanitize=fuzzer)
endif()
