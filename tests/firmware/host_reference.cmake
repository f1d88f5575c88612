# Host end of the firmware's bit-identity test: the host's per-step solution of one input and
# preset (`sins navigate --nav-frames`, the on-board cycle offline, one frame per step) must equal
# the committed reference, which the firmware under qemu is checked against too.
#
#   cmake -DSINS=... -DCHECKER=... -DSCENARIO=scenario.toml -DINPUT=x.bin -DPRESET=f32
#         -DEXPECTED=expected/INPUT-PRESET.steps -DWORK=dir -P host_reference.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/navigate.cmake)

get_filename_component(input_name "${INPUT}" NAME_WE)
set(case "sar_flight-${input_name}-${PRESET}")
sins_firmware_reference(${SINS} ${CHECKER} ${SCENARIO} ${INPUT} ${PRESET} ${WORK} ${case} text)
if(NOT EXISTS "${EXPECTED}")
  message(FATAL_ERROR "${case}: no reference ${EXPECTED}; write it with "
                      "`cmake --build --preset test --target firmware-reference-update`")
endif()
# The checker's own comparison, the one the firmware test makes, then the text itself.
execute_process(
  COMMAND ${CHECKER} check ${EXPECTED} ${WORK}/nav-frames.bin
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message(STATUS "${case}: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${case}: the host's solution differs from ${EXPECTED}:\n${err}\n"
                      "A deliberate change of the on-board cycle's results updates the references "
                      "with the firmware-reference-update target (tests/firmware/README.md).")
endif()
file(READ "${EXPECTED}" expected_text)
if(NOT expected_text STREQUAL text)
  file(WRITE "${WORK}/actual.steps" "${text}")
  message(FATAL_ERROR "${case}: ${EXPECTED} is not what the update target would write now "
                      "(compare it with ${WORK}/actual.steps)")
endif()
