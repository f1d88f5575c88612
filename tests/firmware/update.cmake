# The firmware-reference-update target: rewrites tests/firmware/expected/INPUT-PRESET.steps from
# the host's `sins navigate --nav-frames` and prints what changed. Only for a deliberate change of
# the on-board cycle's results; the commit says why.
#
#   cmake -DSINS=... -DCHECKER=... -DSCENARIO=... -DINPUTS_DIR=... -DINPUTS=a|b -DPRESETS=a|b
#         -DEXPECTED_DIR=... -DWORK=... -P update.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/navigate.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/SinsReferenceFile.cmake)

string(REPLACE "|" ";" INPUTS "${INPUTS}")
string(REPLACE "|" ";" PRESETS "${PRESETS}")
set(changed 0)
set(unchanged 0)
foreach(input IN LISTS INPUTS)
  foreach(preset IN LISTS PRESETS)
    set(case "sar_flight-${input}-${preset}")
    sins_firmware_reference(${SINS} ${CHECKER} ${SCENARIO} ${INPUTS_DIR}/${input}.bin ${preset}
                            ${WORK}/${input}-${preset} ${case} text)
    set(file "${EXPECTED_DIR}/${input}-${preset}.steps")
    sins_write_reference("${file}" "${text}" "steps [0-9]+" "${case}")
  endforeach()
endforeach()
message(STATUS "firmware-reference-update: ${changed} reference(s) written, ${unchanged} unchanged")
if(changed GREATER 0)
  message(STATUS "Review the change with `git diff tests/firmware` and commit it with the reason.")
endif()
