// detail::sincos, the batched sin/cos that every generated link_frames calls once for all joints,
// against std::sin / std::cos:
//   - double: at most 1 ulp from libm over [-2 pi, 2 pi] (a dense grid, random values, and values
//     within a few ulps of every multiple of pi/2 there), over random values up to the reduction
//     bound 1e5, near multiples of pi/2 up to the bound, at tiny and subnormal arguments;
//   - float (evaluated in double, rounded once): at most 1 ulp from libm's float sin/cos;
//   - above the bound, +-Inf and NaN: the lane is libm's value (NaN for NaN and +-Inf), other
//     lanes unaffected; sign of zero kept; odd lane counts; x aliasing an output;
//   - the generated FK propagates a NaN joint angle into the pose and the Jacobian.
// Two generated headers are included in this one translation unit: each has its own
// cfik::model::<name>::detail, so they must not clash (the build of this file is that check).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa7.hpp"
#include "kinematics_testing.hpp"

namespace {

namespace d = cfik::model::iiwa7::detail;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBound = d::kSinCosReduceMax;
constexpr std::int64_t kMaxUlpDouble = 1;
constexpr std::int64_t kMaxUlpFloat = 1;

// Distance in ulps between two finite values of the same type: the number of representable
// values between them (+0 and -0 are 0 apart).
std::int64_t ulp_distance(double a, double b) {
  auto key = [](double v) {
    std::int64_t i = 0;
    std::memcpy(&i, &v, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t ka = key(a);
  const std::int64_t kb = key(b);
  return ka > kb ? ka - kb : kb - ka;
}

std::int64_t ulp_distance(float a, float b) {
  auto key = [](float v) {
    std::int32_t i = 0;
    std::memcpy(&i, &v, sizeof i);
    return static_cast<std::int64_t>(i < 0 ? std::numeric_limits<std::int32_t>::min() - i : i);
  };
  const std::int64_t ka = key(a);
  const std::int64_t kb = key(b);
  return ka > kb ? ka - kb : kb - ka;
}

// Max ulp error of detail::sincos vs libm over a set of arguments, evaluated 8 at a time (the
// way link_frames calls it), with the worst argument.
template <typename S>
struct Accuracy {
  std::int64_t max_sin = 0;
  std::int64_t max_cos = 0;
  S worst_sin = 0;
  S worst_cos = 0;
  long count = 0;
  long differs = 0;  // results not bit-equal to libm (information only)
  std::array<S, 8> batch{};
  std::size_t fill = 0;

  void add(S x) {
    batch[fill++] = x;
    if (fill == batch.size()) flush();
  }
  void flush() {
    std::array<S, 8> s{};
    std::array<S, 8> c{};
    d::sincos(batch, s, c);
    for (std::size_t i = 0; i < fill; ++i) {
      const S x = batch[i];
      const S rs = std::sin(x);
      const S rc = std::cos(x);
      const std::int64_t es = ulp_distance(s[i], rs);
      const std::int64_t ec = ulp_distance(c[i], rc);
      if (es > max_sin) { max_sin = es; worst_sin = x; }
      if (ec > max_cos) { max_cos = ec; worst_cos = x; }
      differs += (s[i] != rs) + (c[i] != rc);
      ++count;
    }
    fill = 0;
  }
  std::string report() const {
    return "over " + std::to_string(count) + " arguments: max sin error " + std::to_string(max_sin) +
           " ulp at " + std::to_string(static_cast<double>(worst_sin)) + ", max cos error " +
           std::to_string(max_cos) + " ulp at " + std::to_string(static_cast<double>(worst_cos)) + "; " +
           std::to_string(differs) + " of " + std::to_string(2 * count) + " results differ from libm";
  }
};

template <typename S>
void expect_within(Accuracy<S>& acc, std::int64_t max_ulp, long min_count) {
  acc.flush();
  ASSERT_GE(acc.count, min_count);  // the sampling below really ran
  EXPECT_LE(acc.max_sin, max_ulp) << acc.report();
  EXPECT_LE(acc.max_cos, max_ulp) << acc.report();
  std::cout << "  " << acc.report() << "\n";
}

// Every multiple of pi/2 in [-lim, lim], and the `ulps` doubles on each side of it.
void add_near_multiples(Accuracy<double>& acc, double lim, long stride, int ulps) {
  const long kmax = static_cast<long>(lim / (kPi / 2));
  for (long k = -kmax; k <= kmax; k += stride) {
    const double m = static_cast<double>(k) * (kPi / 2);
    double up = m;
    double down = m;
    acc.add(m);
    for (int i = 0; i < ulps; ++i) {
      up = std::nextafter(up, std::numeric_limits<double>::infinity());
      down = std::nextafter(down, -std::numeric_limits<double>::infinity());
      acc.add(up);
      acc.add(down);
    }
  }
}

TEST(SinCos, DoubleWithinOneUlpOfLibmOnTheJointRange) {
  Accuracy<double> acc;
  constexpr long kGrid = 2000000;  // step 2 pi / 1e6 = 6.3e-6 rad
  for (long i = -kGrid; i <= kGrid; ++i) acc.add(2 * kPi * static_cast<double>(i) / static_cast<double>(kGrid));
  std::mt19937_64 rng(cfik::test::kSeed);
  std::uniform_real_distribution<double> u(-2 * kPi, 2 * kPi);
  for (int i = 0; i < 1000000; ++i) acc.add(u(rng));
  add_near_multiples(acc, 2 * kPi, 1, 64);  // includes the doubles nearest to +-pi/2, +-pi, ...
  expect_within(acc, kMaxUlpDouble, 5000000);
}

TEST(SinCos, DoubleWithinOneUlpOfLibmUpToTheReductionBound) {
  Accuracy<double> acc;
  std::mt19937_64 rng(cfik::test::kSeed + 1);
  std::uniform_real_distribution<double> u(-kBound, kBound);
  for (int i = 0; i < 2000000; ++i) acc.add(u(rng));
  add_near_multiples(acc, kBound, 7, 4);  // every 7th multiple of pi/2 up to 1e5
  acc.add(kBound);
  acc.add(-kBound);
  expect_within(acc, kMaxUlpDouble, 2000000);
}

TEST(SinCos, DoubleTinyAndSubnormalArguments) {
  Accuracy<double> acc;
  for (int e = -1074; e < 0; ++e) {  // 2^-1074 (the smallest subnormal) up to 1
    for (const double m : {1.0, 1.37, 1.9}) {
      const double x = std::ldexp(m, e);
      acc.add(x);
      acc.add(-x);
    }
  }
  expect_within(acc, kMaxUlpDouble, 2000);
  // sin(x) = x exactly below 2^-27 (libm agrees); the sign of zero is kept.
  std::array<double, 4> x = {0.0, -0.0, 1e-300, -std::numeric_limits<double>::denorm_min()};
  std::array<double, 4> s{};
  std::array<double, 4> c{};
  d::sincos(x, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_FALSE(std::signbit(s[0]));
  EXPECT_EQ(s[1], 0.0);
  EXPECT_TRUE(std::signbit(s[1]));
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  EXPECT_EQ(s[2], 1e-300);
  EXPECT_EQ(s[3], -std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(c[2], 1.0);
  EXPECT_EQ(c[3], 1.0);
}

TEST(SinCos, FloatWithinOneUlpOfLibm) {
  Accuracy<float> acc;
  constexpr long kGrid = 2000000;
  for (long i = -kGrid; i <= kGrid; ++i) {
    acc.add(static_cast<float>(2 * kPi * static_cast<double>(i) / static_cast<double>(kGrid)));
  }
  std::mt19937_64 rng(cfik::test::kSeed + 2);
  std::uniform_real_distribution<float> u(-static_cast<float>(kBound), static_cast<float>(kBound));
  for (int i = 0; i < 1000000; ++i) acc.add(u(rng));
  // The floats nearest to multiples of pi/2 in [-2 pi, 2 pi] and their neighbours.
  for (int k = -4; k <= 4; ++k) {
    float v = static_cast<float>(k * (kPi / 2));
    for (int i = 0; i < 64; ++i) v = std::nextafter(v, -std::numeric_limits<float>::infinity());
    for (int i = 0; i < 129; ++i) {
      acc.add(v);
      v = std::nextafter(v, std::numeric_limits<float>::infinity());
    }
  }
  expect_within(acc, kMaxUlpFloat, 5000000);

  // Rounded once from an accurate double, the float results are libm's double results rounded to
  // float, except (rarely) where the double lies within its own error of a float rounding boundary.
  long mismatches = 0;
  long n = 0;
  std::uniform_real_distribution<float> joint(-2 * static_cast<float>(kPi), 2 * static_cast<float>(kPi));
  for (int i = 0; i < 250000; ++i) {
    std::array<float, 8> x{};
    for (float& v : x) v = joint(rng);
    std::array<float, 8> s{};
    std::array<float, 8> c{};
    d::sincos(x, s, c);
    for (std::size_t j = 0; j < x.size(); ++j) {
      const float rs = static_cast<float>(std::sin(static_cast<double>(x[j])));
      const float rc = static_cast<float>(std::cos(static_cast<double>(x[j])));
      EXPECT_LE(ulp_distance(s[j], rs), 1);
      EXPECT_LE(ulp_distance(c[j], rc), 1);
      mismatches += (s[j] != rs) + (c[j] != rc);
      n += 2;
    }
  }
  EXPECT_LE(mismatches, n / 100000) << mismatches << " of " << n;
  std::cout << "  float vs libm double rounded to float: " << mismatches << " of " << n << " results differ\n";
}

TEST(SinCos, OutOfRangeInfAndNaNAreLibmAndLeaveOtherLanesAlone) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double qnan = std::numeric_limits<double>::quiet_NaN();
  const std::array<double, 8> x = {0.5,  std::nextafter(kBound, kInf), 1e22, -std::numeric_limits<double>::max(),
                                   kInf, -kInf, qnan, -qnan};
  std::array<double, 8> s{};
  std::array<double, 8> c{};
  d::sincos(x, s, c);
  EXPECT_LE(ulp_distance(s[0], std::sin(0.5)), kMaxUlpDouble);
  EXPECT_LE(ulp_distance(c[0], std::cos(0.5)), kMaxUlpDouble);
  for (std::size_t i = 1; i < 4; ++i) {  // above the bound: libm's value, bit for bit
    EXPECT_EQ(s[i], std::sin(x[i])) << "x = " << x[i];
    EXPECT_EQ(c[i], std::cos(x[i])) << "x = " << x[i];
  }
  for (std::size_t i = 4; i < 8; ++i) {  // +-Inf and NaN: NaN
    EXPECT_TRUE(std::isnan(s[i])) << "x = " << x[i];
    EXPECT_TRUE(std::isnan(c[i])) << "x = " << x[i];
  }
  // The same for float.
  const std::array<float, 4> xf = {0.5f, 3e5f, std::numeric_limits<float>::infinity(),
                                   std::numeric_limits<float>::quiet_NaN()};
  std::array<float, 4> sf{};
  std::array<float, 4> cf{};
  d::sincos(xf, sf, cf);
  EXPECT_LE(ulp_distance(sf[0], std::sin(0.5f)), kMaxUlpFloat);
  EXPECT_LE(ulp_distance(sf[1], std::sin(3e5f)), kMaxUlpFloat);
  EXPECT_LE(ulp_distance(cf[1], std::cos(3e5f)), kMaxUlpFloat);
  EXPECT_TRUE(std::isnan(sf[2]) && std::isnan(cf[2]));
  EXPECT_TRUE(std::isnan(sf[3]) && std::isnan(cf[3]));
}

TEST(SinCos, AnyLaneCountAndAliasing) {
  // N = 1, 3, 7 (no vector remainder-free layout) give the same values as N = 8.
  const std::array<double, 8> x8 = {-6.0, -2.5, -1.0, 0.25, 1.5, 2.75, 4.0, 6.2};
  std::array<double, 8> s8{};
  std::array<double, 8> c8{};
  d::sincos(x8, s8, c8);
  std::array<double, 7> x7{};
  for (std::size_t i = 0; i < 7; ++i) x7[i] = x8[i];
  std::array<double, 7> s7{};
  std::array<double, 7> c7{};
  d::sincos(x7, s7, c7);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(s7[i], s8[i]);
    EXPECT_EQ(c7[i], c8[i]);
  }
  std::array<double, 1> x1 = {x8[3]};
  std::array<double, 1> s1{};
  std::array<double, 1> c1{};
  d::sincos(x1, s1, c1);
  EXPECT_EQ(s1[0], s8[3]);
  EXPECT_EQ(c1[0], c8[3]);
  // x may be one of the outputs.
  std::array<double, 3> a = {x8[0], x8[1], x8[2]};
  std::array<double, 3> ca{};
  d::sincos(a, a, ca);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i], s8[i]);
    EXPECT_EQ(ca[i], c8[i]);
  }
  // Each generated header has its own copy; they agree.
  std::array<double, 8> sb{};
  std::array<double, 8> cb{};
  cfik::model::baxter_right::detail::sincos(x8, sb, cb);
  EXPECT_EQ(sb, s8);
  EXPECT_EQ(cb, c8);
}

TEST(SinCos, GeneratedFkPropagatesNaN) {
  using Chain = cfik::model::iiwa7::Chain;
  for (int j = 0; j < Chain::kDof; ++j) {
    cfik::test::JointVec<Chain> q = cfik::test::JointVec<Chain>::Constant(0.3);
    q[j] = std::numeric_limits<double>::quiet_NaN();
    Chain::Frames<double> f;
    Chain::link_frames(q, f);
    Eigen::Matrix<double, 6, Chain::kDof> J;
    Chain::jacobian(f, J);
    EXPECT_TRUE(f.p_BE.array().isNaN().any() || f.R_BE.array().isNaN().any()) << "joint " << j;
    // The geometric Jacobian does not depend on the last joint's angle.
    if (j < Chain::kDof - 1) {
      EXPECT_TRUE(J.array().isNaN().any()) << "joint " << j;
    }
  }
}

}  // namespace
