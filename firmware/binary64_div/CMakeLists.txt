# The Cortex-M binary64 division's fast path (platform/cortex-m/aeabi_binary64.cpp and
# sins::platform::soft_binary64::divide_normal) against the run-time library's routine it stands in
# front of, on the target (main.cpp).
sins_firmware_check(sins_binary64_div_check firmware.binary64_div main.cpp)
