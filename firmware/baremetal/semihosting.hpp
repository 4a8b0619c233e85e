// Arm semihosting (the debugger or QEMU `-semihosting` does the I/O): the two calls the step
// program needs, and nothing of newlib's librdimon, whose stdio would bring malloc.
#pragma once

namespace cfik::baremetal {

/// Writes a NUL-terminated string to the host's console (SYS_WRITE0). Blocks the core while the
/// host handles it. Real-time safe: no.
void semihost_write0(const char* text) noexcept;

/// Ends the program (SYS_EXIT): QEMU exits with status 0 when `success`, 1 otherwise. Like every
/// semihosting call it needs a host (QEMU or a debugger): without one the `bkpt` is a HardFault.
/// Real-time safe: no (a blocking call to the host that ends the program; never returns).
[[noreturn]] void semihost_exit(bool success) noexcept;

}  // namespace cfik::baremetal
