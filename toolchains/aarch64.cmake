# AArch64 Linux: Debian's g++-aarch64-linux-gnu, programs run under qemu-user (qemu-aarch64).
#   cmake --workflow --preset aarch64
# The packages are installed at configure time the way the host build installs its own
# (cmake/SinsEnsurePackages.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/SinsEnsurePackages.cmake)
sins_ensure_package_list(g++-aarch64-linux-gnu qemu-user)

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# -L: the target's dynamic loader and libraries.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
