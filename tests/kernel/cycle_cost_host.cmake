cmake_minimum_required(VERSION 3.25)
# Runs sins_cycle_cost for one preset under callgrind and fails unless the program exits 0 (the
# counter is exact on its start-up check, every case did what it names, and the worst whole cycle
# of every scheme is within the preset's host ceiling) and the navigation step's count is the same
# on every case: the worst line's step_min equals its step_max, and a cycle of S steps counts S
# times that. Prints the counter line and the worst lines.
#
#   cmake -DVALGRIND=valgrind -DPROGRAM=sins_cycle_cost -DPRESET=f32|f64|q64 -DOUTPUT_DIR=DIR
#         -P cycle_cost_host.cmake
set(schemes seed compensated compensated-rates)
# The program reads callgrind's part files (OUT.1, OUT.2, ...) and removes them; OUT is the last.
file(MAKE_DIRECTORY ${OUTPUT_DIR})
set(out ${OUTPUT_DIR}/cycle_cost.${PRESET}.callgrind.out)
execute_process(
  COMMAND ${VALGRIND} --tool=callgrind --callgrind-out-file=${out}
          ${PROGRAM} ${PRESET} --callgrind-out-file=${out}
  RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sins_cycle_cost ${PRESET} under callgrind failed (exit ${rc}):\n${output}${err}")
endif()
if(NOT output MATCHES "counter: [^\n]*")
  message(FATAL_ERROR "sins_cycle_cost ${PRESET}: no counter line:\n${output}${err}")
endif()
message(STATUS "${CMAKE_MATCH_0}")

set(failures "")
foreach(scheme IN LISTS schemes)
  if(NOT output MATCHES "worst ${PRESET} ${scheme} [^\n]*")
    string(APPEND failures "  ${PRESET} ${scheme}: no worst line\n")
    continue()
  endif()
  set(worst "${CMAKE_MATCH_0}")
  message(STATUS "${worst}")
  if(NOT worst MATCHES " step_min=([0-9]+) step_max=([0-9]+)")
    string(APPEND failures "  ${PRESET} ${scheme}: no step range in '${worst}'\n")
    continue()
  endif()
  set(step_min ${CMAKE_MATCH_1})
  set(step_max ${CMAKE_MATCH_2})
  if(NOT step_min EQUAL step_max)
    string(APPEND failures
      "  ${PRESET} ${scheme}: the step costs ${step_min} to ${step_max} instructions\n")
    continue()
  endif()
  # The cycles of more than one step: each step costs the same.
  string(REGEX MATCHALL "cycle ${PRESET} ${scheme} [^\n]*" cycles "${output}")
  list(LENGTH cycles n_cycles)
  if(n_cycles EQUAL 0)
    string(APPEND failures "  ${PRESET} ${scheme}: no cycle lines\n")
  endif()
  foreach(line IN LISTS cycles)
    if(NOT line MATCHES " steps=([0-9]+) .* step=([0-9]+) ")
      string(APPEND failures "  ${PRESET} ${scheme}: no step count in '${line}'\n")
      continue()
    endif()
    math(EXPR expected "${CMAKE_MATCH_1} * ${step_min}")
    if(NOT CMAKE_MATCH_2 EQUAL expected)
      string(APPEND failures
        "  ${PRESET} ${scheme}: ${CMAKE_MATCH_2} instructions, not ${expected}, in '${line}'\n")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "the cycle's step cost is not constant:\n${failures}")
endif()
