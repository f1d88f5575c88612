// golden_io.hpp through ARM semihosting (BKPT 0xAB): the bare-metal Cortex-M4F runner under
// qemu-system-arm, which serves the calls from the host's files and standard streams.
#include <cstdint>

#include "golden_io.hpp"
#include "sins/platform/semihosting.hpp"

namespace sins::golden::io {

namespace {

namespace sh = sins::platform::semihosting;

std::uintptr_t address(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

int open_mode(const char* path, std::uintptr_t mode) {
  std::size_t n = 0;
  while (path[n] != '\0') {
    ++n;
  }
  const std::uintptr_t block[3] = {address(path), mode, n};
  const std::uint32_t handle = sh::call(sh::sys_open, block);
  return handle == sh::failed ? -1 : static_cast<int>(handle);
}

// The terminal handles, opened on first use (-1: not yet, or the open failed: nothing written).
int out_handle = -2;
int err_handle = -2;

void write_all(int& handle, std::uintptr_t mode, const char* text, std::size_t n) {
  if (handle == -2) {
    handle = open_mode(":tt", mode);
  }
  if (handle < 0) {
    return;
  }
  while (n > 0U) {
    const std::uintptr_t block[3] = {static_cast<std::uintptr_t>(handle), address(text), n};
    // The result is the number of bytes not written.
    const std::uint32_t left = sh::call(sh::sys_write, block);
    if (left >= n) {
      return;
    }
    text += n - left;
    n = left;
  }
}

}  // namespace

int open_read(const char* path) {
  return open_mode(path, sh::mode_read_binary);
}

long read(int file, std::uint8_t* buf, std::size_t n) {
  if (file < 0) {
    return -1;
  }
  const std::uintptr_t block[3] = {static_cast<std::uintptr_t>(file), address(buf), n};
  // The result is the number of bytes not read: n at the end of the file.
  const std::uint32_t left = sh::call(sh::sys_read, block);
  if (left > n) {
    return -1;
  }
  return static_cast<long>(n - left);
}

void close(int file) {
  if (file >= 0) {
    const std::uintptr_t block[1] = {static_cast<std::uintptr_t>(file)};
    sh::call(sh::sys_close, block);
  }
}

void write_out(const char* text, std::size_t n) {
  write_all(out_handle, sh::mode_write, text, n);
}

void write_err(const char* text, std::size_t n) {
  write_all(err_handle, sh::mode_append, text, n);
}

}  // namespace sins::golden::io
