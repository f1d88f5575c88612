# End-to-end tests of `sins rt` and `sins imu-emulator` through a pty pair (tests/rt/pty_e2e.sh):
# clean, the solution bit-identical to `sins navigate --nav-frames` with no frame lost; faulty,
# every injected fault counted and the solution bit-identical to offline processing of the same
# faulty bytes. SINS_PTY_E2E_SECONDS sets the length (10 s in CI; longer by hand).
set(SINS_PTY_E2E_SECONDS 10 CACHE STRING "Seconds of IMU stream in each pty end-to-end test")
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(rt_e2e_check rt_e2e_check.cpp)
target_link_libraries(rt_e2e_check PRIVATE sins::kernel nlohmann_json::nlohmann_json sins_warnings)
target_include_directories(rt_e2e_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The SAR flight example: 10 min of wobble, turns and spikes, so runs up to 600 s are possible.
set(scenario ${PROJECT_SOURCE_DIR}/examples/sar_flight.toml)
add_test(NAME rt.pty_clean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pty_e2e.sh $<TARGET_FILE:sins> $<TARGET_FILE:rt_e2e_check>
          ${scenario} ${CMAKE_CURRENT_BINARY_DIR}/clean ${SINS_PTY_E2E_SECONDS})
add_test(NAME rt.pty_faulty
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pty_e2e.sh $<TARGET_FILE:sins> $<TARGET_FILE:rt_e2e_check>
          ${scenario} ${CMAKE_CURRENT_BINARY_DIR}/faulty ${SINS_PTY_E2E_SECONDS}
          corrupt=5,drop=5,garbage=3,seed=7)
set_tests_properties(rt.pty_clean rt.pty_faulty PROPERTIES LABELS realtime TIMEOUT 300)
