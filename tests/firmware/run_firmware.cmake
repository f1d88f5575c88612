# Target end of the firmware's bit-identity test: the firmware runs under qemu with UART0
# connected to files (toolchains/cortex-m4/run-qemu.sh), INPUT in and its nav frames out; then the
# checker, under qemu too, compares those frames step by step with the committed reference.
#
#   cmake -DEMULATOR=run-qemu.sh -DFIRMWARE=elf -DCHECKER=elf -DINITIAL=initial.txt
#         -DINPUT=x.bin -DEXPECTED=x.steps -DOUTPUT=x.nav [-DICOUNT=0]
#         [-DFIRMWARE_ARGS=a|b|...] [-DREQUIRE_HOLDS=ON] -P run_firmware.cmake
# ICOUNT runs qemu with -icount shift=ICOUNT; at 0 the firmware's timing (in ns) counts
# instructions, and the log gives them per cycle and per step. REQUIRE_HOLDS fails the test
# unless the UART's flow control held the input at least once.
cmake_minimum_required(VERSION 3.25)

foreach(var EMULATOR FIRMWARE CHECKER INITIAL INPUT EXPECTED OUTPUT)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_firmware.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" emulator "${EMULATOR}")
string(REPLACE "|" ";" firmware_args "${FIRMWARE_ARGS}")
get_filename_component(output_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${output_dir}")
file(SIZE "${INPUT}" input_bytes)

set(env SINS_QEMU_UART_IN=${INPUT} SINS_QEMU_UART_OUT=${OUTPUT} SINS_QEMU_TIMEOUT=150)
if(DEFINED ICOUNT AND NOT ICOUNT STREQUAL "")
  list(APPEND env SINS_QEMU_ICOUNT=${ICOUNT})
endif()
string(TIMESTAMP start "%s")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ${env}
          ${emulator} ${FIRMWARE} ${INITIAL} --bytes ${input_bytes} ${firmware_args}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "firmware (${seconds} s wall):\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware failed (exit status ${rc})")
endif()
if(REQUIRE_HOLDS AND NOT out MATCHES "rx_holds [1-9]")
  message(FATAL_ERROR "the flow control never held the input: the stalls did not fill the ring")
endif()
if(DEFINED ICOUNT AND ICOUNT STREQUAL "0")
  string(REGEX MATCH "cycle mean ([0-9]+) max ([0-9]+), step stage per step mean ([0-9]+)"
         timing "${out}")
  if(timing)
    message(STATUS "instructions (qemu -icount shift=0: 1 ns = 1 instruction): per cycle mean "
                   "${CMAKE_MATCH_1}, max ${CMAKE_MATCH_2}; per navigation step (step stage) "
                   "mean ${CMAKE_MATCH_3}")
  endif()
  string(REGEX MATCH "stages \\(ns per cycle, mean\\):([^\n]*)" stages "${out}")
  if(stages)
    message(STATUS "instructions per cycle by stage, mean:${CMAKE_MATCH_1}")
  endif()
endif()

execute_process(
  COMMAND ${emulator} ${CHECKER} check ${EXPECTED} ${OUTPUT} --cycle-frames
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message(STATUS "checker:\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware's nav frames differ from ${EXPECTED} (checker exit ${rc}); "
                      "its output is ${OUTPUT}")
endif()
