# 32-bit big-endian PowerPC Linux: Debian's g++-powerpc-linux-gnu, programs run under qemu-user
# (qemu-ppc). The one big-endian target: every serialised value goes through explicit
# little-endian byte order, so the goldens are the same as everywhere else.
#   cmake --workflow --preset ppc
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/SinsEnsurePackages.cmake)
sins_ensure_package_list(g++-powerpc-linux-gnu qemu-user)

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR powerpc)
set(CMAKE_C_COMPILER powerpc-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER powerpc-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/powerpc-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-ppc -L /usr/powerpc-linux-gnu)
