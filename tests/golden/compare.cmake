# One golden case: runs the golden runner (under the cross target's emulator, if any) and compares
# its text with the committed SCENARIO_DIR/PRESET-SCHEME.golden. A mismatch fails and names the
# first differing line, the block of steps it lies in and the first differing step and field of
# the excerpt. Never rewrites the golden (that is the golden-update target's job).
#
#   cmake -DRUNNER=... -DEMULATOR=a|b|c -DSCENARIO_DIR=... -DPRESET=... -DSCHEME=... -DACTUAL=...
#         -P compare.cmake
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" emulator "${EMULATOR}")
get_filename_component(scenario "${SCENARIO_DIR}" NAME)
set(case "${scenario} ${PRESET} ${SCHEME}")
set(expected_file "${SCENARIO_DIR}/${PRESET}-${SCHEME}.golden")

execute_process(
  COMMAND ${emulator} ${RUNNER} ${SCENARIO_DIR} ${PRESET} ${SCHEME}
  OUTPUT_VARIABLE actual ERROR_VARIABLE errors RESULT_VARIABLE rc)
get_filename_component(actual_dir "${ACTUAL}" DIRECTORY)
file(MAKE_DIRECTORY "${actual_dir}")
file(WRITE "${ACTUAL}" "${actual}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden ${case}: the runner failed (exit status ${rc}):\n${errors}")
endif()
if(NOT EXISTS "${expected_file}")
  message(FATAL_ERROR
    "golden ${case}: there is no committed ${expected_file}.\n"
    "Create it on the host with `cmake --build --preset test --target golden-update`, check the "
    "change and commit it with the reason (docs/determinism.md).")
endif()

file(STRINGS "${expected_file}" expected_lines)
file(STRINGS "${ACTUAL}" actual_lines)
if(expected_lines STREQUAL actual_lines)
  list(LENGTH actual_lines n)
  message(STATUS "golden ${case}: ${n} lines match")
  return()
endif()

# The first differing line, and the first differing excerpt line ("step ...").
list(LENGTH expected_lines n_expected)
list(LENGTH actual_lines n_actual)
set(n ${n_expected})
if(n_actual GREATER n)
  set(n ${n_actual})
endif()
set(first "")
set(first_step "")
set(expected_hash "?")
set(actual_hash "?")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  set(e "<none>")
  set(a "<none>")
  if(i LESS n_expected)
    list(GET expected_lines ${i} e)
  endif()
  if(i LESS n_actual)
    list(GET actual_lines ${i} a)
  endif()
  if(e MATCHES "^hash ")
    set(expected_hash "${e}")
  endif()
  if(a MATCHES "^hash ")
    set(actual_hash "${a}")
  endif()
  if(NOT e STREQUAL a)
    if(first STREQUAL "")
      math(EXPR line_no "${i} + 1")
      set(first "first differing line ${line_no}:\n    expected: ${e}\n    actual:   ${a}")
      if(e MATCHES "^block ([0-9]+) ([0-9]+) ")
        string(APPEND first "\n  so the state or outputs first differ in steps "
               "${CMAKE_MATCH_1}..${CMAKE_MATCH_2}")
      endif()
    endif()
    if(first_step STREQUAL "" AND e MATCHES "^step ([0-9]+) ([^ ]+) ([0-9a-f]+)$")
      set(step "${CMAKE_MATCH_1}")
      set(field "${CMAKE_MATCH_2}")
      set(expected_value "${CMAKE_MATCH_3}")
      set(actual_value "?")
      if(a MATCHES "^step ${step} ${field} ([0-9a-f]+)$")
        set(actual_value "${CMAKE_MATCH_1}")
      endif()
      string(CONCAT first_step "first differing step of the excerpt: step ${step}, field "
             "${field}: expected ${expected_value}, actual ${actual_value}")
    endif()
  endif()
endforeach()
if(first_step STREQUAL "")
  set(first_step "the excerpt's steps all match")
endif()
message(FATAL_ERROR
  "golden ${case}: the output differs from ${expected_file}\n"
  "  ${first}\n"
  "  ${first_step}\n"
  "  whole run: expected '${expected_hash}', actual '${actual_hash}'\n"
  "  The full output is ${ACTUAL}. A kernel change that is meant to change results is "
  "recorded with the golden-update target (docs/determinism.md); any other mismatch is a "
  "failure.")
