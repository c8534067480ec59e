# Benchmarks: each prints JSON lines; the driver scripts beside them run the peer (VTK) on
# the same data in the same invocation and report the ratio. Build with -O3 for figures.
foreach(name io topology contour span_index raster texslice composite cost_model insitu)
  add_executable(bench_${name} bench_${name}.cpp bench_common.hpp)
  target_link_libraries(bench_${name} PRIVATE strata strata_warnings nlohmann_json::nlohmann_json)
  # Outside build/bench (whose figures count) the benchmarks are only compile-checked, at
  # the tests' level (see tests/CMakeLists.txt).
  target_compile_options(bench_${name} PRIVATE ${STRATA_TEST_OPTIMIZE})
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# The direct-OpenGL peer of bench/raster: Mesa llvmpipe through OSMesa, built only where
# OSMesa is installed (Debian: libosmesa6-dev, which scripts/setup installs).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  add_executable(osmesa_raster osmesa_raster.c)
  set_target_properties(osmesa_raster PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_compile_definitions(osmesa_raster PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_options(osmesa_raster PRIVATE -Wall -Wextra)
  target_link_libraries(osmesa_raster PRIVATE PkgConfig::OSMESA m)
else()
  message(STATUS "OSMesa not found: bench/raster runs without its direct-OpenGL peer")
endif()
