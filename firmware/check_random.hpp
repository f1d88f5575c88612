// The operand generator of the firmware checks: xorshift64* (a 64-bit xorshift with a
// multiplicative output step), a fixed sequence from a fixed seed, the same on every run and
// target, so that a check always covers the same operands.
#pragma once

#include <cstdint>

namespace sins::firmware {

struct CheckRandom {
  std::uint64_t state;

  std::uint64_t next() {
    state ^= state >> 12U;
    state ^= state << 25U;
    state ^= state >> 27U;
    return state * 0x2545F4914F6CDD1DULL;
  }
};

}  // namespace sins::firmware
