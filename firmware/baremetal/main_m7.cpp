// The Cortex-M7 step program: run the step, report how much stack it used, exit through
// semihosting with its result. Started by startup_m7.cpp after .data and .bss are set up.
#include <cstddef>
#include <cstdint>

#include "console.hpp"
#include "semihosting.hpp"
#include "stack_usage.hpp"
#include "step_program.hpp"

namespace cfik::baremetal {

[[noreturn]] void program_main() noexcept {
  Console out(&semihost_write0);
  const int rc = run_step_program(out);
  const std::size_t used = stack_bytes_used();
  const std::size_t reserved = stack_bytes_reserved();
  // '#' lines are target-only facts that compare_output.py does not compare.
  out.text("# stack used (bytes): ");
  out.integer(static_cast<std::int64_t>(used));
  out.text("\n# stack reserved (bytes): ");
  out.integer(static_cast<std::int64_t>(reserved));
  out.text("\n");
  // An overflow below the stack does not fault under QEMU (mps2_an500.ld): fail when less than
  // the guard is left. Not a '#' line, so compare_output.py reports it as a difference too.
  const bool stack_ok = used + kStackGuardBytes <= reserved;
  if (!stack_ok) {
    out.text("error: stack guard: the step used ");
    out.integer(static_cast<std::int64_t>(used));
    out.text(" of ");
    out.integer(static_cast<std::int64_t>(reserved));
    out.text(" reserved bytes, less than ");
    out.integer(static_cast<std::int64_t>(kStackGuardBytes));
    out.text(" left (or it overflowed)\n");
  }
  semihost_exit(rc == 0 && stack_ok);
}

}  // namespace cfik::baremetal
