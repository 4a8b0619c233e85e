// Text output of the step program without stdio: the same digits on the host and on the
// Cortex-M7, so the two runs can be compared line by line. No heap, no locale, no printf (newlib's
// printf allocates its stream buffers with malloc). Real-time safe: as its WriteFn is
// (semihosting and stdio: no).
#pragma once

#include <cstdint>

namespace cfik::baremetal {

/// Writes a NUL-terminated string somewhere (semihosting SYS_WRITE0 on the target, stdout on the
/// host).
using WriteFn = void (*)(const char* text);

class Console {
 public:
  explicit Console(WriteFn write) noexcept : write_(write) {}

  void text(const char* s) noexcept { write_(s); }

  /// A signed integer in decimal.
  void integer(std::int64_t v) noexcept;

  /// A real in fixed point with 12 decimals ("-0.123456789012"), "nan", or "+big"/"-big" when
  /// |v| >= 9e6 (inf included). 12 decimals are far below the comparison tolerance.
  void real(double v) noexcept;

  /// " v0 v1 ..." for n reals.
  void reals(const double* v, int n) noexcept;

 private:
  void unsigned_digits(std::uint64_t v, int min_digits) noexcept;

  WriteFn write_;
};

}  // namespace cfik::baremetal
