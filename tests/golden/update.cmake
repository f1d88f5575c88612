# The golden-update target: reruns every golden case on the host and rewrites the
# PRESET-SCHEME.golden files that changed, printing what changed. Only for a deliberate change of
# results; the commit says why (docs/determinism.md).
#
#   cmake -DRUNNER=... -DGOLDEN_DIR=... -DSCENARIOS=a|b -DPRESETS=a|b -DSCHEMES=a|b -P update.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/SinsReferenceFile.cmake)

foreach(var SCENARIOS PRESETS SCHEMES)
  string(REPLACE "|" ";" ${var} "${${var}}")
endforeach()

set(changed 0)
set(unchanged 0)
foreach(scenario IN LISTS SCENARIOS)
  foreach(preset IN LISTS PRESETS)
    foreach(scheme IN LISTS SCHEMES)
      set(dir "${GOLDEN_DIR}/${scenario}")
      set(file "${dir}/${preset}-${scheme}.golden")
      execute_process(
        COMMAND ${RUNNER} ${dir} ${preset} ${scheme}
        OUTPUT_VARIABLE text ERROR_VARIABLE errors RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "golden-update: ${scenario} ${preset} ${scheme}: the runner failed "
                            "(exit status ${rc}); nothing more was written:\n${errors}")
      endif()
      sins_write_reference("${file}" "${text}" "hash [0-9a-f]+" "${scenario} ${preset} ${scheme}")
    endforeach()
  endforeach()
endforeach()
message(STATUS "golden-update: ${changed} golden file(s) written, ${unchanged} unchanged")
if(changed GREATER 0)
  message(STATUS "Review the change with `git diff tests/golden` and commit it with the reason.")
endif()
