# The kernel on the simulator's trajectories, and the `sins` tool's subcommands.
sins_add_gtest(sim_kernel_on_trajectories_tests
  SOURCES test_kernel_on_trajectories.cpp
  LIBS sins_app sins_reference)
sins_add_gtest(sim_sins_tool_tests
  SOURCES test_sins_tool.cpp
  LIBS sins_app)
find_package(nlohmann_json CONFIG REQUIRED)
target_link_libraries(sim_sins_tool_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(sim_sins_tool_tests PRIVATE SINS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(sim_kernel_on_trajectories_tests
  PRIVATE SINS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The real-time cycle on the simulation backend: faults, stalls, bit-identity with offline.
sins_add_gtest(sim_realtime_tests
  SOURCES test_realtime_sim.cpp
  LIBS sins_app)
target_compile_definitions(sim_realtime_tests PRIVATE SINS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
