# The firmware's bit-identity tests (README.md): a prefix of a committed golden stream, clean and
# with link faults, through the on-board cycle on both ends, compared step by step with one
# committed reference per input and preset (expected/INPUT-PRESET.steps):
#   host build (test preset)   `sins navigate --nav-frames` == the reference
#   bare-metal build           the firmware under qemu, bytes in and nav frames out on UART0,
#                              == the reference
# so the host and the target are proven equal to the same file.
set(SINS_FIRMWARE_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/tests/golden/sar_flight)
set(SINS_FIRMWARE_FRAMES 2000)  # 2 s of 1 kHz rate frames
set(SINS_FIRMWARE_INPUTS clean faulty)
set(SINS_FIRMWARE_CHECK_PRESETS f32 f64 q64)
set(inputs_dir ${CMAKE_CURRENT_BINARY_DIR}/inputs)

# The inputs, cut from the golden stream at build time (make_inputs.sh says where the faults go).
add_custom_command(
  OUTPUT ${inputs_dir}/clean.bin ${inputs_dir}/faulty.bin
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.sh ${SINS_FIRMWARE_SCENARIO_DIR}/rates.bin
          ${SINS_FIRMWARE_FRAMES} ${inputs_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.sh ${SINS_FIRMWARE_SCENARIO_DIR}/rates.bin
  COMMENT "Cutting the firmware test inputs from tests/golden/sar_flight/rates.bin"
  VERBATIM)
add_custom_target(sins_firmware_inputs ALL
  DEPENDS ${inputs_dir}/clean.bin ${inputs_dir}/faulty.bin)

# The checker: POSIX I/O on the host, semihosting on bare metal (the golden runner's I/O).
if(SINS_BARE_METAL)
  add_executable(sins_firmware_check check.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_semihost.cpp)
  target_link_libraries(sins_firmware_check PRIVATE sins::platform_mps2)
else()
  add_executable(sins_firmware_check check.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_hosted.cpp)
endif()
target_include_directories(sins_firmware_check PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/golden/runner
  ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(sins_firmware_check PRIVATE sins::kernel sins_warnings)

if(SINS_BARE_METAL)
  # The emulator (a list) travels to the script as one '|'-separated argument.
  string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  foreach(preset IN LISTS SINS_FIRMWARE_CHECK_PRESETS)
    # clean: under qemu -icount shift=0, where SysTick counts instructions; the log gives the
    # instructions per cycle and per step.
    # faulty: in real time, with a 100 ms stall every 400 cycles: the receive ring fills, the flow
    # control holds the input, ticks are missed and the backlog is worked off.
    foreach(input IN LISTS SINS_FIRMWARE_INPUTS)
      if(input STREQUAL "clean")
        set(mode -DICOUNT=0)
      else()
        set(mode "-DFIRMWARE_ARGS=--stall-every|400|--stall-ticks|100" -DREQUIRE_HOLDS=ON)
      endif()
      add_test(NAME firmware.${input}.${preset}
        COMMAND ${CMAKE_COMMAND}
          -DEMULATOR=${emulator}
          -DFIRMWARE=$<TARGET_FILE:sins_firmware_${preset}>
          -DCHECKER=$<TARGET_FILE:sins_firmware_check>
          -DINITIAL=${SINS_FIRMWARE_SCENARIO_DIR}/initial.txt
          -DINPUT=${inputs_dir}/${input}.bin
          -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/${input}-${preset}.steps
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/actual/${input}-${preset}.nav
          ${mode}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware.cmake)
      set_tests_properties(firmware.${input}.${preset} PROPERTIES LABELS firmware TIMEOUT 180)
    endforeach()
    # No heap, no exception or RTTI support, no libm (the golden runner's check).
    add_test(NAME firmware.is_pure.${preset}
      COMMAND ${CMAKE_COMMAND} -DNM=${SINS_BARE_METAL_NM}
              -DELF=$<TARGET_FILE:sins_firmware_${preset}>
              -P ${PROJECT_SOURCE_DIR}/tests/golden/purity.cmake)
    set_tests_properties(firmware.is_pure.${preset} PROPERTIES LABELS firmware)
  endforeach()
elseif(TARGET sins)
  string(REPLACE ";" "|" inputs "${SINS_FIRMWARE_INPUTS}")
  string(REPLACE ";" "|" presets "${SINS_FIRMWARE_CHECK_PRESETS}")
  foreach(preset IN LISTS SINS_FIRMWARE_CHECK_PRESETS)
    foreach(input IN LISTS SINS_FIRMWARE_INPUTS)
      add_test(NAME firmware_reference.${input}.${preset}
        COMMAND ${CMAKE_COMMAND}
          -DSINS=$<TARGET_FILE:sins> -DCHECKER=$<TARGET_FILE:sins_firmware_check>
          -DSCENARIO=${SINS_FIRMWARE_SCENARIO_DIR}/scenario.toml
          -DINPUT=${inputs_dir}/${input}.bin -DPRESET=${preset}
          -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/${input}-${preset}.steps
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/reference/${input}-${preset}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/host_reference.cmake)
      set_tests_properties(firmware_reference.${input}.${preset} PROPERTIES
        LABELS firmware TIMEOUT 300)
    endforeach()
  endforeach()
  # cmake --build --preset test --target firmware-reference-update: rewrites
  # expected/INPUT-PRESET.steps from `sins navigate --nav-frames` and prints what changed. Only
  # for a deliberate change of the on-board cycle's results.
  add_custom_target(firmware-reference-update
    COMMAND ${CMAKE_COMMAND}
      -DSINS=$<TARGET_FILE:sins> -DCHECKER=$<TARGET_FILE:sins_firmware_check>
      -DSCENARIO=${SINS_FIRMWARE_SCENARIO_DIR}/scenario.toml
      -DINPUTS_DIR=${inputs_dir} -DINPUTS=${inputs} -DPRESETS=${presets}
      -DEXPECTED_DIR=${CMAKE_CURRENT_SOURCE_DIR}/expected
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/update
      -P ${CMAKE_CURRENT_SOURCE_DIR}/update.cmake
    DEPENDS sins sins_firmware_check sins_firmware_inputs
    COMMENT "Rewriting the firmware references in tests/firmware/expected"
    VERBATIM)
endif()
