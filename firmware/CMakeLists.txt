# Firmware for the bare-metal targets (the toolchain file sets SINS_BARE_METAL).
set(SINS_FIRMWARE_PRESETS f32 f64 q64)

# sins_firmware_check(NAME TEST SOURCE): a check program on the target (prints through semihosting,
# exits 0 or 1) and the test TEST that runs it under the cross-compiling emulator.
function(sins_firmware_check name test source)
  add_executable(${name} ${source} ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_semihost.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden/runner
                                             ${PROJECT_SOURCE_DIR}/firmware)
  target_link_libraries(${name} PRIVATE sins::platform_mps2 sins::kernel sins_warnings)
  add_test(NAME ${test} COMMAND ${name})
  set_tests_properties(${test} PROPERTIES LABELS "firmware" TIMEOUT 300)
endfunction()

add_subdirectory(mps2_nav)
add_subdirectory(cycle_cost)
add_subdirectory(soft_binary64)
add_subdirectory(fixed_mul)
add_subdirectory(binary64_mul)
add_subdirectory(binary64_div)
