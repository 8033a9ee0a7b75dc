// SPDX-License-Identifier: MIT
// Minimal Cortex-M4F start-up for the pathctl firmware example under QEMU
// (mps2-an386): vector table, .data/.bss initialisation, FPU enable, static
// constructors, then main(); output and exit through Arm semihosting; an
// instruction counter from SysTick under `qemu-system-arm -icount shift=5`.
// Written for this project; no vendor start-up code is used.
#include <cstdint>

#include "../closed_loop.hpp"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern std::uint32_t __stack_bottom, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void reset_handler();
void fault_handler();
}

namespace {

// Arm semihosting call: operation in r0, argument in r1, "bkpt 0xAB" (Thumb).
inline std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
constexpr std::uint32_t kSysWrite0 = 0x04;  // write a NUL-terminated string
constexpr std::uint32_t kSysExit = 0x18;    // report an exception/exit to the debugger
constexpr std::uint32_t kAppExit = 0x20026;  // ADP_Stopped_ApplicationExit: exit status 0
constexpr std::uint32_t kRunTimeError = 0x20023;  // ADP_Stopped_RunTimeErrorUnknown: status 1

[[noreturn]] void exit_qemu(int status) {
  semihost(kSysExit, reinterpret_cast<const void*>(status == 0 ? kAppExit : kRunTimeError));
  for (;;) {
  }
}

// SysTick (ARMv7-M system timer), clocked by the processor clock.
volatile std::uint32_t& syst_csr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& syst_rvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& syst_cvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
volatile std::uint32_t& scb_cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);

// The 24-bit down-counter extended to 32 bits by polling (each control step
// takes far fewer than 2^24 ticks), scaled to instructions by a calibration
// loop of known length: under -icount every instruction advances virtual
// time by the same amount.
struct Timer {
  std::uint32_t last{0}, ticks{0};
  std::uint32_t insn_per_tick_q8{256};  // instructions per tick, 8 fractional bits
  std::uint32_t now() {
    const std::uint32_t v = syst_cvr;
    ticks += (last - v) & 0x00FFFFFFu;
    last = v;
    return ticks;
  }
};
Timer g_timer;

// 2 instructions per iteration (subs, bne).
__attribute__((noinline)) void spin(std::uint32_t n) {
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n)::"cc");
}

void timer_start() {
  syst_rvr = 0x00FFFFFFu;
  syst_cvr = 0;
  syst_csr = 0x5u;  // enable, processor clock, no interrupt
  g_timer.last = syst_cvr;
  const std::uint32_t n = 1000000u;
  const std::uint32_t t0 = g_timer.now();
  spin(n);
  const std::uint32_t t1 = g_timer.now();
  const std::uint32_t dt = t1 - t0;
  g_timer.insn_per_tick_q8 = dt > 0 ? static_cast<std::uint32_t>((2ull * n * 256ull + dt / 2) / dt) : 256u;
}

constexpr std::uint32_t kStackPattern = 0xC0DEFEEDu;

struct ArmPlatform {
  void write(const char* s) { semihost(kSysWrite0, s); }
  std::uint32_t instructions() {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(g_timer.now()) * g_timer.insn_per_tick_q8) >> 8);
  }
  // Fill the free stack below the current frame with a pattern ...
  __attribute__((noinline)) void stack_paint() {
    std::uintptr_t sp;
    asm volatile("mov %0, sp" : "=r"(sp));
    std::uint32_t* p = &__stack_bottom;
    std::uint32_t* const end = reinterpret_cast<std::uint32_t*>(sp - 256);  // keep clear of this frame
    while (p < end) *p++ = kStackPattern;
    painted_top_ = end;
  }
  // ... and report how deep it was overwritten since [bytes].
  std::uint32_t stack_used() const {
    const std::uint32_t* p = &__stack_bottom;
    while (p < painted_top_ && *p == kStackPattern) ++p;
    return static_cast<std::uint32_t>(reinterpret_cast<const char*>(painted_top_) - reinterpret_cast<const char*>(p));
  }
  std::uint32_t* painted_top_{&__stack_top};
};

}  // namespace

extern "C" void reset_handler() {
  // Enable the FPU (CP10, CP11 full access) before any floating-point code.
  scb_cpacr = scb_cpacr | (0xFu << 20);
  asm volatile("dsb\n isb" ::: "memory");
  std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0u;
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  timer_start();
  ArmPlatform pf;
  exit_qemu(fw::main_loop(pf));
}

extern "C" void fault_handler() {
  semihost(kSysWrite0, "fault: hard fault or usage fault\n");
  exit_qemu(1);
}

// Vector table: initial stack pointer, reset, then the fault handlers.
__attribute__((section(".vectors"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top),
    reset_handler,
    fault_handler,  // NMI
    fault_handler,  // HardFault
    fault_handler,  // MemManage
    fault_handler,  // BusFault
    fault_handler,  // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    fault_handler,  // SVCall
    fault_handler,  // DebugMonitor
    nullptr,
    fault_handler,  // PendSV
    fault_handler,  // SysTick
};
