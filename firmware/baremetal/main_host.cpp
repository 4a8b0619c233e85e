// The step program's host twin: the same logic as the Cortex-M7 image, printed to stdout, so
// tools/cross-test can compare the two outputs.
#include <cstdio>

#include "console.hpp"
#include "step_program.hpp"

namespace {
void write_stdout(const char* text) { std::fputs(text, stdout); }
}  // namespace

int main() {
  cfik::baremetal::Console out(&write_stdout);
  return cfik::baremetal::run_step_program(out);
}
