// PortableRandom (host_sim/sensor/include/sins_sim/portable_random.hpp): the same deviates on
// every standard library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>

#include "sins_sim/portable_random.hpp"

namespace {

using sins::sim::PortableRandom;

TEST(PortableRandom, FirstFourNormalDeviatesOfSeed1AreTheGoldenValues) {
  // Printed once with %.17g from this implementation (mt19937_64, 53-bit uniforms, polar method,
  // portable_log). They depend only on IEEE-754 double arithmetic and the standard's definition
  // of mt19937_64, so every conforming library and compiler must reproduce them bit for bit.
  PortableRandom rng(1U);
  EXPECT_EQ(rng.normal(), -0.039399956754155308);
  EXPECT_EQ(rng.normal(), -0.38683176162103949);
  EXPECT_EQ(rng.normal(), -0.24894784633514516);
  EXPECT_EQ(rng.normal(), 0.68682363917932521);
}

TEST(PortableRandom, EngineIsTheStandardMt19937_64) {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
  // PortableRandom(seed) exposes the same engine seeded with `seed`.
  PortableRandom rng(std::mt19937_64::default_seed);
  for (int i = 0; i < 9999; ++i) {
    (void)rng.next_u64();
  }
  EXPECT_EQ(rng.next_u64(), 9981545732273789042ULL);
}

TEST(PortableRandom, UniformsLieOnThe53BitGridOfZeroToOne) {
  PortableRandom rng(1U);
  EXPECT_EQ(rng.uniform(), 0.13387664401253263);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double scaled = std::ldexp(u, 53);
    ASSERT_EQ(scaled, std::floor(scaled));
  }
}

TEST(PortableRandom, SplitMixStreamSeedsAreDistinct) {
  // The first output of SplitMix64 started at 0 (the published reference sequence).
  EXPECT_EQ(sins::sim::splitmix64(0U), 0xE220A8397B1DCDAFULL);
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed = 0; seed < 16U; ++seed) {
    for (std::uint64_t stream = 0; stream < 8U; ++stream) {
      seeds.insert(sins::sim::stream_seed(seed, stream));
    }
  }
  EXPECT_EQ(seeds.size(), 16U * 8U);
}

TEST(PortableLog, WithinFourUlpOfTheLibraryLogarithm) {
  PortableRandom rng(5U);
  double worst_ulp = 0.0;
  for (int i = 0; i < 100000; ++i) {
    double x = rng.uniform();
    if (x == 0.0) {
      continue;
    }
    if (i % 3 == 0) {
      x = std::ldexp(x, -static_cast<int>(rng.next_u64() % 1000U));  // tiny arguments
    } else if (i % 3 == 1) {
      x = 1.0 + (x - 0.5) * 1e-6;  // near 1, where ln x is small
    }
    const double reference = std::log(x);
    if (reference == 0.0) {
      EXPECT_EQ(sins::sim::portable_log(x), 0.0);
      continue;
    }
    const double ulp = std::nextafter(std::abs(reference), INFINITY) - std::abs(reference);
    const double err = std::abs(sins::sim::portable_log(x) - reference) / ulp;
    worst_ulp = std::max(worst_ulp, err);
  }
  EXPECT_LE(worst_ulp, 4.0);
  EXPECT_EQ(sins::sim::portable_log(1.0), 0.0);
}

TEST(PortableRandom, NormalDeviatesHaveStandardNormalMoments) {
  PortableRandom rng(2024U);
  const int n = 100000;
  double sum = 0.0;
  double sum2 = 0.0;
  double sum4 = 0.0;
  int within_one_sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    if (std::abs(z) < 1.0) {
      ++within_one_sigma;
    }
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_LT(std::abs(mean), 4.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of N(0, 1); its standard error here is 0.03
  EXPECT_NEAR(static_cast<double>(within_one_sigma) / n, 0.682689, 0.006);
}

}  // namespace
