# AArch64 Linux: Debian's g++-aarch64-linux-gnu, programs run under qemu-user (qemu-aarch64).
#   cmake --workflow --preset aarch64
set(sins_cross_triple aarch64-linux-gnu)
set(sins_cross_processor aarch64)
set(sins_cross_qemu qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-linux-cross.cmake)
