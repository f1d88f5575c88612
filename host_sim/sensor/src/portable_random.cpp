#include "sins_sim/portable_random.hpp"

#include <cmath>
#include <cstdint>

namespace sins::sim {

namespace {

constexpr std::uint64_t golden_gamma = 0x9E3779B97F4A7C15ULL;

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + golden_gamma;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(seed + stream * golden_gamma);
}

double portable_log(double x) {
  // ln 2 = ln2_hi + ln2_lo; ln2_hi has its low 32 significand bits zero, so e * ln2_hi is exact
  // for every binary64 exponent e (fdlibm's split).
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double sqrt_half = 0.70710678118654752440;
  int e = 0;
  double m = std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1): exact
  if (m < sqrt_half) {
    m = 2.0 * m;  // exact
    e -= 1;
  }
  // m - 1 is exact (Sterbenz: m in [0.5, 2]).
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  // atanh(s)/s = sum_k s2^k / (2k + 1), k = 0..11, Horner from the smallest term.
  double p = 1.0 / 23.0;
  for (int k = 10; k >= 0; --k) {
    p = p * s2 + 1.0 / static_cast<double>(2 * k + 1);
  }
  const double ln_m = 2.0 * s * p;
  const double exponent = static_cast<double>(e);
  return exponent * ln2_hi + (exponent * ln2_lo + ln_m);
}

double PortableRandom::uniform() {
  constexpr double two_to_minus_53 = 1.0 / 9007199254740992.0;  // 2^-53, exact
  return static_cast<double>(engine_() >> 11U) * two_to_minus_53;
}

double PortableRandom::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  for (;;) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    if (s < 1.0 && s > 0.0) {
      const double f = std::sqrt(-2.0 * portable_log(s) / s);
      spare_ = v * f;
      has_spare_ = true;
      return u * f;
    }
  }
}

}  // namespace sins::sim
