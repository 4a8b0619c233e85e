// Stack high-water mark of the bare-metal program: startup paints the unused stack with a
// pattern, stack_bytes_used() finds the deepest word that no longer holds it.
#pragma once

#include <cstddef>

namespace cfik::baremetal {

/// The guard the program keeps free: it fails when the high-water mark leaves less than this of
/// the reserved stack (main_m7.cpp). An overflow past the bottom would not fault under QEMU
/// (mps2_an500.ld), and the mark cannot tell "just fits" from "ran over".
inline constexpr std::size_t kStackGuardBytes = 1024U;

/// Fills the stack below the caller's frame with the pattern. Call once, first thing at startup.
/// Real-time safe: no (it writes the whole free stack; startup only).
void paint_stack() noexcept;

/// Bytes of stack touched since paint_stack(): the high-water mark of this run (the deepest
/// word written, counted from the top). It sees only what ran: not an exception frame that
/// never happened, not code the run did not reach. A word written with the pattern value itself
/// is not seen. Real-time safe: no (it scans the stack; report time only).
std::size_t stack_bytes_used() noexcept;

/// Bytes reserved for the stack (__stack_top - __stack_bottom of the linker script).
/// Real-time safe: yes.
std::size_t stack_bytes_reserved() noexcept;

}  // namespace cfik::baremetal
