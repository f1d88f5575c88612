# The Cortex-M binary64 addition (platform/cortex-m/aeabi_binary64.cpp) against its C++ reference,
# on the target (main.cpp).
add_executable(sins_soft_binary64_check main.cpp
  ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_semihost.cpp)
target_include_directories(sins_soft_binary64_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden/runner)
target_link_libraries(sins_soft_binary64_check PRIVATE sins::platform_mps2 sins::kernel sins_warnings)
add_test(NAME firmware.soft_binary64 COMMAND sins_soft_binary64_check)
set_tests_properties(firmware.soft_binary64 PROPERTIES LABELS "firmware" TIMEOUT 300)
