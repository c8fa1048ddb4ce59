# cmake -DCLONES=prog -DBASELINE=prog -P compare.cmake: both must succeed and
# print the same, non-empty output.
foreach(which CLONES BASELINE)
  execute_process(COMMAND "${${which}}" RESULT_VARIABLE rc OUTPUT_VARIABLE out_${which}
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${which}} failed (${rc}): ${err}")
  endif()
endforeach()
if(out_CLONES STREQUAL "")
  message(FATAL_ERROR "no output")
endif()
if(NOT out_CLONES STREQUAL out_BASELINE)
  message(FATAL_ERROR "the vector clones changed the state:\nwith clones:\n${out_CLONES}\nbaseline only:\n${out_BASELINE}")
endif()
message(STATUS "same state with and without the vector clones:\n${out_CLONES}")
