// The programs' strict number parsing: what a user may type is read exactly, and everything
// the docs call a bad argument (a prefix, hex, octal-looking zeros, nan, out of range) is
// refused with the output left unchanged. Expected values are written out by hand.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "cfik_args/parse_number.hpp"

namespace {

using cfik::args::parse_count;
using cfik::args::parse_decimal;
using cfik::args::parse_finite;

constexpr double kUntouched = -123.25;

TEST(ParseFinite, AcceptsPlainDecimals) {
  const struct {
    const char* text;
    double value;
  } cases[] = {{"0", 0.0},      {"10", 10.0},   {"0.5", 0.5},     {".5", 0.5},      {"5.", 5.0},
               {"-1.25", -1.25}, {"+2", 2.0},   {"1e3", 1000.0},  {"2.5E-1", 0.25}, {"1e+2", 100.0},
               {"0.001", 0.001}, {"100000", 1e5}};
  for (const auto& c : cases) {
    double v = kUntouched;
    EXPECT_TRUE(parse_finite(c.text, &v)) << c.text;
    EXPECT_EQ(v, c.value) << c.text;
  }
}

TEST(ParseFinite, RefusesWhatTheDocsCallBad) {
  const char* bad[] = {"",    " 5",  "5 ",  "5x",   "5%",  "010",  "-010",   "00.5", "0x10", "0x1p3",
                       "nan", "inf", "-inf", "infinity", "1e", "1e+", "e5", ".",  "-",    "+",
                       "1.2.3", "--1", "1e400", "1,5"};
  for (const char* text : bad) {
    double v = kUntouched;
    EXPECT_FALSE(parse_finite(text, &v)) << text;
    EXPECT_EQ(v, kUntouched) << text;
  }
}

TEST(ParseDecimal, ReadsTheWholeRangeOfUint64) {
  std::uint64_t v = 7;
  EXPECT_TRUE(parse_decimal("0", &v));
  EXPECT_EQ(v, 0u);
  EXPECT_TRUE(parse_decimal("18446744073709551615", &v));
  EXPECT_EQ(v, UINT64_MAX);
  const char* bad[] = {"", "-1", "+1", "010", "1.5", "1e3", " 1", "18446744073709551616", "99999999999999999999"};
  for (const char* text : bad) {
    v = 7;
    EXPECT_FALSE(parse_decimal(text, &v)) << text;
    EXPECT_EQ(v, 7u) << text;
  }
}

TEST(ParseCount, HonoursBothBounds) {
  std::uint64_t v = 7;
  EXPECT_FALSE(parse_count("0", 1, 10, &v));
  EXPECT_FALSE(parse_count("11", 1, 10, &v));
  EXPECT_EQ(v, 7u);
  EXPECT_TRUE(parse_count("1", 1, 10, &v));
  EXPECT_EQ(v, 1u);
  EXPECT_TRUE(parse_count("10", 1, 10, &v));
  EXPECT_EQ(v, 10u);
}

}  // namespace
