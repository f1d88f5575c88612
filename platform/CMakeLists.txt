# Platform facade (timers, UART) with one backend per target, selected at build time.
add_library(sins_platform INTERFACE)
add_library(sins::platform ALIAS sins_platform)
target_link_libraries(sins_platform INTERFACE sins::kernel)
target_include_directories(sins_platform INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

# Bare-metal Cortex-M4F on the MPS2 AN386 (qemu-system-arm): start-up code, memory layout and the
# correctly rounded binary64 run-time functions. Every bare-metal program links it.
if(SINS_BARE_METAL)
  add_library(sins_platform_mps2 OBJECT cortex-m/startup.cpp cortex-m/aeabi_binary64.cpp)
  add_library(sins::platform_mps2 ALIAS sins_platform_mps2)
  target_link_libraries(sins_platform_mps2 PUBLIC sins_platform PRIVATE sins_warnings)
  # -nostartfiles: startup.cpp has the reset handler and runs the constructors itself.
  # --wrap=__aeabi_dmul, --wrap=__aeabi_ddiv: the binary64 multiplications and divisions go to
  # aeabi_binary64.cpp's fast paths, which hand the rest to the run-time library's routines (then
  # named __real___aeabi_dmul and __real___aeabi_ddiv).
  target_link_options(sins_platform_mps2 INTERFACE
    -T${CMAKE_CURRENT_SOURCE_DIR}/cortex-m/mps2_an386.ld --specs=nano.specs -nostartfiles
    -Wl,--wrap=__aeabi_dmul -Wl,--wrap=__aeabi_ddiv)
endif()

# The posix backend (host): CLOCK_MONOTONIC clocks, clock_nanosleep ticks, termios serial ports
# with a reader and a writer thread. Header-only; openpty() for tests is in glibc's libc (2.34+).
if(NOT SINS_BARE_METAL AND UNIX)
  find_package(Threads REQUIRED)
  add_library(sins_platform_posix INTERFACE)
  add_library(sins::platform_posix ALIAS sins_platform_posix)
  target_link_libraries(sins_platform_posix INTERFACE sins::platform Threads::Threads)
endif()
