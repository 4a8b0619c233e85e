// Strict number parsing for the programs' command lines: the whole argument must be the number,
// so "5%", "abc", "", " 5", "nan", "-1" for a count and out-of-range values are refused instead
// of read as 0, as a prefix or modulo 2^64 (what atof / atol / strtoull do). Not real-time code.
#pragma once

#include <cstddef>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace cfik::args {

/// True if s is a plain decimal number: an optional sign, digits with at most one point (at
/// least one digit, and no leading zero before another digit, so "010" is refused like
/// parse_decimal does), and an optional exponent e[+-]digits. strtod alone also takes hex
/// ("0x10" = 16), "inf", "nan" and leading spaces, none of which a user means as a rate.
inline bool is_decimal_number(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto digit = [&](std::size_t k) { return k < n && s[k] >= '0' && s[k] <= '9'; };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_begin = i;
  while (digit(i)) ++i;
  const std::size_t int_digits = i - int_begin;
  if (int_digits > 1 && s[int_begin] == '0') return false;
  std::size_t frac_digits = 0;
  if (i < n && s[i] == '.') {
    ++i;
    while (digit(i)) ++i, ++frac_digits;
  }
  if (int_digits + frac_digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digit(i)) return false;
    while (digit(i)) ++i;
  }
  return i == n;
}

/// A finite decimal floating-point number, the whole of s (is_decimal_number); false (v
/// unchanged) otherwise, and for a value beyond the range of double.
inline bool parse_finite(const std::string& s, double* v) {
  if (!is_decimal_number(s)) return false;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return false;
  *v = x;
  return true;
}

/// An unsigned decimal integer, the whole of s: digits only (no sign, no space, and no leading
/// zero, so "010" is refused rather than read as octal or as ten), at most 2^64 - 1; false (v
/// unchanged) otherwise.
inline bool parse_decimal(const std::string& s, std::uint64_t* v) {
  if (s.empty() || s.size() > 20 || (s.size() > 1 && s[0] == '0')) return false;
  std::uint64_t x = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
    if (x > (UINT64_MAX - d) / 10u) return false;
    x = x * 10u + d;
  }
  *v = x;
  return true;
}

/// parse_decimal within [lo, hi]; false (v unchanged) otherwise.
inline bool parse_count(const std::string& s, std::uint64_t lo, std::uint64_t hi, std::uint64_t* v) {
  std::uint64_t x = 0;
  if (!parse_decimal(s, &x) || x < lo || x > hi) return false;
  *v = x;
  return true;
}

}  // namespace cfik::args
