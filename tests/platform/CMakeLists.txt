# The platform layer's portable parts, on the host.
sins_add_gtest(test_soft_binary64 SOURCES test_soft_binary64.cpp LIBS sins::platform)
