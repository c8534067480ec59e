# Build speed (docs/PERFORMANCE.md, "Build time"): a clean build of strata is mostly
# compiling, three times over in scripts/test (release, sanitizers, fuzz targets), on two
# cores. What pays here, measured:
#  - ccache, when installed: a machine that built a file before reuses its object, also
#    from another clone (paths are hashed relative to the source tree);
#  - unity batches: a few source files of one target compiled as one translation unit, so
#    the standard library and fmt are parsed once per batch instead of once per file;
#  - the mold linker, when installed: every test binary links the whole static library.
option(STRATA_UNITY "Compile each target in unity batches of STRATA_UNITY_BATCH files" ON)
set(STRATA_UNITY_BATCH 8 CACHE STRING "Source files per unity batch")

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
