# The reference mechanization against closed-form motion.
sins_add_gtest(sim_reference_tests SOURCES test_reference_mechanization.cpp LIBS sins_reference)
target_compile_options(sim_reference_tests PRIVATE -ffp-contract=off)
