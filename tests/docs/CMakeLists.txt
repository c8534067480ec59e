# The examples in docs/*.md run as tests: C++ blocks marked `// example: NAME` are compiled
# and run; shell blocks are run with the freshly built `strata` on PATH.
set(docs_dir ${PROJECT_SOURCE_DIR}/docs)
file(GLOB doc_pages CONFIGURE_DEPENDS ${docs_dir}/*.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc_pages})
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/extract_examples.py cpp ${docs_dir}
                        ${CMAKE_CURRENT_BINARY_DIR}/examples
                OUTPUT_VARIABLE doc_examples RESULT_VARIABLE extract_result)
if(NOT extract_result EQUAL 0)
  message(FATAL_ERROR "could not extract the examples from docs/")
endif()
foreach(example IN LISTS doc_examples)
  add_executable(doc_example_${example} ${CMAKE_CURRENT_BINARY_DIR}/examples/${example}.cpp)
  target_link_libraries(doc_example_${example} PRIVATE strata)
  add_test(NAME doc_example_${example} COMMAND doc_example_${example})
endforeach()

add_test(NAME doc_shell_examples COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/extract_examples.py sh ${docs_dir})
# (The MPI examples run as root here: Open MPI needs to be told that is intended.)
set_tests_properties(doc_shell_examples PROPERTIES ENVIRONMENT
                     "STRATA_BIN=$<TARGET_FILE_DIR:strata_cli>;${STRATA_MPI_ENV}")
