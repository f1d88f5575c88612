// Checks one end-to-end run of `sins imu-emulator` into `sins rt` (tests/rt/pty_e2e.sh):
//   rt_e2e_check RT_FRAMES RT_STATS OFFLINE_FRAMES OFFLINE_COUNTS FAULT_LOG
// - every frame `sins rt` wrote is a valid navigation frame, and each one that stepped carries
//   the same navigation payload as the offline cycle (`sins navigate --nav-frames` on the bytes
//   the emulator sent) after the same number of steps; the step totals agree;
// - the real-time link counters equal the offline ones, and the ones the emulator's fault log
//   predicts (clean run: nothing lost, nothing dropped);
// - no byte was lost in either UART.
// Prints the figures; exits 1 with the reasons if anything differs.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sins_test/nav_steps.hpp"

namespace {

using Json = nlohmann::json;
int failures = 0;

void fail(const std::string& what) {
  std::fprintf(stderr, "rt_e2e_check: %s\n", what.c_str());
  ++failures;
}

std::vector<std::uint8_t> read_bytes(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(std::string(path) + ": cannot open");
    return {};
  }
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Json read_json(const char* path) {
  std::ifstream in(path);
  if (!in) {
    fail(std::string(path) + ": cannot open");
    return Json::object();
  }
  return Json::parse(in);
}

std::vector<sins_test::NavStep> walk(const std::vector<std::uint8_t>& bytes, const char* what) {
  std::vector<sins_test::NavStep> steps;
  if (bytes.size() % sins::proto::nav_frame_size != 0U) {
    fail(std::string(what) + ": not a whole number of 64-byte navigation frames");
  }
  sins_test::NavStepWalker walker;
  for (std::size_t at = 0; at + sins::proto::nav_frame_size <= bytes.size();
       at += sins::proto::nav_frame_size) {
    std::uint8_t frame[sins::proto::nav_frame_size];
    for (std::size_t k = 0; k < sins::proto::nav_frame_size; ++k) {
      frame[k] = bytes[at + k];
    }
    sins_test::NavStep s{};
    if (!walker.next(frame, s)) {
      fail(std::string(what) + ": frame " + std::to_string(at / 64U) + " has a bad sync or CRC");
      continue;
    }
    steps.push_back(s);
  }
  return steps;
}

void expect_equal(const Json& a, const Json& b, const std::string& what) {
  if (a != b) {
    fail(what + ": " + a.dump() + " != " + b.dump());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr,
                 "usage: rt_e2e_check RT_FRAMES RT_STATS OFFLINE_FRAMES OFFLINE_COUNTS "
                 "FAULT_LOG\n");
    return 2;
  }
  const auto rt = walk(read_bytes(argv[1]), argv[1]);
  const Json rt_stats = read_json(argv[2]);
  const auto offline = walk(read_bytes(argv[3]), argv[3]);
  const Json offline_counts = read_json(argv[4]);
  const Json faults = read_json(argv[5]);
  if (failures != 0) {
    return 1;
  }

  // 1. The solution, step by step.
  std::uint64_t compared = 0;
  std::uint64_t mismatched = 0;
  std::uint64_t two_step_frames = 0;
  for (const auto& s : offline) {
    if (s.samples != 1U) {
      fail("offline frames must step once each");
      break;
    }
  }
  for (const auto& s : rt) {
    if (s.samples == 0U) {
      continue;
    }
    ++compared;
    two_step_frames += s.samples == 2U ? 1U : 0U;
    if (s.step > offline.size()) {
      ++mismatched;
      continue;
    }
    const auto& ref = offline[s.step - 1U];
    for (std::size_t k = 0; k < sins_test::nav_payload_size; ++k) {
      if (s.payload[k] != ref.payload[k]) {
        if (mismatched < 5U) {
          fail("step " + std::to_string(s.step) + ": the real-time solution differs from offline");
        }
        ++mismatched;
        break;
      }
    }
  }
  const std::uint64_t rt_steps = rt.empty() ? 0U : rt.back().step;
  if (mismatched != 0U) {
    fail(std::to_string(mismatched) + " of " + std::to_string(compared) +
         " stepped frames differ from offline");
  }
  if (rt_steps != offline.size()) {
    fail("steps: real time " + std::to_string(rt_steps) + ", offline " +
         std::to_string(offline.size()));
  }

  // 2. The link counters: real time = offline = predicted from the injected faults.
  expect_equal(rt_stats["link"], offline_counts["link"], "link counters, real time vs offline");
  expect_equal(rt_stats["cycle"]["samples_held"], offline_counts["cycle"]["samples_held"],
               "held samples, real time vs offline");
  expect_equal(rt_stats["cycle"]["spikes_removed"], offline_counts["cycle"]["spikes_removed"],
               "spikes removed, real time vs offline");
  const Json& link = rt_stats["link"];
  const Json& expected = faults["expected_link"];
  for (const char* key :
       {"good_frames", "resyncs", "sequence_gaps", "frames_lost", "bytes_dropped"}) {
    expect_equal(link[key], expected[key], std::string("link ") + key + " vs the faults injected");
  }
  if (link["crc_errors"].get<std::uint64_t>() <
      expected["crc_errors_at_least"].get<std::uint64_t>()) {
    fail("crc_errors " + link["crc_errors"].dump() + " < corrupted frames " +
         expected["crc_errors_at_least"].dump());
  }

  // 3. Nothing lost in the UARTs.
  expect_equal(rt_stats["uart"]["rx_overruns"], Json(0), "rt receive overruns");
  expect_equal(rt_stats["uart"]["rx_bytes"], faults["bytes_sent"], "bytes received vs sent");
  expect_equal(faults["uart"]["tx_overruns"], Json(0), "emulator transmit overruns");

  const Json& injected = faults["injected"];
  std::printf(
      "rt_e2e_check: %llu frames in, %s corrupted, %s dropped, %s garbage bursts (%s bytes)\n"
      "  counted: good %s, crc errors %s, resyncs %s, gaps %s, lost %s, bytes dropped %s\n"
      "  %llu stepped frames compared (%llu with two steps), %llu steps, %llu mismatches\n"
      "  %.1f frames/s; cycle time p50 %s ns, p99.9 %s ns, max %s ns; late ticks %s\n",
      static_cast<unsigned long long>(injected["frames_in"].get<std::uint64_t>()),
      injected["frames_corrupted"].dump().c_str(), injected["frames_dropped"].dump().c_str(),
      injected["garbage_bursts"].dump().c_str(), injected["garbage_bytes"].dump().c_str(),
      link["good_frames"].dump().c_str(), link["crc_errors"].dump().c_str(),
      link["resyncs"].dump().c_str(), link["sequence_gaps"].dump().c_str(),
      link["frames_lost"].dump().c_str(), link["bytes_dropped"].dump().c_str(),
      static_cast<unsigned long long>(compared), static_cast<unsigned long long>(two_step_frames),
      static_cast<unsigned long long>(rt_steps), static_cast<unsigned long long>(mismatched),
      rt_stats["frames_per_s"].get<double>(), rt_stats["cycle_time_ns"]["p50"].dump().c_str(),
      rt_stats["cycle_time_ns"]["p99_9"].dump().c_str(),
      rt_stats["cycle_time_ns"]["max"].dump().c_str(), rt_stats["late_ticks"].dump().c_str());
  return failures == 0 ? 0 : 1;
}
