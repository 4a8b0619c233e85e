// Reset and fault handling of the Cortex-M7 step program on QEMU's mps2-an500 (mps2_an500.ld):
// the vector table, the FPU enable, .data/.bss set-up, the static constructors, then
// program_main(). No crt0, no newlib start-up code, no heap.
#include <cstddef>
#include <cstdint>

#include "semihosting.hpp"
#include "stack_usage.hpp"

// Symbols of mps2_an500.ld.
extern "C" {
extern std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern std::uint32_t __stack_bottom[];
extern std::uint32_t __stack_top[];
using InitFn = void (*)();
extern InitFn __preinit_array_start[];
extern InitFn __preinit_array_end[];
extern InitFn __init_array_start[];
extern InitFn __init_array_end[];
}

namespace cfik::baremetal {
[[noreturn]] void program_main() noexcept;

namespace {
constexpr std::uint32_t kStackPattern = 0xC5C5C5C5U;

[[noreturn]] void fault(const char* what) noexcept {
  semihost_write0("fault: ");
  semihost_write0(what);
  semihost_write0("\n");
  semihost_exit(false);
}
}  // namespace

void paint_stack() noexcept {
  // Paint from the bottom up to a little below the current frame.
  std::uint32_t here = 0;
  const auto limit = reinterpret_cast<std::uintptr_t>(&here) - 64U;
  for (std::uint32_t* w = __stack_bottom; reinterpret_cast<std::uintptr_t>(w) < limit; ++w) {
    *w = kStackPattern;
  }
}

std::size_t stack_bytes_used() noexcept {
  const std::uint32_t* w = __stack_bottom;
  while (w < __stack_top && *w == kStackPattern) ++w;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(w));
}

std::size_t stack_bytes_reserved() noexcept {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(__stack_bottom));
}

}  // namespace cfik::baremetal

extern "C" {

// C++ entry after the FPU is on: the C and C++ run-time set-up, then the program.
[[noreturn]] void cfik_start() noexcept {
  const std::uint32_t* src = __data_load;
  for (std::uint32_t* dst = __data_start; dst < __data_end; ++dst, ++src) *dst = *src;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end; ++dst) *dst = 0U;
  cfik::baremetal::paint_stack();
  for (InitFn* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (InitFn* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  cfik::baremetal::program_main();
}

// Naked: the FPU must be enabled (CPACR: full access to CP10 and CP11) before any compiled code
// runs, because the compiler may use the FP registers anywhere under the hard-float ABI.
[[gnu::naked, noreturn]] void Reset_Handler() {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #0x00F00000\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b cfik_start\n");
}

void NMI_Handler() { cfik::baremetal::fault("NMI"); }
void HardFault_Handler() { cfik::baremetal::fault("HardFault"); }
void MemManage_Handler() { cfik::baremetal::fault("MemManage"); }
void BusFault_Handler() { cfik::baremetal::fault("BusFault"); }
void UsageFault_Handler() { cfik::baremetal::fault("UsageFault"); }
void Default_Handler() { cfik::baremetal::fault("unexpected exception or interrupt"); }

// newlib's assert() would format the message with fiprintf (stdio, hence malloc); this one writes
// it through semihosting. Only reached in builds without NDEBUG.
[[noreturn]] void __assert_func(const char* file, int, const char* function, const char* expr) {
  cfik::baremetal::semihost_write0("assertion failed: ");
  cfik::baremetal::semihost_write0(expr);
  cfik::baremetal::semihost_write0(" in ");
  cfik::baremetal::semihost_write0(function);
  cfik::baremetal::semihost_write0(" at ");
  cfik::baremetal::semihost_write0(file);
  cfik::baremetal::semihost_write0("\n");
  cfik::baremetal::semihost_exit(false);
}

using Handler = void (*)();

// The ARMv7-M vector table: initial stack pointer, reset, the fixed exceptions. No interrupt is
// ever enabled, so the device interrupts (from entry 16) all go to Default_Handler. A struct, so
// the stack pointer entry is a plain address constant (static data, no dynamic initialisation).
struct VectorTable {
  std::uint32_t* initial_sp;
  Handler exceptions[15];
  Handler interrupts[32];
};

[[gnu::section(".vectors"), gnu::used]] const VectorTable cfik_vector_table = {
    __stack_top,
    {
        Reset_Handler,
        NMI_Handler,
        HardFault_Handler,
        MemManage_Handler,
        BusFault_Handler,
        UsageFault_Handler,
        nullptr,
        nullptr,
        nullptr,
        nullptr,
        Default_Handler,  // SVCall
        Default_Handler,  // DebugMonitor
        nullptr,
        Default_Handler,  // PendSV
        Default_Handler,  // SysTick
    },
    {
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler,
    },
};

}  // extern "C"
