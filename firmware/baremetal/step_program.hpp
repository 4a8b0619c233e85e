// The bare-metal step program's logic, shared by the Cortex-M7 image and its host twin: one
// CFIK step of the iiwa7 on a fixed scene, printed as "key value..." lines. The two outputs are
// compared number by number (compare_output.py), which proves the cross-compiled firmware
// computes what the host computes.
#pragma once

#include "console.hpp"

namespace cfik::baremetal {

/// Runs the step and prints it. Returns 0 when every printed number is finite and the result is
/// plausible, 1 otherwise. Real-time safe: no (a test program: fixed-size storage only, but it
/// prints through `out`, about a hundred blocking semihosting calls on the target).
int run_step_program(Console& out) noexcept;

}  // namespace cfik::baremetal
