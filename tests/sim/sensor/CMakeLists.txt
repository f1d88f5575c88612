# The sensor model: portable random numbers, axes and size effect, error sources, frame stream.
sins_add_gtest(sim_sensor_tests
  SOURCES test_portable_random.cpp test_sensor_axes.cpp test_sensor_model.cpp
  LIBS sins_sensor)
# The kernel's outlier filter on the sensor model's spikes, for the example scenarios.
sins_add_gtest(sim_outlier_filter_tests
  SOURCES test_outlier_filter_on_spike_model.cpp
  LIBS sins_sensor sins_trajectory sins_scenario)
target_compile_definitions(sim_outlier_filter_tests
  PRIVATE SINS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
