# The sensor model: portable random numbers, axes and size effect, error sources, frame stream.
sins_add_gtest(sim_sensor_tests
  SOURCES test_portable_random.cpp test_sensor_axes.cpp test_sensor_model.cpp
  LIBS sins_sensor)
