# The Cortex-M binary64 multiplication's fast path (platform/cortex-m/aeabi_binary64.cpp) against
# the run-time library's routine it stands in front of, on the target (main.cpp).
sins_firmware_check(sins_binary64_mul_check firmware.binary64_mul main.cpp)
