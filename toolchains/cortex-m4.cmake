# Bare-metal Cortex-M4F (hard float, FPv4-SP-D16) on qemu-system-arm's MPS2 AN386 model, with the
# GNU Arm Embedded toolchain and newlib-nano. Builds the golden-output runner, which does its I/O
# through semihosting and runs under toolchains/cortex-m4/run-qemu.sh:
#   cmake -S . -B build/m4 -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m4.cmake -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/m4 && ctest --test-dir build/m4 -L golden
set(sins_m4_dir ${CMAKE_CURRENT_LIST_DIR}/cortex-m4)

# The compiler and the emulator, installed the way the host build installs its packages. CMake
# reads a toolchain file several times per configure and again in every try_compile project;
# the check runs once, in the top-level project.
get_property(sins_m4_checked GLOBAL PROPERTY SINS_CORTEX_M4_PACKAGES_CHECKED)
if(NOT sins_m4_checked AND NOT CMAKE_SOURCE_DIR MATCHES "/CMakeFiles/(CMakeScratch|CMakeTmp)")
  set_property(GLOBAL PROPERTY SINS_CORTEX_M4_PACKAGES_CHECKED TRUE)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/SinsEnsurePackages.cmake)
  sins_ensure_package_list(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
                           qemu-system-arm)
endif()

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# Test programs are not linked: a bare-metal link needs the start-up code and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# No -ffast-math: the kernel's results must be bit-identical to the host's (docs/determinism.md);
# the kernel target adds -ffp-contract=off to everything that uses it.
set(sins_m4_cpu "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${sins_m4_cpu} -ffunction-sections -fdata-sections")
# -fno-threadsafe-statics: function-local statics are initialised without the __cxa_guard calls
# (there is one thread).
set(CMAKE_CXX_FLAGS_INIT
    "${sins_m4_cpu} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# What the project's bare-metal targets read: platform/CMakeLists.txt adds sins::platform_mps2
# (start-up code, memory layout, binary64 run-time functions), tests/golden links it.
set(SINS_BARE_METAL ON CACHE BOOL "Build for a bare-metal target (semihosting I/O, own start-up code)")
find_program(SINS_BARE_METAL_NM arm-none-eabi-nm DOC "nm for the bare-metal programs")

# The bare-metal build has the golden runner only; the presets set these too.
set(SINS_BUILD_TESTS OFF CACHE BOOL "Build the GoogleTest suite")
set(SINS_BUILD_HOST OFF CACHE BOOL "Build the host tools (accuracy reports, simulator)")
set(SINS_BUILD_BENCH OFF CACHE BOOL "Build the Google Benchmark programs")
set(SINS_BUILD_GOLDEN ON CACHE BOOL "Build the golden-output runner and its tests")

# qemu-system-arm takes no program arguments after -kernel; the wrapper passes them through
# semihosting and returns the program's exit status.
set(CMAKE_CROSSCOMPILING_EMULATOR ${sins_m4_dir}/run-qemu.sh)
