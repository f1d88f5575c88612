# The Cortex-M binary64 addition (platform/cortex-m/aeabi_binary64.cpp) against its C++ reference,
# on the target (main.cpp).
sins_firmware_check(sins_soft_binary64_check firmware.soft_binary64 main.cpp)
