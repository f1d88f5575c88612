// Start-up code for the Cortex-M4F of the Arm MPS2 AN386 image under qemu-system-arm
// (memory layout in mps2_an386.ld). The reset handler enables the FPU, copies .data, zeroes .bss,
// runs the static constructors, builds argc/argv from the semihosting command line, calls main and
// exits through semihosting with main's status. A fault reports itself on standard error and
// exits with status 3.
#include <cstddef>
#include <cstdint>

#include "sins/platform/semihosting.hpp"

extern "C" {
// Defined by mps2_an386.ld.
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern const std::uint32_t __data_load[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern char __stack_top[];

using InitFunction = void (*)();
extern InitFunction __preinit_array_start[];
extern InitFunction __preinit_array_end[];
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

void Reset_Handler();
[[noreturn]] void HardFault_Handler();
[[noreturn]] void Default_Handler();
[[noreturn]] void sins_start();

// The handlers a program may define (sins/platform/cortex_m/interrupt_handlers.hpp does, for the
// cortex_m backend). Weak here and passing on to Default_Handler, so that a program that enables
// none of these interrupts links without them and an unexpected one still reports itself.
void SysTick_Handler();
void UART0RX_IRQHandler();
void UART0TX_IRQHandler();
}

// The program's main(), called from here under another name: C++ does not let a program call
// main itself.
int sins_program_main(int argc, char** argv) asm("main");

namespace {

namespace sh = sins::platform::semihosting;

// Ends the emulation with the given status. SYS_EXIT_EXTENDED carries the status; a debugger
// without it gets SYS_EXIT, which can only tell success from failure.
[[noreturn]] void exit_with(int status) {
  const std::uintptr_t block[2] = {sh::application_exit, static_cast<std::uintptr_t>(status)};
  sh::call(sh::sys_exit_extended, block);
  for (;;) {
    sh::call(sh::sys_exit, reinterpret_cast<const void*>(status == 0 ? sh::application_exit
                                                                     : sh::run_time_error_unknown));
  }
}

std::size_t length(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') {
    ++n;
  }
  return n;
}

// Writes a message to standard error and exits with the given status.
[[noreturn]] void fail(const char* message, int status) {
  static const char kTerminal[] = ":tt";
  const std::uintptr_t open_block[3] = {reinterpret_cast<std::uintptr_t>(kTerminal),
                                        sh::mode_append, sizeof(kTerminal) - 1U};
  const std::uint32_t handle = sh::call(sh::sys_open, open_block);
  if (handle != 0xFFFFFFFFU) {
    const std::uintptr_t write_block[3] = {handle, reinterpret_cast<std::uintptr_t>(message),
                                           length(message)};
    sh::call(sh::sys_write, write_block);
  }
  exit_with(status);
}

// The command line qemu passes (-semihosting-config ...,arg=...), split at spaces.
constexpr std::size_t kCommandLineBytes = 1024U;
constexpr int kMaxArguments = 16;
char command_line[kCommandLineBytes];
char* arguments[kMaxArguments + 1];

int split_command_line() {
  std::uintptr_t block[2] = {reinterpret_cast<std::uintptr_t>(command_line), sizeof(command_line)};
  if (sh::call(sh::sys_get_cmdline, block) != 0U || block[1] >= sizeof(command_line)) {
    fail("start-up: no semihosting command line, or longer than 1023 bytes\n", 2);
  }
  command_line[block[1]] = '\0';
  int argc = 0;
  char* p = command_line;
  while (*p != '\0') {
    while (*p == ' ') {
      *p++ = '\0';
    }
    if (*p == '\0') {
      break;
    }
    if (argc == kMaxArguments) {
      fail("start-up: more than 16 command-line arguments\n", 2);
    }
    arguments[argc++] = p;
    while (*p != '\0' && *p != ' ') {
      ++p;
    }
  }
  arguments[argc] = nullptr;
  return argc;
}

void run_all(InitFunction* first, InitFunction* last) {
  for (InitFunction* f = first; f != last; ++f) {
    (*f)();
  }
}

}  // namespace

// Entered from Reset_Handler with the FPU enabled.
extern "C" [[noreturn, gnu::used]] void sins_start() {
  const std::uint32_t* from = __data_load;
  for (std::uint32_t* to = __data_start; to != __data_end; ++to, ++from) {
    *to = *from;
  }
  for (std::uint32_t* to = __bss_start; to != __bss_end; ++to) {
    *to = 0U;
  }
  run_all(__preinit_array_start, __preinit_array_end);
  run_all(__init_array_start, __init_array_end);
  const int argc = split_command_line();
  exit_with(sins_program_main(argc, arguments));
}

// Grants full access to CP10 and CP11 (CPACR, 0xE000ED88) before any floating-point instruction
// can run, then continues in sins_start. Naked, so that the compiler puts nothing before it.
extern "C" [[gnu::naked]] void Reset_Handler() {
  asm volatile(
      "movw r0, #0xED88\n\t"
      "movt r0, #0xE000\n\t"
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #0x00F00000\n\t"
      "str r1, [r0]\n\t"
      "dsb\n\t"
      "isb\n\t"
      "b sins_start");
}

extern "C" [[noreturn]] void HardFault_Handler() {
  fail("HardFault\n", 3);
}

// NMI, MemManage, BusFault, UsageFault and every exception the program does not use.
extern "C" [[noreturn]] void Default_Handler() {
  fail("unexpected exception\n", 3);
}

extern "C" [[gnu::weak]] void SysTick_Handler() {
  Default_Handler();
}

extern "C" [[gnu::weak]] void UART0RX_IRQHandler() {
  Default_Handler();
}

extern "C" [[gnu::weak]] void UART0TX_IRQHandler() {
  Default_Handler();
}

namespace {

using Handler = void (*)();

// The Armv7-M vector table (ARM DDI 0403E B1.5.3): the initial stack pointer, the 15 system
// exceptions, then the 32 external interrupts of the MPS2 AN386 (qemu hw/arm/mps2.c: num-irq 32;
// UART0 receive on IRQ 0, transmit on IRQ 1). Interrupts a program does not enable go to
// Default_Handler.
constexpr std::size_t kExternalInterrupts = 32U;

struct VectorTable {
  void* initial_sp;
  Handler system[15];
  Handler external[kExternalInterrupts];
};

constexpr VectorTable make_vector_table() {
  VectorTable t = {
      __stack_top,
      {
          Reset_Handler,      // 1 reset
          Default_Handler,    // 2 NMI
          HardFault_Handler,  // 3 HardFault
          Default_Handler,    // 4 MemManage
          Default_Handler,    // 5 BusFault
          Default_Handler,    // 6 UsageFault
          nullptr,            // 7 reserved
          nullptr,            // 8 reserved
          nullptr,            // 9 reserved
          nullptr,            // 10 reserved
          Default_Handler,    // 11 SVCall
          Default_Handler,    // 12 DebugMonitor
          nullptr,            // 13 reserved
          Default_Handler,    // 14 PendSV
          SysTick_Handler,    // 15 SysTick
      },
      {},
  };
  for (Handler& h : t.external) {
    h = Default_Handler;
  }
  t.external[0] = UART0RX_IRQHandler;  // IRQ 0: UART0 receive
  t.external[1] = UART0TX_IRQHandler;  // IRQ 1: UART0 transmit
  return t;
}

[[gnu::used, gnu::section(".isr_vector")]] constinit const VectorTable vector_table =
    make_vector_table();

}  // namespace
