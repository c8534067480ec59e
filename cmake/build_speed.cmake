# Build speed (docs/PERFORMANCE.md, "Build time"): scripts/test is mostly compiling, twice
# over (release, and the sanitizer build that also holds the fuzz targets), on two cores.
# Besides code that instantiates little (core/parallel.hpp keeps TBB out of the headers),
# what pays here, measured:
#  - ccache, when installed: a machine that built a file before reuses its object, also
#    from another clone (paths are hashed relative to the source tree);
#  - unity batches: a few source files of one target compiled as one translation unit, so
#    the standard library and fmt are parsed once per batch instead of once per file;
#  - the mold linker, when installed: every test binary links the whole static library;
#  - test code (and benchmarks outside build/bench, which are only compile-checked) at a
#    lower level than the library it tests: scripts/build sets -O1 for release and -O0 for
#    the sanitizers, where test code was 40 % of the compile time.
# Unity batches join the files of a target, so names in anonymous namespaces must differ
# between the files of a layer; test files keep their helpers in a namespace named for the
# file (contour_test.cpp: namespace contour_test).
option(STRATA_UNITY "Compile each target in unity batches of STRATA_UNITY_BATCH files" ON)
set(STRATA_UNITY_BATCH 8 CACHE STRING "Source files per unity batch")
set(STRATA_TEST_OPTIMIZE "" CACHE STRING "Optimization flag for tests and compile-checked benchmarks (empty: the build's own)")

find_program(STRATA_CCACHE ccache)
if(STRATA_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # base_dir makes the hashed paths relative, so a fresh clone elsewhere hits the cache;
  # nohashdir leaves the build directory out of the hash (it only names the debug info's
  # working directory).
  set(launcher /usr/bin/env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
               CCACHE_SLOPPINESS=time_macros ${STRATA_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()

find_program(STRATA_MOLD mold)
if(STRATA_MOLD AND (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12.1))
  add_link_options(-fuse-ld=mold)
endif()

# Applies the per-target settings above to one of strata's targets.
function(strata_speed_up target)
  if(STRATA_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${STRATA_UNITY_BATCH})
  endif()
endfunction()
