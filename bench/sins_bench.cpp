// sins_bench: nanoseconds per operation of the kernel's scalar arithmetic and math functions.
//
// Each benchmark runs a dependent chain over a small ring of inputs, so the figure is the latency
// of one operation including loading its operands, not the throughput of independent operations.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "sins/math/fixed_math.hpp"
#include "sins/math/float_math.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

using Q32 = sins::Fixed<std::int32_t, 16>;
using Q64 = sins::Fixed<std::int64_t, 48>;

constexpr std::size_t kRing = 64;

// Inputs in [0.5, 1.5): the scale where navigation quantities live after normalisation.
template <class T>
std::array<T, kRing> make_inputs() {
  std::array<T, kRing> values{};
  for (std::size_t i = 0; i < kRing; ++i) {
    const double x = 0.5 + static_cast<double>(i) / static_cast<double>(kRing);
    if constexpr (sins::is_fixed_v<T>) {
      values[i] = sins::from_double<T>(x);
    } else {
      values[i] = static_cast<T>(x);
    }
  }
  return values;
}

template <class T, class Op>
void run_binary(benchmark::State& state, Op op) {
  const auto inputs = make_inputs<T>();
  T acc = inputs[0];
  std::size_t i = 0;
  for (auto _ : state) {
    acc = op(acc, inputs[i]);
    // Keep the chain bounded: re-seed from the inputs when it wanders off.
    if (!(acc < sins::from_int<T>(4)) || !(sins::from_int<T>(-4) < acc)) {
      acc = inputs[i];
    }
    benchmark::DoNotOptimize(acc);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class T>
void BM_mul(benchmark::State& state) {
  run_binary<T>(state, [](T a, T b) { return a * b; });
}
template <class T>
void BM_div(benchmark::State& state) {
  run_binary<T>(state, [](T a, T b) { return a / b; });
}

template <class T, class Op>
void run_unary(benchmark::State& state, Op op) {
  const auto inputs = make_inputs<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    T r = op(inputs[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class T>
void BM_sqrt(benchmark::State& state) {
  run_unary<T>(state, [](T x) { return sins::math::sqrt(x); });
}
template <class T>
void BM_sin(benchmark::State& state) {
  run_unary<T>(state, [](T x) { return sins::math::sin(x); });
}
template <class T>
void BM_cos(benchmark::State& state) {
  run_unary<T>(state, [](T x) { return sins::math::cos(x); });
}
template <class T>
void BM_atan2(benchmark::State& state) {
  const auto inputs = make_inputs<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    // Both signs of x so that every quadrant branch is taken in turn.
    const T x = (i & 1U) != 0U ? -inputs[(i + 7) % kRing] : inputs[(i + 7) % kRing];
    T r = sins::math::atan2(inputs[i], x);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

#define SINS_BENCH_ALL_TYPES(fn, label)      \
  BENCHMARK(fn<float>)->Name(label "/f32");  \
  BENCHMARK(fn<double>)->Name(label "/f64"); \
  BENCHMARK(fn<Q32>)->Name(label "/q32");    \
  BENCHMARK(fn<Q64>)->Name(label "/q64")

SINS_BENCH_ALL_TYPES(BM_mul, "mul");
SINS_BENCH_ALL_TYPES(BM_div, "div");
SINS_BENCH_ALL_TYPES(BM_sqrt, "sqrt");
SINS_BENCH_ALL_TYPES(BM_sin, "sin");
SINS_BENCH_ALL_TYPES(BM_cos, "cos");
SINS_BENCH_ALL_TYPES(BM_atan2, "atan2");

// --- navigation step and outputs ---------------------------------------------------------------

template <class T>
T from_host(double x) {
  if constexpr (sins::is_fixed_v<T>) {
    return sins::from_double<T>(x);
  } else {
    return static_cast<T>(x);
  }
}

// A carrier at 45 deg flying 200 m/s north-east with a gentle body rate: a representative state.
template <class P>
sins::nav::NavState<P> bench_state() {
  using A = typename P::angle;
  using V = typename P::vel;
  const sins::nav::InitialConditions<P> ic{
      from_host<A>(0.785), from_host<A>(0.2),
      from_host<A>(0.1),   from_host<typename P::height>(3000.0),
      from_host<V>(141.0), from_host<V>(141.0),
      from_host<V>(0.0),   from_host<A>(0.785),
      from_host<A>(0.02),  from_host<A>(-0.01)};
  return sins::nav::initial_state<P>(ic);
}

template <class P, template <class> class Scheme>
void BM_step(benchmark::State& state) {
  sins::nav::Navigator<P, Scheme> nav;
  nav.initialize(bench_state<P>(), from_host<typename P::time>(0.001),
                 sins::nav::VerticalMode::free);
  typename sins::nav::Navigator<P, Scheme>::sample_type s{};
  const double omega[3] = {0.01, -0.02, 0.015};
  const double f[3] = {0.3, 9.81, -0.2};
  if constexpr (std::is_same_v<decltype(s), sins::nav::IncrementSample<P>>) {
    for (int i = 0; i < 3; ++i) {
      s.dtheta_b_rad.v[i] = from_host<typename P::angle>(omega[i] * 0.001);
      s.dv_b_mps.v[i] = from_host<typename P::vel>(f[i] * 0.001);
    }
  } else {
    for (int i = 0; i < 3; ++i) {
      s.omega_ib_b_radps.v[i] = from_host<typename P::rate>(omega[i]);
      s.f_b_mps2.v[i] = from_host<typename P::accel>(f[i]);
    }
  }
  for (auto _ : state) {
    nav.step(s);
    benchmark::DoNotOptimize(&nav);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class P>
void BM_outputs(benchmark::State& state) {
  const sins::nav::NavState<P> s = bench_state<P>();
  for (auto _ : state) {
    auto out = sins::nav::outputs<P>(s);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

using sins::nav::CompensatedIncrements;
using sins::nav::CompensatedRates;
using sins::nav::PresetF32;
using sins::nav::PresetF64;
using sins::nav::PresetQ64;
using sins::nav::PresetQ64Wrap;
using sins::nav::SeedRates;

BENCHMARK(BM_step<PresetF32, SeedRates>)->Name("step/f32/seed");
BENCHMARK(BM_step<PresetF64, SeedRates>)->Name("step/f64/seed");
BENCHMARK(BM_step<PresetQ64, SeedRates>)->Name("step/q64/seed");
BENCHMARK(BM_step<PresetF32, CompensatedIncrements>)->Name("step/f32/compensated");
BENCHMARK(BM_step<PresetF64, CompensatedIncrements>)->Name("step/f64/compensated");
BENCHMARK(BM_step<PresetQ64, CompensatedIncrements>)->Name("step/q64/compensated");
BENCHMARK(BM_step<PresetF32, CompensatedRates>)->Name("step/f32/compensated-rates");
BENCHMARK(BM_step<PresetF64, CompensatedRates>)->Name("step/f64/compensated-rates");
BENCHMARK(BM_step<PresetQ64, CompensatedRates>)->Name("step/q64/compensated-rates");
// q64's formats wrapping instead of saturating (sins::nav::PresetQ64Wrap): what saturation costs.
BENCHMARK(BM_step<PresetQ64Wrap, SeedRates>)->Name("step/q64-wrap/seed");
BENCHMARK(BM_step<PresetQ64Wrap, CompensatedIncrements>)->Name("step/q64-wrap/compensated");
BENCHMARK(BM_step<PresetQ64Wrap, CompensatedRates>)->Name("step/q64-wrap/compensated-rates");
BENCHMARK(BM_outputs<PresetF32>)->Name("outputs/f32");
BENCHMARK(BM_outputs<PresetF64>)->Name("outputs/f64");
BENCHMARK(BM_outputs<PresetQ64>)->Name("outputs/q64");

}  // namespace

BENCHMARK_MAIN();
