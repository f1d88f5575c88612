// The number of points of the MPFR accuracy sweeps in the kernel's math tests. The plain test
// build sweeps the full million; under ASan and UBSan, where a sweep checks memory and undefined
// behaviour rather than accuracy, a tenth of it keeps the run short.
#pragma once

#include "sins/accuracy/harness.hpp"

namespace sins::test {

#if defined(SINS_SANITIZED_BUILD)
inline constexpr auto kSweepPoints = sins::accuracy::kDefaultPoints / 10U;
#else
inline constexpr auto kSweepPoints = sins::accuracy::kDefaultPoints;
#endif

}  // namespace sins::test
