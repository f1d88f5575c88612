# 32-bit big-endian PowerPC Linux: Debian's g++-powerpc-linux-gnu, programs run under qemu-user
# (qemu-ppc). The one big-endian target: every serialised value goes through explicit
# little-endian byte order, so the goldens are the same as everywhere else.
#   cmake --workflow --preset ppc
set(sins_cross_triple powerpc-linux-gnu)
set(sins_cross_processor powerpc)
set(sins_cross_qemu qemu-ppc)
include(${CMAKE_CURRENT_LIST_DIR}/debian-linux-cross.cmake)
