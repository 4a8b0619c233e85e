#include "semihosting.hpp"

namespace cfik::baremetal {
namespace {

// Operation numbers and exit reasons of the Arm semihosting specification.
constexpr unsigned kSysWrite0 = 0x04U;
constexpr unsigned kSysExit = 0x18U;
constexpr unsigned kAdpStoppedApplicationExit = 0x20026U;
constexpr unsigned kAdpStoppedRunTimeErrorUnknown = 0x20023U;

// On M-profile the call is `bkpt 0xAB` with the operation in r0 and its argument in r1; the
// result comes back in r0.
unsigned semihost_call(unsigned op, const void* arg) noexcept {
  unsigned result;
  __asm__ volatile(
      "mov r0, %1\n"
      "mov r1, %2\n"
      "bkpt 0xAB\n"
      "mov %0, r0\n"
      : "=r"(result)
      : "r"(op), "r"(arg)
      : "r0", "r1", "memory");
  return result;
}

}  // namespace

void semihost_write0(const char* text) noexcept { (void)semihost_call(kSysWrite0, text); }

void semihost_exit(bool success) noexcept {
  // On 32-bit Arm SYS_EXIT takes the reason code itself in r1, not a pointer to a block.
  const unsigned reason = success ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeErrorUnknown;
  (void)semihost_call(kSysExit, reinterpret_cast<const void*>(reason));
  for (;;) {
  }
}

}  // namespace cfik::baremetal
