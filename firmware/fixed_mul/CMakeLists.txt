# The Armv7E-M q64 product (sins/scalar/fixed.hpp) against the portable two-word arithmetic, on
# the target (main.cpp).
sins_firmware_check(sins_fixed_mul_check firmware.fixed_mul main.cpp)
