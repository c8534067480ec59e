# The C API compiled as C: each example is a C11 program (no warnings under -Wall -Wextra
# -pedantic, as errors in the release build) that links the library as a solver would, and
# passes when it returns 0. Linked as C++: the library needs the C++ runtime.
foreach(example node_example)
  add_executable(c_api_${example} ${example}.c)
  set_target_properties(c_api_${example} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                    LINKER_LANGUAGE CXX)
  target_link_libraries(c_api_${example} PRIVATE strata_insitu strata_warnings)
  add_test(NAME c_api_${example} COMMAND c_api_${example})
  set_tests_properties(c_api_${example} PROPERTIES LABELS "insitu;c_api")
endforeach()
