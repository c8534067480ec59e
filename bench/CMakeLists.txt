# Benchmarks: each prints JSON lines; the driver scripts beside them run the peer (VTK) on
# the same data in the same invocation and report the ratio. Build with -O3 for figures.
foreach(name io topology contour span_index)
  add_executable(bench_${name} bench_${name}.cpp bench_common.hpp)
  target_link_libraries(bench_${name} PRIVATE strata strata_warnings nlohmann_json::nlohmann_json)
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
