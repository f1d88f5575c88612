# The platform layer's portable parts, on the host.
sins_add_gtest(test_soft_binary64 SOURCES test_soft_binary64.cpp LIBS sins::platform)
sins_add_gtest(test_byte_ring SOURCES test_byte_ring.cpp LIBS sins::platform)
find_package(Threads REQUIRED)
target_link_libraries(test_byte_ring PRIVATE Threads::Threads)
