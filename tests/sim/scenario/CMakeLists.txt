# Scenario files: the examples parse with their values, defaults, and every error names the file,
# the line, the key and what is expected.
sins_add_gtest(sim_scenario_tests
  SOURCES test_scenario_examples.cpp test_scenario_errors.cpp
  LIBS sins_scenario)
target_compile_definitions(sim_scenario_tests
  PRIVATE SINS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
