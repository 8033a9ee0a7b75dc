// SPDX-License-Identifier: MIT
// The firmware example built for the host (float, same code): its output is
// compared with the emulated Cortex-M4F run by the firmware_qemu test.
#include <cstdio>

#include "closed_loop.hpp"

namespace {
struct HostPlatform {
  void write(const char* s) { std::fputs(s, stdout); }
  std::uint32_t instructions() { return 0; }  // not measured on the host
  void stack_paint() {}
  std::uint32_t stack_used() { return 0; }
};
}  // namespace

int main() {
  HostPlatform pf;
  return fw::main_loop(pf);
}
