// The navigation cycle as it flies: the seed's outlier filter on the raw sensor-axis samples, the
// seed unit's compensation (its axes and accelerometer positions, no calibration yet), and the
// navigation step. The host tools (`sins navigate --nav-frames`, `sins rt`) and the firmware use
// these two declarations, so they run the same cycle with the same settings.
#pragma once

#include <cstdint>

#include "sins/cycle/nav_cycle.hpp"
#include "sins/imu/compensation.hpp"
#include "sins/imu/outlier_filter.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/nav/state.hpp"

namespace sins::cycle {

// The outlier filter of docs/outlier-filter.md on raw samples S, with the seed's thresholds:
// rate samples (imu::SensorSample) or increments (imu::SensorIncrements, thresholds scaled by
// tau_s).
template <class S>
class SeedOutlierFilter;

template <class P>
class SeedOutlierFilter<imu::SensorSample<P>> {
 public:
  using filter_type = imu::OutlierFilter<P, imu::SensorSample<P>>;
  constexpr explicit SeedOutlierFilter(typename P::time /*tau_s*/)
      : filter_(imu::seed_rate_outlier_thresholds<P>()) {}
  constexpr typename filter_type::output_type filter(const imu::SensorSample<P>& s) {
    return filter_.filter(s);
  }
  [[nodiscard]] constexpr const imu::OutlierCounts& counts() const { return filter_.counts(); }

 private:
  filter_type filter_;
};

template <class P>
class SeedOutlierFilter<imu::SensorIncrements<P>> {
 public:
  using filter_type = imu::OutlierFilter<P, imu::SensorIncrements<P>>;
  constexpr explicit SeedOutlierFilter(typename P::time tau_s)
      : filter_(imu::seed_increment_outlier_thresholds<P>(tau_s)) {}
  constexpr typename filter_type::output_type filter(const imu::SensorIncrements<P>& s) {
    return filter_.filter(s);
  }
  [[nodiscard]] constexpr const imu::OutlierCounts& counts() const { return filter_.counts(); }

 private:
  filter_type filter_;
};

template <class P, template <class> class Scheme, CycleClock Clock = NoClock>
using OnboardNavCycle = NavCycle<P, Scheme, SeedOutlierFilter, Clock>;

// At most two sample periods per cycle: one on time and one to work off a backlog. An overrun is
// a cycle longer than budget_cycles counts of the cycle clock (0: no budget is checked).
inline constexpr std::uint8_t onboard_max_steps_per_cycle = 2U;

template <class P>
[[nodiscard]] constexpr CycleConfig<P> onboard_cycle_config(const nav::NavState<P>& initial,
                                                            typename P::time tau_s,
                                                            nav::VerticalMode vertical,
                                                            std::uint32_t budget_cycles = 0U) {
  return {initial,       tau_s,
          vertical,      imu::seed_unit<P>(tau_s),
          budget_cycles, onboard_max_steps_per_cycle};
}

}  // namespace sins::cycle
