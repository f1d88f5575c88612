// The posix backend's UART: a termios serial device (or a pty) behind the two byte rings of
// sins::platform::Uart, with one thread per direction.
//
// The reader thread blocks in poll() on the device and pushes every byte it reads into the
// receive ring; when the ring is full the byte is dropped and counted as a receive overrun. write()
// queues what fits into the transmit ring and wakes the writer thread, which drains the ring into
// the device as fast as the device takes it (poll() for POLLOUT, EAGAIN retried). read() and
// write() never block and never make the 1 ms cycle wait for the device; a single thread calls
// read() and a single thread calls write() (the same one, in a cycle).
//
// Errors: the constructors throw std::runtime_error whose what() names the device, the step that
// failed with the system's reason, and what to do. A failure in a thread after that (the device
// hung up, a read error) stops that thread; io_error() then says what happened.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include "sins/platform/byte_ring.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::posix {

// Tag of the constructor that takes over an open file descriptor.
struct AdoptFd {
  explicit AdoptFd() = default;
};
inline constexpr AdoptFd adopt_fd{};

namespace detail {

// The termios speed constant of a baud rate, if this system has one.
inline std::optional<speed_t> baud_constant(std::uint32_t baud) {
  switch (baud) {
    case 1200U:
      return B1200;
    case 2400U:
      return B2400;
    case 4800U:
      return B4800;
    case 9600U:
      return B9600;
    case 19200U:
      return B19200;
    case 38400U:
      return B38400;
    case 57600U:
      return B57600;
    case 115200U:
      return B115200;
    case 230400U:
      return B230400;
#ifdef B460800
    case 460800U:
      return B460800;
#endif
#ifdef B500000
    case 500000U:
      return B500000;
#endif
#ifdef B576000
    case 576000U:
      return B576000;
#endif
#ifdef B921600
    case 921600U:
      return B921600;
#endif
#ifdef B1000000
    case 1000000U:
      return B1000000;
#endif
#ifdef B1152000
    case 1152000U:
      return B1152000;
#endif
#ifdef B1500000
    case 1500000U:
      return B1500000;
#endif
#ifdef B2000000
    case 2000000U:
      return B2000000;
#endif
#ifdef B2500000
    case 2500000U:
      return B2500000;
#endif
#ifdef B3000000
    case 3000000U:
      return B3000000;
#endif
#ifdef B3500000
    case 3500000U:
      return B3500000;
#endif
#ifdef B4000000
    case 4000000U:
      return B4000000;
#endif
    default:
      return std::nullopt;
  }
}

// "1200, 2400, ..., 4000000": the baud rates baud_constant() knows here.
inline std::string supported_bauds() {
  constexpr std::uint32_t candidates[] = {
      1200U,    2400U,    4800U,    9600U,    19200U,   38400U,   57600U,
      115200U,  230400U,  460800U,  500000U,  576000U,  921600U,  1000000U,
      1152000U, 1500000U, 2000000U, 2500000U, 3000000U, 3500000U, 4000000U};
  std::string list;
  for (const std::uint32_t baud : candidates) {
    if (baud_constant(baud)) {
      list += (list.empty() ? "" : ", ") + std::to_string(baud);
    }
  }
  return list;
}

// "DEVICE: WHAT: REASON. ADVICE"
[[noreturn]] inline void fail(const std::string& device, const std::string& what, int err,
                              const std::string& advice) {
  throw std::runtime_error(device + ": " + what + ": " + std::generic_category().message(err) +
                           ". " + advice);
}

// An owned file descriptor, closed on destruction.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  [[nodiscard]] int get() const { return fd_; }
  void reset(int fd) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    fd_ = fd;
  }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_ = -1;
};

inline void set_flags(int fd, const std::string& device) {
  const int status = ::fcntl(fd, F_GETFL);
  if (status < 0 || ::fcntl(fd, F_SETFL, status | O_NONBLOCK) < 0) {
    fail(device, "cannot make the descriptor non-blocking (fcntl)", errno,
         "Pass an open terminal descriptor.");
  }
  const int fd_flags = ::fcntl(fd, F_GETFD);
  if (fd_flags < 0 || ::fcntl(fd, F_SETFD, fd_flags | FD_CLOEXEC) < 0) {
    fail(device, "cannot set close-on-exec (fcntl)", errno, "Pass an open terminal descriptor.");
  }
}

// A non-blocking pipe whose read end wakes a poll().
struct Pipe {
  Fd read_end;
  Fd write_end;

  void open(const std::string& device) {
    int ends[2] = {-1, -1};
    if (::pipe(ends) != 0) {
      fail(device, "cannot create the wake-up pipe of the I/O threads", errno,
           "Close unused descriptors or raise the limit (ulimit -n).");
    }
    read_end.reset(ends[0]);
    write_end.reset(ends[1]);
    set_flags(ends[0], device);
    set_flags(ends[1], device);
  }

  void signal() const {
    const std::uint8_t byte = 1U;
    [[maybe_unused]] const ssize_t n = ::write(write_end.get(), &byte, 1U);  // full: already set
  }

  void drain() const {
    std::uint8_t bytes[64];
    while (::read(read_end.get(), bytes, sizeof bytes) > 0) {
    }
  }
};

// Raw mode on a terminal: no line editing, echo, signals or character translation.
inline termios raw_termios(int fd, const std::string& device) {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    fail(device, "not a serial device (tcgetattr failed)", errno,
         "Give a serial device (/dev/ttyS*, /dev/ttyUSB*, /dev/ttyACM*) or a pty (/dev/pts/N).");
  }
  ::cfmakeraw(&tio);
  return tio;
}

inline void apply_termios(int fd, const termios& tio, const std::string& device,
                          const std::string& what) {
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    fail(device, "cannot set " + what + " (tcsetattr failed)", errno,
         "Check that the device is a serial port that supports these settings.");
  }
}

// Opens a serial device or pty slave, raw, 8N1, no flow control, at baud.
inline int open_device(const std::string& path, std::uint32_t baud) {
  const std::optional<speed_t> speed = baud_constant(baud);
  if (!speed) {
    throw std::runtime_error(path + ": baud " + std::to_string(baud) +
                             " is not supported: use one of " + supported_bauds() + ".");
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    const char* advice = "Check the device path.";
    if (err == ENOENT || err == ENXIO || err == ENODEV) {
      advice = "Check the path and that the device is connected (ls /dev/tty* /dev/pts/).";
    } else if (err == EACCES || err == EPERM) {
      advice =
          "Give the user access to the device (ls -l the path; usually: add the user to the "
          "dialout group and log in again).";
    } else if (err == EBUSY) {
      advice = "Another program holds the device; close it.";
    }
    fail(path, "cannot open the serial port", err, advice);
  }
  Fd guard(fd);
  termios tio = raw_termios(fd, path);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB);
  tio.c_cflag |= static_cast<tcflag_t>(CS8 | CLOCAL | CREAD);
#ifdef CRTSCTS
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
#endif
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1U;  // O_NONBLOCK: read() takes what has arrived; VMIN 1 should it block
  tio.c_cc[VTIME] = 0U;
  if (::cfsetispeed(&tio, *speed) != 0 || ::cfsetospeed(&tio, *speed) != 0) {
    fail(path, "cannot select baud " + std::to_string(baud) + " (cfsetspeed)", errno,
         "Choose another baud rate.");
  }
  apply_termios(fd, tio, path, "raw mode, 8N1, at baud " + std::to_string(baud));
  termios now{};
  if (::tcgetattr(fd, &now) != 0 || ::cfgetospeed(&now) != *speed) {
    throw std::runtime_error(path + ": the device did not accept baud " + std::to_string(baud) +
                             ". Choose a baud rate the serial adapter supports.");
  }
  return guard.release();
}

}  // namespace detail

template <std::size_t RxCapacity = (1U << 16U), std::size_t TxCapacity = (1U << 16U)>
class BasicSerialPort {
 public:
  static constexpr std::size_t rx_capacity = RxCapacity;
  static constexpr std::size_t tx_capacity = TxCapacity;

  // Opens a serial device or a pty slave (/dev/ttyUSB0, /dev/pts/3) with O_NONBLOCK|O_NOCTTY in
  // raw mode, 8 data bits, no parity, 1 stop bit, no flow control, at baud (1200 to 4000000, as
  // the system's termios has them). Throws std::runtime_error.
  BasicSerialPort(const std::string& path, std::uint32_t baud)
      : device_(path), fd_(detail::open_device(path, baud)) {
    start();
  }

  // Takes over fd, an open terminal (a pty master from openpty(), say): sets raw mode and
  // O_NONBLOCK and keeps its speed. The port closes fd, also if this constructor throws
  // std::runtime_error. `name` stands for the device in messages. Keep a pty's slave open while
  // the port runs: a master without a slave reads as hung up, which stops the reader thread.
  BasicSerialPort(AdoptFd /*tag*/, int fd, std::string name) : device_(std::move(name)), fd_(fd) {
    detail::apply_termios(fd, detail::raw_termios(fd, device_), device_, "raw mode");
    detail::set_flags(fd, device_);
    start();
  }

  BasicSerialPort(const BasicSerialPort&) = delete;
  BasicSerialPort& operator=(const BasicSerialPort&) = delete;

  // Stops both threads (bytes still in the transmit ring are not sent: flush() first) and
  // closes the device.
  ~BasicSerialPort() { stop(); }

  // Up to n received bytes, oldest first; how many.
  std::size_t read(std::uint8_t* out, std::size_t n) { return rx_.pop(out, n); }

  // Queues the first bytes of in that fit in the transmit ring; the rest are transmit overruns.
  std::size_t write(const std::uint8_t* in, std::size_t n) {
    const std::size_t room = TxCapacity - tx_.size();
    const std::size_t taken = n < room ? n : room;
    for (std::size_t k = 0; k < taken; ++k) {
      tx_.push(in[k]);
    }
    if (taken > 0U) {
      tx_bytes_.fetch_add(static_cast<std::uint32_t>(taken), std::memory_order_release);
      kick_.signal();
    }
    if (taken < n) {
      tx_overruns_.fetch_add(static_cast<std::uint32_t>(n - taken), std::memory_order_relaxed);
    }
    return taken;
  }

  [[nodiscard]] UartCounters counters() const {
    UartCounters c{};
    c.rx_bytes = rx_bytes_.load(std::memory_order_relaxed);
    c.tx_bytes = tx_bytes_.load(std::memory_order_relaxed);
    c.rx_overruns = rx_.overruns();
    c.tx_overruns = tx_overruns_.load(std::memory_order_relaxed);
    return c;
  }

  // Waits until the writer thread has handed every byte queued so far to the device (the
  // kernel's buffer; not necessarily on the wire yet). False on timeout or if the writer stopped.
  bool flush(std::chrono::nanoseconds timeout) {
    const std::uint32_t target = tx_bytes_.load(std::memory_order_acquire);
    const auto sent_all = [&] {
      return tx_sent_.load(std::memory_order_acquire) - target < (1U << 31U);
    };
    std::unique_lock<std::mutex> lock(flush_mutex_);
    flush_cv_.wait_for(lock, timeout, [&] {
      return sent_all() || writer_stopped_.load(std::memory_order_acquire);
    });
    return sent_all();
  }

  // Empty while both threads run; otherwise why one stopped ("...: read failed: ...").
  [[nodiscard]] std::string io_error() const {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    return io_error_;
  }

  [[nodiscard]] const std::string& device() const { return device_; }

 private:
  void start() {
    stop_.open(device_);
    kick_.open(device_);
    try {
      reader_ = std::thread([this] { read_loop(); });
      writer_ = std::thread([this] { write_loop(); });
    } catch (const std::system_error& e) {
      stop();
      throw std::runtime_error(device_ + ": cannot start the I/O threads: " + e.what() +
                               ". Reduce the number of threads of the process.");
    }
  }

  void stop() {
    stop_.signal();  // never drained: both threads see it
    if (reader_.joinable()) {
      reader_.join();
    }
    if (writer_.joinable()) {
      writer_.join();
    }
  }

  void record_error(const std::string& what) {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    if (io_error_.empty()) {
      io_error_ = device_ + ": " + what;
    }
  }

  void record_error(const std::string& what, int err) {
    record_error(what + ": " + std::generic_category().message(err));
  }

  void read_loop() {
    std::uint8_t bytes[4096];
    pollfd fds[2] = {{fd_.get(), POLLIN, 0}, {stop_.read_end.get(), POLLIN, 0}};
    for (;;) {
      if (::poll(fds, 2U, -1) < 0) {
        if (errno == EINTR) {
          continue;
        }
        record_error("reader: poll failed", errno);
        return;
      }
      if (fds[1].revents != 0) {
        return;
      }
      const short events = fds[0].revents;
      if ((events & POLLNVAL) != 0) {
        record_error("reader: the descriptor is not open");
        return;
      }
      if (events == 0) {
        continue;
      }
      const ssize_t got = ::read(fd_.get(), bytes, sizeof bytes);
      if (got > 0) {
        std::uint32_t pushed = 0U;
        for (ssize_t k = 0; k < got; ++k) {
          pushed += rx_.push(bytes[k]) ? 1U : 0U;
        }
        rx_bytes_.fetch_add(pushed, std::memory_order_relaxed);
        continue;
      }
      if (got == 0) {
        record_error("reader: the device hung up (end of file)");
        return;
      }
      const int err = errno;
      if (err == EINTR) {
        continue;
      }
      if (err == EAGAIN || err == EWOULDBLOCK) {
        if ((events & (POLLHUP | POLLERR)) != 0) {
          record_error("reader: the device hung up");
          return;
        }
        continue;
      }
      record_error("reader: read failed", err);
      return;
    }
  }

  void write_loop() {
    std::uint8_t bytes[4096];
    std::size_t len = 0U;
    std::size_t done = 0U;
    for (;;) {
      if (done == len) {
        len = tx_.pop(bytes, sizeof bytes);
        done = 0U;
      }
      pollfd fds[3] = {{stop_.read_end.get(), POLLIN, 0},
                       {kick_.read_end.get(), POLLIN, 0},
                       {done < len ? fd_.get() : -1, POLLOUT, 0}};
      if (::poll(fds, 3U, -1) < 0) {
        if (errno == EINTR) {
          continue;
        }
        writer_failed("writer: poll failed", errno);
        return;
      }
      if (fds[0].revents != 0) {
        return;
      }
      if (fds[1].revents != 0) {
        kick_.drain();  // before the next pop(), so no wake-up is lost
      }
      const short events = fds[2].revents;
      if (events == 0) {
        continue;
      }
      if ((events & POLLNVAL) != 0) {
        writer_failed("writer: the descriptor is not open", EBADF);
        return;
      }
      const ssize_t put = ::write(fd_.get(), bytes + done, len - done);
      if (put > 0) {
        done += static_cast<std::size_t>(put);
        tx_sent_.fetch_add(static_cast<std::uint32_t>(put), std::memory_order_release);
        notify_flush();
        continue;
      }
      const int err = put < 0 ? errno : EIO;
      if (err == EINTR ||
          ((err == EAGAIN || err == EWOULDBLOCK) && (events & (POLLHUP | POLLERR)) == 0)) {
        continue;
      }
      writer_failed("writer: write failed", err);
      return;
    }
  }

  void writer_failed(const std::string& what, int err) {
    record_error(what, err);
    writer_stopped_.store(true, std::memory_order_release);
    notify_flush();
  }

  void notify_flush() {
    { const std::lock_guard<std::mutex> lock(flush_mutex_); }
    flush_cv_.notify_all();
  }

  std::string device_;
  detail::Fd fd_;
  detail::Pipe stop_;  // readable once the port stops
  detail::Pipe kick_;  // readable when write() queued bytes
  ByteRing<RxCapacity> rx_;
  ByteRing<TxCapacity> tx_;
  std::atomic<std::uint32_t> rx_bytes_{0U};
  std::atomic<std::uint32_t> tx_bytes_{0U};
  std::atomic<std::uint32_t> tx_sent_{0U};
  std::atomic<std::uint32_t> tx_overruns_{0U};
  std::atomic<bool> writer_stopped_{false};
  std::mutex flush_mutex_;
  std::condition_variable flush_cv_;
  mutable std::mutex error_mutex_;
  std::string io_error_;
  std::thread reader_;
  std::thread writer_;
};

// The UART of the posix backend: 64 KiB rings each way.
using SerialPort = BasicSerialPort<>;

}  // namespace sins::platform::posix
