# fortran_heat_example_mpi_2: runs heat_example under mpiexec on 2 ranks into a fresh
# directory, then checks that it wrote the 3 images (step_0001.png ... step_0003.png) and no
# fourth: a "stop" steering command posted at step 3 ends the run.
#   cmake -DMPIEXEC=... -DEXAMPLE=... -DOUTPUT_DIR=... -P run_heat_example.cmake
file(REMOVE_RECURSE ${OUTPUT_DIR})
file(MAKE_DIRECTORY ${OUTPUT_DIR})
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe --timeout 300 ${EXAMPLE} ${OUTPUT_DIR} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "heat_example failed (${result})")
endif()
foreach(step 0001 0002 0003)
  if(NOT EXISTS ${OUTPUT_DIR}/step_${step}.png)
    file(GLOB written ${OUTPUT_DIR}/*)
    message(FATAL_ERROR "heat_example wrote no step_${step}.png; ${OUTPUT_DIR} holds: ${written}")
  endif()
endforeach()
if(EXISTS ${OUTPUT_DIR}/step_0004.png)
  message(FATAL_ERROR "heat_example went on after the stop command: ${OUTPUT_DIR}/step_0004.png")
endif()
message(STATUS "heat_example: step_0001.png, step_0002.png, step_0003.png")
