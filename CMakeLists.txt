cmake_minimum_required(VERSION 3.25)

project(sins
  VERSION 0.1.0
  DESCRIPTION "Strapdown inertial navigation kernel for airborne radar on-board computers"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SINS_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SINS_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(SINS_BUILD_HOST "Build the host tools (accuracy reports, simulator)" ${PROJECT_IS_TOP_LEVEL})
option(SINS_BUILD_GOLDEN "Build the golden-output runner and its tests (tests/golden)"
       ${PROJECT_IS_TOP_LEVEL})
option(SINS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SINS_BUILD_FUZZ "Build the libFuzzer target of the IMU frame parser (clang; tests/fuzz)" OFF)
option(SINS_AUTO_INSTALL_PACKAGES "Install missing Debian packages with apt-get when run as root" ON)

include(SinsEnsurePackages)
sins_ensure_packages()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(SinsWarnings)

add_subdirectory(kernel)
add_subdirectory(platform)

if(SINS_BUILD_HOST)
  add_subdirectory(host_sim)
endif()

if(SINS_BUILD_TESTS OR SINS_BUILD_GOLDEN)
  enable_testing()
endif()
if(SINS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SINS_BUILD_GOLDEN)
  add_subdirectory(tests/golden)
endif()
# The MPS2 AN386 navigation firmware (firmware/README.md) and its bit-identity tests
# (tests/firmware): the firmware under qemu in the bare-metal build, the host's per-step
# reference (`sins navigate --nav-frames`) in the host test build.
if(SINS_BARE_METAL)
  add_subdirectory(firmware)
  add_subdirectory(tests/firmware)
elseif(SINS_BUILD_TESTS AND SINS_BUILD_HOST)
  add_subdirectory(tests/firmware)
endif()
if(SINS_BUILD_FUZZ)
  enable_testing()
  if(NOT SINS_BUILD_TESTS)  # otherwise tests/CMakeLists.txt adds it
    add_subdirectory(tests/fuzz)
  endif()
endif()

if(SINS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(SinsPackaging)
