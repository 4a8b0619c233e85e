#include "console.hpp"

namespace cfik::baremetal {

void Console::unsigned_digits(std::uint64_t v, int min_digits) noexcept {
  char buf[24];
  int n = 0;
  do {
    buf[n++] = static_cast<char>('0' + static_cast<int>(v % 10U));
    v /= 10U;
  } while (v != 0U || n < min_digits);
  char out[25];
  for (int i = 0; i < n; ++i) out[i] = buf[n - 1 - i];
  out[n] = '\0';
  write_(out);
}

void Console::integer(std::int64_t v) noexcept {
  if (v < 0) {
    write_("-");
    // Through unsigned so the most negative value does not overflow.
    unsigned_digits(~static_cast<std::uint64_t>(v) + 1U, 1);
  } else {
    unsigned_digits(static_cast<std::uint64_t>(v), 1);
  }
}

void Console::real(double v) noexcept {
  if (v != v) {
    write_("nan");
    return;
  }
  if (v >= 9.0e6 || v <= -9.0e6) {
    write_(v > 0.0 ? "+big" : "-big");
    return;
  }
  const bool negative = v < 0.0;
  const double magnitude = negative ? -v : v;
  constexpr std::uint64_t kScale = 1000000000000ULL;  // 12 decimals
  const auto scaled = static_cast<std::uint64_t>(magnitude * static_cast<double>(kScale) + 0.5);
  if (negative && scaled != 0U) write_("-");
  unsigned_digits(scaled / kScale, 1);
  write_(".");
  unsigned_digits(scaled % kScale, 12);
}

void Console::reals(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    write_(" ");
    real(v[i]);
  }
}

}  // namespace cfik::baremetal
