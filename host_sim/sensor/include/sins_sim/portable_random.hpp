// Random numbers that are the same on every standard library and every IEEE-754 platform.
//
// The integer stream is std::mt19937_64, whose output sequence the C++ standard fixes for a given
// seed. The library's distributions (std::normal_distribution, std::uniform_real_distribution) are
// not fixed by the standard and differ between libstdc++, libc++ and MSVC, so the transforms are
// written here from + - * / and the correctly rounded sqrt only:
//   uniform()  k * 2^-53 with k the top 53 bits of one engine output: [0, 1), every value exact;
//   normal()   Marsaglia's polar form of the Box-Muller transform on two such uniforms, with a
//              logarithm of our own (portable_log), so no libm function enters the result.
// The same seed therefore gives the same doubles, bit for bit, wherever the code is compiled
// without value-changing optimisations (-ffp-contract=off, no fast-math).
#pragma once

#include <cstdint>
#include <random>

namespace sins::sim {

// SplitMix64 output function (Steele, Lea, Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): z = x + 0x9E3779B97F4A7C15, then two xor-shift-multiply rounds. Used to derive
// independent engine seeds from one model seed.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);

// Seed of stream `stream` (0, 1, ...) of a model seeded with `seed`: the (stream + 1)-th output of
// a SplitMix64 generator started at `seed`,
//   splitmix64(seed + stream * 0x9E3779B97F4A7C15).
[[nodiscard]] std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream);

// ln x for finite x > 0, from + - * / only: x = m 2^e with m in [sqrt(1/2), sqrt(2)) (exact, by
// frexp), ln m = 2 atanh(s) = 2 (s + s^3/3 + ... + s^23/23), s = (m - 1)/(m + 1), |s| <= 0.1716
// (the next term is below 2e-18 relative), ln x = e ln2_hi + (e ln2_lo + ln m) with ln 2 split so
// that e ln2_hi is exact. Error within a few ulp of the true logarithm; the same bits everywhere.
[[nodiscard]] double portable_log(double x);

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

  // The next raw 64-bit engine output.
  std::uint64_t next_u64() { return engine_(); }

  // Uniform on [0, 1): (output >> 11) * 2^-53.
  double uniform();

  // Standard normal N(0, 1), Marsaglia polar method: u, v = 2 uniform() - 1 (exact), s = u^2 + v^2,
  // rejected unless 0 < s < 1; then u f and v f with f = sqrt(-2 ln s / s) are two independent
  // standard normal deviates. The first is returned, the second on the next call.
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sins::sim
