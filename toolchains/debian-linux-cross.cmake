# The part every Linux cross target shares, included by its toolchain file after it has set
#   sins_cross_triple     the GNU triple of Debian's cross compiler (g++-<triple>)
#   sins_cross_processor  CMAKE_SYSTEM_PROCESSOR
#   sins_cross_qemu       the qemu-user program that runs the target's programs
# The packages are installed at configure time the way the host build installs its own
# (cmake/SinsEnsurePackages.cmake); programs run under qemu-user with the target's libraries.
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/SinsEnsurePackages.cmake)
sins_ensure_package_list(g++-${sins_cross_triple} qemu-user)

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${sins_cross_processor})
set(CMAKE_C_COMPILER ${sins_cross_triple}-gcc)
set(CMAKE_CXX_COMPILER ${sins_cross_triple}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${sins_cross_triple})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# -L: the target's dynamic loader and libraries.
set(CMAKE_CROSSCOMPILING_EMULATOR ${sins_cross_qemu} -L /usr/${sins_cross_triple})
