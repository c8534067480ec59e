include(GoogleTest)

# One GoogleTest binary per layer, built from the *_test.cpp files beside the sources.
foreach(layer IN LISTS STRATA_LAYERS)
  if(NOT STRATA_TEST_SOURCES_${layer})
    continue()
  endif()
  add_executable(strata_${layer}_test ${STRATA_TEST_SOURCES_${layer}})
  target_link_libraries(strata_${layer}_test PRIVATE strata strata_warnings GTest::gtest_main)
  target_compile_definitions(strata_${layer}_test PRIVATE STRATA_CLI="$<TARGET_FILE:strata_cli>")
  target_compile_definitions(strata_${layer}_test PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(strata_${layer}_test DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${layer})
endforeach()

# Tests that cross processes or check strata against its peers (VTK, Gmsh).
add_subdirectory(interop)
add_subdirectory(cli)
add_subdirectory(docs)
