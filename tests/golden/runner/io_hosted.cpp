// golden_io.hpp on a POSIX system.
#include <fcntl.h>
#include <unistd.h>

#include "golden_io.hpp"

namespace sins::golden::io {

namespace {
void write_all(int fd, const char* text, std::size_t n) {
  while (n > 0U) {
    const ssize_t written = ::write(fd, text, n);
    if (written <= 0) {
      return;
    }
    text += written;
    n -= static_cast<std::size_t>(written);
  }
}
}  // namespace

int open_read(const char* path) {
  return ::open(path, O_RDONLY);
}

long read(int file, std::uint8_t* buf, std::size_t n) {
  return static_cast<long>(::read(file, buf, n));
}

void close(int file) {
  ::close(file);
}

void write_out(const char* text, std::size_t n) {
  write_all(1, text, n);
}

void write_err(const char* text, std::size_t n) {
  write_all(2, text, n);
}

}  // namespace sins::golden::io
