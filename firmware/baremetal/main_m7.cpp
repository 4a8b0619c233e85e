// The Cortex-M7 step program: run the step, report how much stack it used, exit through
// semihosting with its result. Started by startup_m7.cpp after .data and .bss are set up.
#include <cstdint>

#include "console.hpp"
#include "semihosting.hpp"
#include "stack_usage.hpp"
#include "step_program.hpp"

namespace cfik::baremetal {

[[noreturn]] void program_main() noexcept {
  Console out(&semihost_write0);
  const int rc = run_step_program(out);
  // '#' lines are target-only facts that compare_output.py does not compare.
  out.text("# stack used (bytes): ");
  out.integer(static_cast<std::int64_t>(stack_bytes_used()));
  out.text("\n");
  semihost_exit(rc == 0);
}

}  // namespace cfik::baremetal
