// Comma-separated lists on the programs' command lines ("1,2,3", "cfik,kdl_lma"). Not real-time
// code.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cfik::args {

/// The fields of s between commas. Empty fields are kept ("1,,2" gives three, "1," two, "" one),
/// so a caller that checks every field refuses a stray comma.
inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace cfik::args
