# Firmware for the bare-metal targets (the toolchain file sets SINS_BARE_METAL).
add_subdirectory(mps2_nav)
