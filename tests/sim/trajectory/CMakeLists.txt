# Trajectory library: physics checks of the inverse navigation problem.
sins_add_gtest(sim_trajectory_tests
  SOURCES
    test_quadrature.cpp
    test_signals.cpp
    test_motion.cpp
    test_inputs.cpp
  LIBS sins_trajectory)
