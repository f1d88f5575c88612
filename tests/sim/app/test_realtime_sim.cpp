// The real-time cycle on the simulation backend (sins/platform/sim): virtual time, a scripted
// UART, link faults from the FaultInjector, and stalls of the line. Whatever the faults and the
// timing, the navigation after step N must be bit-identical to the offline cycle on the same
// bytes, and the parser must count exactly the faults the injector reports.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "sins/platform/rt_cycle.hpp"
#include "sins/platform/sim/backend.hpp"
#include "sins/platform/sim/fault_injector.hpp"
#include "sins_sim/app/commands.hpp"
#include "sins_sim/app/realtime.hpp"
#include "sins_test/errors.hpp"
#include "sins_test/nav_steps.hpp"

namespace {

namespace fs = std::filesystem;
namespace sim = sins::platform::sim;
using sins::proto::imu_frame_size;
using sins::proto::nav_frame_size;

struct Payload {
  std::uint8_t bytes[sins_test::nav_payload_size];
  bool operator==(const Payload&) const = default;
};

Payload payload_of(const sins_test::NavStep& s) {
  Payload p{};
  for (std::size_t k = 0; k < sins_test::nav_payload_size; ++k) {
    p.bytes[k] = s.payload[k];
  }
  return p;
}

sins::sim::app::OnboardSetup setup_for(const char* scenario, double duration_s,
                                       sins::sim::NavPreset preset,
                                       std::vector<std::uint8_t>& frames) {
  sins::sim::Scenario s = sins::sim::load_scenario(fs::path(SINS_EXAMPLES_DIR) / scenario);
  s.duration_s = duration_s;
  frames = sins::sim::app::scenario_frame_bytes(s, false);
  sins::sim::NavSettings nav = s.nav;
  nav.preset = preset;
  nav.height = sins::sim::HeightMode::fixed;  // the link carries no external height for "damped"
  return sins::sim::app::onboard_setup(s, nav);
}

// The offline cycle, one byte per cycle and one step at most: the solution after every step.
std::vector<Payload> offline_steps(sins::sim::app::OnboardSetup setup,
                                   const std::vector<std::uint8_t>& bytes,
                                   sins::proto::ImuParserCounters& link) {
  std::vector<Payload> steps;
  setup.max_steps_per_cycle = 1U;
  sins::sim::app::with_onboard_cycle(setup, [&](auto& cycle) {
    sins_test::NavStepWalker walker;
    std::uint8_t frame[nav_frame_size];
    sins_test::NavStep step{};
    for (const std::uint8_t b : bytes) {
      if (cycle.run(&b, 1U, frame) != 0U) {
        EXPECT_TRUE(walker.next(frame, step));
        steps.push_back(payload_of(step));
      }
    }
    while (cycle.backlog() > 0U) {
      if (cycle.run(nullptr, 0U, frame) != 0U) {
        EXPECT_TRUE(walker.next(frame, step));
        steps.push_back(payload_of(step));
      }
    }
    link = cycle.link_counts();
  });
  return steps;
}

struct RealTimeRun {
  std::uint64_t steps = 0;
  std::uint64_t frames_compared = 0;
  std::uint64_t frames_with_two_steps = 0;
  std::uint64_t mismatches = 0;
  sins::proto::ImuParserCounters link{};
  sins::platform::UartCounters uart{};
  std::uint32_t samples_held = 0;
};

// The real-time cycle on virtual time: the faulty stream arrives at 921600 baud (92160 bytes/s),
// one frame's bytes per millisecond, with the given stalls of the line.
RealTimeRun real_time(const sins::sim::app::OnboardSetup& setup,
                      const std::vector<std::uint8_t>& frames, const sim::FaultPlan& plan,
                      const std::vector<std::pair<std::uint64_t, std::uint64_t>>& stalls,
                      const std::vector<Payload>* reference, std::vector<std::uint8_t>* sent,
                      sim::FaultLog* log) {
  RealTimeRun run;
  sim::VirtualClock::reset();
  sim::ScriptedUart<4096> uart(92160U);
  sim::FaultInjector injector(plan);
  std::uint8_t out[sim::FaultInjector::max_output_bytes];
  const std::size_t n_frames = frames.size() / imu_frame_size;
  for (std::size_t m = 0; m < n_frames; ++m) {
    std::uint8_t frame[imu_frame_size];
    for (std::size_t k = 0; k < imu_frame_size; ++k) {
      frame[k] = frames[m * imu_frame_size + k];
    }
    const std::size_t n = injector.apply(frame, out);
    uart.script(out, n, (m + 1U) * 1000000U);
    sent->insert(sent->end(), out, out + n);
  }
  for (const auto& [from, to] : stalls) {
    uart.stall(from, to);
  }
  *log = injector.log();
  sins::sim::app::with_onboard_cycle<sim::VirtualCycleCounter>(setup, [&](auto& cycle) {
    using Cycle = std::remove_reference_t<decltype(cycle)>;
    sins::platform::RealTimeCycle<Cycle> rt;
    sim::VirtualTick tick;
    sins_test::NavStepWalker walker;
    sins_test::NavStep step{};
    // Until every byte has arrived and been stepped, and a little after.
    std::uint32_t idle = 0;
    while (idle < 20U) {
      const auto r = rt.once(cycle, tick, uart);
      EXPECT_TRUE(walker.next(r.frame, step));
      if (r.stepped > 0U && reference != nullptr) {
        ++run.frames_compared;
        run.frames_with_two_steps += r.stepped == 2U ? 1U : 0U;
        if (step.step > reference->size() || !(payload_of(step) == (*reference)[step.step - 1U])) {
          ++run.mismatches;
        }
      }
      idle = uart.in_flight() == 0U && cycle.backlog() == 0U && r.bytes_in == 0U ? idle + 1U : 0U;
    }
    run.steps = walker.steps();
    run.link = cycle.link_counts();
    run.uart = uart.counters();
    run.samples_held = cycle.counts().samples_held;
  });
  return run;
}

void expect_link_counts_predicted(const sins::proto::ImuParserCounters& c, const sim::FaultLog& f) {
  EXPECT_EQ(c.good_frames, f.frames_in - f.frames_dropped - f.frames_corrupted);
  EXPECT_GE(c.crc_errors, f.frames_corrupted);
  EXPECT_EQ(c.resyncs, f.frames_corrupted + f.garbage_bursts);
  EXPECT_EQ(c.sequence_gaps, f.frames_dropped + f.frames_corrupted);
  EXPECT_EQ(c.frames_lost, f.frames_dropped + f.frames_corrupted);
  EXPECT_EQ(c.bytes_dropped, 32U * f.frames_corrupted + f.garbage_bytes);
}

class RealTimeOnSimBackend : public ::testing::TestWithParam<sins::sim::NavPreset> {};

TEST_P(RealTimeOnSimBackend, FaultsAndStallsLeaveTheSolutionBitIdenticalToOffline) {
  std::vector<std::uint8_t> frames;
  const auto setup = setup_for("sar_flight.toml", 6.0, GetParam(), frames);
  sim::FaultPlan plan;
  plan.corrupt_per_s = 5.0;
  plan.drop_per_s = 5.0;
  plan.garbage_per_s = 3.0;
  plan.seed = 11U;
  // A 7 ms and a 40 ms stall: the bytes due meanwhile arrive at once, and the cycle works off
  // the backlog at one extra frame per cycle.
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> stalls = {{1500000000U, 1507000000U},
                                                                       {3200000000U, 3240000000U}};
  // The faulty byte stream first, then its offline solution, then the real-time run against it.
  std::vector<std::uint8_t> sent;
  sim::FaultLog log{};
  (void)real_time(setup, frames, plan, stalls, nullptr, &sent, &log);
  sins::proto::ImuParserCounters offline_link{};
  const std::vector<Payload> reference = offline_steps(setup, sent, offline_link);

  std::vector<std::uint8_t> sent_again;
  sim::FaultLog log_again{};
  const RealTimeRun run =
      real_time(setup, frames, plan, stalls, &reference, &sent_again, &log_again);
  ASSERT_EQ(sent_again, sent);  // the injector is reproducible

  EXPECT_GT(log.frames_corrupted, 10U);
  EXPECT_GT(log.frames_dropped, 10U);
  EXPECT_GT(log.garbage_bursts, 5U);
  expect_link_counts_predicted(run.link, log);
  expect_link_counts_predicted(offline_link, log);
  EXPECT_EQ(run.uart.rx_overruns, 0U);
  EXPECT_EQ(run.samples_held, log.frames_dropped + log.frames_corrupted);
  EXPECT_EQ(run.steps, reference.size());
  EXPECT_EQ(run.mismatches, 0U);
  EXPECT_GT(run.frames_with_two_steps, 30U);  // the stalls were worked off two steps a cycle
  EXPECT_GT(run.frames_compared, 5000U);
}

TEST_P(RealTimeOnSimBackend, CleanStreamLosesNothing) {
  std::vector<std::uint8_t> frames;
  const auto setup = setup_for("stationary_lab.toml", 2.0, GetParam(), frames);
  std::vector<std::uint8_t> sent;
  sim::FaultLog log{};
  (void)real_time(setup, frames, sim::FaultPlan{}, {}, nullptr, &sent, &log);
  ASSERT_EQ(sent, frames);
  sins::proto::ImuParserCounters offline_link{};
  const std::vector<Payload> reference = offline_steps(setup, sent, offline_link);
  std::vector<std::uint8_t> sent_again;
  const RealTimeRun run =
      real_time(setup, frames, sim::FaultPlan{}, {}, &reference, &sent_again, &log);
  EXPECT_EQ(run.link.good_frames, 2000U);
  EXPECT_EQ(run.link.frames_lost, 0U);
  EXPECT_EQ(run.link.crc_errors, 0U);
  EXPECT_EQ(run.link.resyncs, 0U);
  EXPECT_EQ(run.link.bytes_dropped, 0U);
  // The filter's delay: the last three samples are not stepped yet.
  EXPECT_EQ(run.steps, 2000U - 3U);
  EXPECT_EQ(run.mismatches, 0U);
  EXPECT_EQ(run.frames_compared, run.steps);
}

INSTANTIATE_TEST_SUITE_P(Presets, RealTimeOnSimBackend,
                         ::testing::Values(sins::sim::NavPreset::f32, sins::sim::NavPreset::f64,
                                           sins::sim::NavPreset::q64),
                         [](const auto& param_info) {
                           return std::string(param_info.param == sins::sim::NavPreset::f32 ? "f32"
                                              : param_info.param == sins::sim::NavPreset::f64
                                                  ? "f64"
                                                  : "q64");
                         });

}  // namespace

namespace {

using sins_test::error_of;

TEST(RealTimeCommands, BadInputsNameTheInputAndTheRemedy) {
  const fs::path scenario = fs::path(SINS_EXAMPLES_DIR) / "stationary_lab.toml";

  sins::sim::app::RtOptions rt;
  rt.tty = "/dev/sins-no-such-port";
  rt.scenario = scenario;
  rt.status = false;
  const std::string no_port = error_of([&] { sins::sim::app::rt_command(rt); });
  EXPECT_NE(no_port.find("/dev/sins-no-such-port"), std::string::npos) << no_port;

  rt.overrides.height = "damped";
  const std::string damped = error_of([&] { sins::sim::app::rt_command(rt); });
  EXPECT_NE(damped.find("--height fixed"), std::string::npos) << damped;

  sins::sim::app::EmulatorOptions emu;
  emu.scenario = scenario;
  emu.status = false;
  const std::string no_line = error_of([&] { sins::sim::app::imu_emulator_command(emu); });
  EXPECT_NE(no_line.find("--tty"), std::string::npos) << no_line;
  EXPECT_NE(no_line.find("--pty"), std::string::npos) << no_line;

  emu.tty = "/dev/sins-no-such-port";
  for (const char* spec : {"corrupt=abc", "corrupt", "shake=3", "garbage-bytes=0", "drop=400"}) {
    emu.faults = spec;
    const std::string bad = error_of([&] { sins::sim::app::imu_emulator_command(emu); });
    EXPECT_NE(bad.find("--faults"), std::string::npos) << spec << ": " << bad;
  }
  emu.faults = "";
  emu.duration_s = 1e6;
  const std::string too_long = error_of([&] { sins::sim::app::imu_emulator_command(emu); });
  EXPECT_NE(too_long.find("--duration"), std::string::npos) << too_long;
}

}  // namespace
