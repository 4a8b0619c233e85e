// Stack high-water mark of the bare-metal program: startup paints the unused stack with a
// pattern, stack_bytes_used() finds the deepest word that no longer holds it.
#pragma once

#include <cstddef>

namespace cfik::baremetal {

/// Fills the stack below the caller's frame with the pattern. Call once, first thing at startup.
/// Real-time safe: no (it writes the whole free stack; startup only).
void paint_stack() noexcept;

/// Bytes of stack touched since paint_stack() (an upper bound of the deepest use). Real-time
/// safe: no (it scans the stack; report time only).
std::size_t stack_bytes_used() noexcept;

}  // namespace cfik::baremetal
