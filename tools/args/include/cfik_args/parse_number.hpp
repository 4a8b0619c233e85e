// Strict number parsing for the programs' command lines: the whole argument must be the number,
// so "5%", "abc", "", " 5", "nan" and out-of-range values are refused instead of read as 0 or
// as a prefix (what atof / atol do). Not real-time code.
#pragma once

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace cfik::args {

/// A finite decimal floating-point number, the whole of s; false (v unchanged) otherwise.
inline bool parse_finite(const std::string& s, double* v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return false;
  *v = x;
  return true;
}

}  // namespace cfik::args
