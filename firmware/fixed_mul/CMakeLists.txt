# The Armv7E-M q64 product (sins/scalar/fixed.hpp) against the portable two-word arithmetic, on
# the target (main.cpp).
add_executable(sins_fixed_mul_check main.cpp
  ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_semihost.cpp)
target_include_directories(sins_fixed_mul_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden/runner)
target_link_libraries(sins_fixed_mul_check PRIVATE sins::platform_mps2 sins::kernel sins_warnings)
add_test(NAME firmware.fixed_mul COMMAND sins_fixed_mul_check)
set_tests_properties(firmware.fixed_mul PROPERTIES LABELS "firmware" TIMEOUT 300)
