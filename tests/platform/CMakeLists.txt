# The platform layer's portable parts, on the host.
sins_add_gtest(test_soft_binary64 SOURCES test_soft_binary64.cpp LIBS sins::platform)
sins_add_gtest(test_byte_ring SOURCES test_byte_ring.cpp LIBS sins::platform)
find_package(Threads REQUIRED)
target_link_libraries(test_byte_ring PRIVATE Threads::Threads)

# The posix backend: clocks, the periodic tick, serial ports on ptys.
if(TARGET sins::platform_posix)
  sins_add_gtest(test_posix_platform SOURCES test_posix_platform.cpp LIBS sins::platform_posix)
  # openpty() is in libc from glibc 2.34 on, in libutil before.
  include(CheckCXXSymbolExists)
  check_cxx_symbol_exists(openpty pty.h SINS_OPENPTY_IN_LIBC)
  if(NOT SINS_OPENPTY_IN_LIBC)
    target_link_libraries(test_posix_platform PRIVATE util)
  endif()
endif()
