// The posix backend of the platform facade (sins/platform/facade.hpp): the host's clocks,
// clock_nanosleep deadlines and termios serial ports, for Linux and other POSIX systems.
#pragma once

#include "sins/platform/facade.hpp"
#include "sins/platform/posix/clock.hpp"
#include "sins/platform/posix/serial_port.hpp"
#include "sins/platform/posix/tick.hpp"

namespace sins::platform::posix {

struct Backend {
  using clock = MonotonicClock;
  using cycle_counter = CycleCounter;
  using tick = PeriodicTick;
  using uart = SerialPort;
};

static_assert(sins::platform::MonotonicClock<Backend::clock>);
static_assert(sins::platform::CycleCounter<Backend::cycle_counter>);
static_assert(sins::platform::PeriodicTick<Backend::tick>);
static_assert(sins::platform::Uart<Backend::uart>);

}  // namespace sins::platform::posix
