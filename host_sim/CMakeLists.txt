# Host-side tools. They run on the desktop and may use the C++ standard library, MPFR and Eigen.
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_path(SINS_MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(SINS_MPFR_LIBRARY mpfr REQUIRED)
find_library(SINS_GMP_LIBRARY gmp REQUIRED)
add_library(sins_mpfr INTERFACE)
target_include_directories(sins_mpfr INTERFACE ${SINS_MPFR_INCLUDE_DIR})
target_link_libraries(sins_mpfr INTERFACE ${SINS_MPFR_LIBRARY} ${SINS_GMP_LIBRARY})

# Value types shared by the simulator's parts.
add_library(sins_sim_common INTERFACE)
target_include_directories(sins_sim_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(sins_sim_common INTERFACE Eigen3::Eigen)
target_compile_options(sins_sim_common INTERFACE -ffp-contract=off)

add_subdirectory(trajectory)  # analytic carrier motion and the inverse problem
add_subdirectory(sensor)      # sensor error models and the IMU frame stream
add_subdirectory(reference)   # independent reference mechanization (tests only)
add_subdirectory(scenario)    # TOML scenario files

# The `sins` tool: its subcommands as a library (the tests call them), and the executable.
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_library(sins_app STATIC
  app/src/commands.cpp
  app/src/errors.cpp
  app/src/nav_driver.cpp
  app/src/plots.cpp
  app/src/realtime.cpp)
target_include_directories(sins_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app/include)
target_link_libraries(sins_app
  PUBLIC sins_scenario sins_trajectory sins_sensor sins::kernel sins::platform_posix fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json sins_warnings)
add_executable(sins tools/sins/main.cpp)
target_link_libraries(sins PRIVATE sins_app CLI11::CLI11 sins_warnings)

# MPFR accuracy harness and the case registry shared by the tests and sins_math_accuracy.
add_library(sins_accuracy STATIC
  accuracy/src/harness.cpp
  accuracy/src/float_cases.cpp
  accuracy/src/fixed_cases.cpp
  accuracy/src/registry.cpp)
target_include_directories(sins_accuracy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/include)
target_link_libraries(sins_accuracy PUBLIC sins_mpfr sins::kernel PRIVATE sins_warnings)
add_executable(sins_math_accuracy tools/math_accuracy.cpp)
target_link_libraries(sins_math_accuracy PRIVATE sins_accuracy sins_warnings)
add_custom_target(math-accuracy-doc
  COMMAND sins_math_accuracy --markdown ${PROJECT_SOURCE_DIR}/docs/math-accuracy.md
  USES_TERMINAL)

# `cmake --workflow --preset demo`: the default scenario, a 10-minute SAR flight, simulated and
# navigated by the kernel; prints the error report and writes the report, error series and plots.
set(SINS_DEMO_DIR ${CMAKE_BINARY_DIR}/demo-output)
add_custom_target(demo
  COMMAND sins run ${PROJECT_SOURCE_DIR}/examples/sar_flight.toml
          --report ${SINS_DEMO_DIR}/report.json --plots ${SINS_DEMO_DIR}/plots
  USES_TERMINAL)

# docs/accuracy.md: the largest errors of every example scenario x preset x scheme.
file(GLOB sins_example_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml)
add_custom_target(accuracy-doc
  COMMAND sins table ${sins_example_scenarios} --markdown ${PROJECT_SOURCE_DIR}/docs/accuracy.md
  USES_TERMINAL)
