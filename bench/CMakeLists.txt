find_package(benchmark CONFIG REQUIRED)
add_executable(sins_bench sins_bench.cpp cycle_bench.cpp)
target_link_libraries(sins_bench PRIVATE sins::kernel sins_warnings benchmark::benchmark)

# Instruction counts of the navigation step under callgrind (valgrind's client requests mark the
# measured steps). Deterministic, so the constant-cost test may assert them.
find_path(SINS_VALGRIND_INCLUDE_DIR valgrind/callgrind.h REQUIRED)
find_program(SINS_VALGRIND valgrind REQUIRED)
add_executable(sins_step_cost step_cost.cpp)
target_include_directories(sins_step_cost SYSTEM PRIVATE ${SINS_VALGRIND_INCLUDE_DIR})
target_link_libraries(sins_step_cost PRIVATE sins::kernel sins_warnings)

# Instruction counts of the on-board cycle per stage on the adversarial cases of
# cycle_cost/cycle_cost.hpp, under callgrind (cycle_cost/host_main.cpp). sins_cycle_cost_o3 is the
# same program optimised with -O3, as a Release build is: the compiler may turn a select into a
# branch at one level and not at the other, so the constant step is checked at both.
foreach(program IN ITEMS sins_cycle_cost sins_cycle_cost_o3)
  add_executable(${program} cycle_cost/host_main.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/runner/io_hosted.cpp)
  target_include_directories(${program} PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/golden/runner ${CMAKE_CURRENT_SOURCE_DIR}/cycle_cost)
  target_include_directories(${program} SYSTEM PRIVATE ${SINS_VALGRIND_INCLUDE_DIR})
  target_link_libraries(${program} PRIVATE sins::kernel sins_warnings)
endforeach()
target_compile_options(sins_cycle_cost_o3 PRIVATE -O3)

if(SINS_BUILD_TESTS AND NOT SINS_SANITIZE)
  # The step executes the same number of instructions on every adversarial input, for every preset
  # and scheme (zero motion, maximum rates, pole, equator, high speed, saturating fixed point).
  add_test(NAME step_constant_cost
    COMMAND ${CMAKE_COMMAND}
      -DVALGRIND=${SINS_VALGRIND}
      -DPROGRAM=$<TARGET_FILE:sins_step_cost>
      -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
      -P ${PROJECT_SOURCE_DIR}/tests/kernel/step_constant_cost.cmake)
  # The cases' checks, exact counting (NOP runs), the worst whole cycle against the host ceiling,
  # and a constant step cost on every case, for each preset.
  foreach(preset IN ITEMS f32 f64 q64)
    add_test(NAME cycle_cost.host.${preset}
      COMMAND ${CMAKE_COMMAND}
        -DVALGRIND=${SINS_VALGRIND}
        -DPROGRAM=$<TARGET_FILE:sins_cycle_cost>
        -DPRESET=${preset}
        -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
        -P ${PROJECT_SOURCE_DIR}/tests/kernel/cycle_cost_host.cmake)
    set_tests_properties(cycle_cost.host.${preset} PROPERTIES LABELS timing TIMEOUT 300)
    # At -O3: the same checks (its counts are other counts, within the same ceilings).
    add_test(NAME cycle_cost.host.${preset}.O3
      COMMAND ${CMAKE_COMMAND}
        -DVALGRIND=${SINS_VALGRIND}
        -DPROGRAM=$<TARGET_FILE:sins_cycle_cost_o3>
        -DPRESET=${preset}
        -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/o3
        -P ${PROJECT_SOURCE_DIR}/tests/kernel/cycle_cost_host.cmake)
    set_tests_properties(cycle_cost.host.${preset}.O3 PROPERTIES LABELS timing TIMEOUT 300)
  endforeach()
endif()

# The Cortex-M4 core-cycle estimate from an instruction trace (m4_estimate/).
add_subdirectory(m4_estimate)

# docs/timing.md: cmake --build --preset test --target timing-doc (timing/).
add_subdirectory(timing)
