# libFuzzer targets (STRATA_FUZZ=ON, clang, the whole build compiled with
# -fsanitize=fuzzer-no-link,address,...): one per reader.
add_executable(fuzz_vtu fuzz_vtu.cpp)
target_link_libraries(fuzz_vtu PRIVATE strata)
target_compile_options(fuzz_vtu PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_vtu PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_legacy_vtk fuzz_legacy_vtk.cpp)
target_link_libraries(fuzz_legacy_vtk PRIVATE strata)
target_compile_options(fuzz_legacy_vtk PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_legacy_vtk PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_gmsh fuzz_gmsh.cpp)
target_link_libraries(fuzz_gmsh PRIVATE strata)
target_compile_options(fuzz_gmsh PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_gmsh PRIVATE -fsanitize=fuzzer)
