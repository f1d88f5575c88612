# Firmware for the bare-metal targets (the toolchain file sets SINS_BARE_METAL).
set(SINS_FIRMWARE_PRESETS f32 f64 q64)
add_subdirectory(mps2_nav)
add_subdirectory(cycle_cost)
add_subdirectory(soft_binary64)
add_subdirectory(fixed_mul)
