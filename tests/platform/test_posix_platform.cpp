// The posix backend (sins/platform/posix/): the clocks, the periodic tick, and serial ports on
// ptys: bytes both ways in order, the counters, receive and transmit overruns, and the errors of a
// bad device or baud. No test bounds a duration from above: only "at least" is asserted.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sins/platform/posix/backend.hpp"
#include "sins_test/errors.hpp"

namespace {

using namespace std::chrono_literals;
using sins::platform::UartCounters;
using sins::platform::posix::adopt_fd;
using sins::platform::posix::BasicSerialPort;
using sins::platform::posix::CycleCounter;
using sins::platform::posix::MonotonicClock;
using sins::platform::posix::PeriodicTick;
using sins::platform::posix::SerialPort;

// A pty pair: the test holds the master, a port opens the slave by its path.
class Pty {
 public:
  Pty() {
    if (::openpty(&master_, &slave_, nullptr, nullptr, nullptr) != 0) {
      throw std::runtime_error("openpty failed");
    }
    char name[256] = {};
    if (::ttyname_r(slave_, name, sizeof name) != 0) {
      throw std::runtime_error("ttyname_r failed");
    }
    slave_path_ = name;
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  ~Pty() {
    if (master_ >= 0) {
      ::close(master_);
    }
    ::close(slave_);
  }

  [[nodiscard]] int master() const { return master_; }
  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
  int release_master() {
    const int fd = master_;
    master_ = -1;
    return fd;
  }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

std::vector<std::uint8_t> pseudo_random_bytes(std::size_t n, std::uint32_t seed) {
  std::vector<std::uint8_t> bytes(n);
  std::uint32_t x = seed;
  for (auto& b : bytes) {
    x = x * 1664525U + 1013904223U;
    b = static_cast<std::uint8_t>(x >> 24U);
  }
  return bytes;
}

void write_all(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    ASSERT_GT(n, 0) << "write to the pty master failed";
    done += static_cast<std::size_t>(n);
  }
}

// Up to n bytes from fd; stops early when nothing arrives for 10 s.
std::vector<std::uint8_t> read_from_fd(int fd, std::size_t n) {
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[4096];
  while (bytes.size() < n) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1U, 10'000) <= 0) {
      break;
    }
    const std::size_t want = n - bytes.size() < sizeof chunk ? n - bytes.size() : sizeof chunk;
    const ssize_t got = ::read(fd, chunk, want);
    if (got <= 0) {
      break;
    }
    bytes.insert(bytes.end(), chunk, chunk + got);
  }
  return bytes;
}

// Waits (up to 10 s) for done() to hold.
bool eventually(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Up to n bytes from a port's read(); stops early when nothing arrives for 10 s.
template <class Port>
std::vector<std::uint8_t> read_from_port(Port& port, std::size_t n) {
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[512];
  auto last = std::chrono::steady_clock::now();
  while (bytes.size() < n && std::chrono::steady_clock::now() - last < 10s) {
    const std::size_t got = port.read(chunk, sizeof chunk);
    if (got == 0U) {
      std::this_thread::sleep_for(1ms);
      continue;
    }
    bytes.insert(bytes.end(), chunk, chunk + got);
    last = std::chrono::steady_clock::now();
  }
  return bytes;
}

template <class F>
std::string message_of(F&& open) {
  return sins_test::error_of<std::runtime_error>(open);
}

TEST(PosixClock, NeverDecreases) {
  std::uint64_t previous = MonotonicClock::now_ns();
  for (int k = 0; k < 1000; ++k) {
    const std::uint64_t now = MonotonicClock::now_ns();
    ASSERT_GE(now, previous);
    previous = now;
  }
}

TEST(PosixClock, CyclesAreTheClockNanosecondsModulo2To32) {
  EXPECT_EQ(CycleCounter::cycles_per_second(), 1'000'000'000U);
  const std::uint32_t before = CycleCounter::cycles();
  const auto ns = static_cast<std::uint32_t>(MonotonicClock::now_ns());
  const std::uint32_t after = CycleCounter::cycles();
  EXPECT_LE(static_cast<std::uint32_t>(ns - before), static_cast<std::uint32_t>(after - before));
}

TEST(PosixTick, ReportsAtLeastOnePeriodAndNeverReturnsEarly) {
  const std::uint64_t t0 = MonotonicClock::now_ns();
  PeriodicTick tick;  // 1 ms
  EXPECT_EQ(tick.period_ns(), 1'000'000U);
  std::uint64_t periods = 0;
  for (int k = 0; k < 20; ++k) {
    const std::uint32_t n = tick.wait();
    ASSERT_GE(n, 1U);
    periods += n;
    // The grid started after t0, and wait() returns only after the boundaries it counted.
    ASSERT_GE(MonotonicClock::now_ns() - t0, periods * tick.period_ns());
  }
}

TEST(PosixTick, ALateCallerIsToldHowManyPeriodsPassed) {
  PeriodicTick tick(2'000'000U);
  ASSERT_GE(tick.wait(), 1U);
  std::this_thread::sleep_for(std::chrono::nanoseconds(11'000'000));  // 5.5 periods
  EXPECT_GE(tick.wait(), 5U);
  EXPECT_GE(tick.wait(), 1U);
  tick.start();
  std::this_thread::sleep_for(5ms);
  EXPECT_GE(tick.wait(), 2U);
}

TEST(PosixTick, AZeroPeriodIsRejected) {
  EXPECT_THROW(PeriodicTick(0U), std::invalid_argument);
}

TEST(PosixSerialPort, BytesCrossAPtyInOrderBothWays) {
  Pty pty;
  // A receive ring larger than the whole stream, so that a slow test thread loses nothing.
  BasicSerialPort<(1U << 17U)> port(pty.slave_path(), 921600U);

  const std::vector<std::uint8_t> in = pseudo_random_bytes(100'000U, 1U);
  std::thread feeder([&] { write_all(pty.master(), in); });
  const std::vector<std::uint8_t> received = read_from_port(port, in.size());
  feeder.join();
  ASSERT_EQ(received.size(), in.size());
  EXPECT_TRUE(received == in);

  const std::vector<std::uint8_t> out = pseudo_random_bytes(50'000U, 2U);
  ASSERT_EQ(port.write(out.data(), out.size()), out.size());
  const std::vector<std::uint8_t> sent = read_from_fd(pty.master(), out.size());
  ASSERT_EQ(sent.size(), out.size());
  EXPECT_TRUE(sent == out);
  EXPECT_TRUE(port.flush(10s));

  const UartCounters c = port.counters();
  EXPECT_EQ(c.rx_bytes, 100'000U);
  EXPECT_EQ(c.rx_overruns, 0U);
  EXPECT_EQ(c.tx_bytes, 50'000U);
  EXPECT_EQ(c.tx_overruns, 0U);
  EXPECT_EQ(port.io_error(), "");
}

TEST(PosixSerialPort, AFullReceiveRingCountsOverruns) {
  Pty pty;
  BasicSerialPort<64U, 64U> port(pty.slave_path(), 115200U);
  const std::vector<std::uint8_t> in = pseudo_random_bytes(1000U, 3U);
  write_all(pty.master(), in);
  ASSERT_TRUE(eventually([&] {
    const UartCounters c = port.counters();
    return c.rx_bytes + c.rx_overruns >= 1000U;
  }));
  const UartCounters c = port.counters();
  EXPECT_EQ(c.rx_bytes + c.rx_overruns, 1000U);
  EXPECT_GT(c.rx_overruns, 0U);
  // Nobody read: the ring kept the first 64 bytes and dropped the newer ones.
  EXPECT_EQ(c.rx_bytes, 64U);
  std::uint8_t kept[100];
  ASSERT_EQ(port.read(kept, sizeof kept), 64U);
  EXPECT_TRUE(std::equal(kept, kept + 64, in.begin()));
}

TEST(PosixSerialPort, AFullTransmitRingTakesAPrefixAndCountsTheRest) {
  Pty pty;
  BasicSerialPort<64U, 64U> port(pty.slave_path(), 115200U);
  const std::vector<std::uint8_t> out = pseudo_random_bytes(1000U, 4U);
  ASSERT_EQ(port.write(out.data(), out.size()), 64U);
  const UartCounters c = port.counters();
  EXPECT_EQ(c.tx_bytes, 64U);
  EXPECT_EQ(c.tx_overruns, 936U);
  EXPECT_TRUE(port.flush(10s));
  const std::vector<std::uint8_t> sent = read_from_fd(pty.master(), 64U);
  ASSERT_EQ(sent.size(), 64U);
  EXPECT_TRUE(std::equal(sent.begin(), sent.end(), out.begin()));
}

TEST(PosixSerialPort, AnAdoptedPtyMasterTalksToItsSlave) {
  Pty pty;
  SerialPort slave(pty.slave_path(), 4'000'000U);
  SerialPort master(adopt_fd, pty.release_master(), "pty master");
  EXPECT_EQ(master.device(), "pty master");

  const std::vector<std::uint8_t> down = pseudo_random_bytes(3000U, 5U);
  ASSERT_EQ(master.write(down.data(), down.size()), down.size());
  EXPECT_TRUE(read_from_port(slave, down.size()) == down);

  const std::vector<std::uint8_t> up = pseudo_random_bytes(2000U, 6U);
  ASSERT_EQ(slave.write(up.data(), up.size()), up.size());
  EXPECT_TRUE(slave.flush(10s));
  EXPECT_TRUE(read_from_port(master, up.size()) == up);
  EXPECT_EQ(master.counters().rx_bytes, 2000U);
  EXPECT_EQ(slave.counters().rx_bytes, 3000U);
}

TEST(PosixSerialPort, EveryListedBaudOpens) {
  Pty pty;
  for (const std::uint32_t baud : {9600U, 115200U, 230400U, 460800U, 921600U, 1'000'000U,
                                   1'500'000U, 2'000'000U, 3'000'000U, 4'000'000U}) {
    EXPECT_NO_THROW(SerialPort(pty.slave_path(), baud)) << baud;
  }
}

TEST(PosixSerialPort, AMissingDeviceIsNamedInTheError) {
  const std::string message =
      message_of([] { SerialPort port("/dev/ttyNO-SUCH-SINS-DEVICE", 115200U); });
  EXPECT_NE(message.find("/dev/ttyNO-SUCH-SINS-DEVICE"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
}

TEST(PosixSerialPort, AnUnsupportedBaudIsNamedInTheError) {
  Pty pty;
  const std::string message = message_of([&] { SerialPort port(pty.slave_path(), 123456U); });
  EXPECT_NE(message.find(pty.slave_path()), std::string::npos) << message;
  EXPECT_NE(message.find("123456"), std::string::npos) << message;
  EXPECT_NE(message.find("921600"), std::string::npos) << message;  // the list to choose from
}

TEST(PosixSerialPort, ANonTerminalIsRejected) {
  const std::string message = message_of([] { SerialPort port("/dev/null", 115200U); });
  EXPECT_NE(message.find("/dev/null: not a serial device"), std::string::npos) << message;

  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  const std::string adopted = message_of([&] { SerialPort port(adopt_fd, ends[0], "a pipe"); });
  EXPECT_NE(adopted.find("a pipe: not a serial device"), std::string::npos) << adopted;
  EXPECT_EQ(::fcntl(ends[0], F_GETFD), -1);  // the port closed the descriptor it took over
  ::close(ends[1]);
}

}  // namespace
