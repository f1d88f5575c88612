// The golden runner's input and output, implemented once per kind of target:
//   io_hosted.cpp    POSIX read/write: the host, and AArch64 and PowerPC Linux under qemu-user;
//   io_semihost.cpp  ARM semihosting: the bare-metal Cortex-M4 under qemu-system-arm.
// Nothing here allocates, so the bare-metal runner links without malloc.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sins::golden::io {

// A file opened for reading, -1 if it could not be opened.
[[nodiscard]] int open_read(const char* path);
// Up to n bytes into buf: the number read, 0 at the end of the file, -1 on a read error.
[[nodiscard]] long read(int file, std::uint8_t* buf, std::size_t n);
void close(int file);
// Text to standard output and to standard error.
void write_out(const char* text, std::size_t n);
void write_err(const char* text, std::size_t n);

}  // namespace sins::golden::io
