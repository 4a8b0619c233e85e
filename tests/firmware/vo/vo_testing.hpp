// Shared helpers of the velocity-obstacle tests: a seeded RNG, random vectors and rotations, and
// the case counts (fewer in the sanitizer build, where everything runs ~20x slower, and under
// qemu-user, CFIK_TEST_EMULATED, where it runs 30-90x slower: docs/cross.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>

namespace cfik_test {

#if defined(NDEBUG) && !defined(CFIK_TEST_EMULATED)
constexpr int kSignCases = 100000;   // per shape, the minimum
constexpr int kValueCases = 4000;
constexpr int kGradCases = 20000;
#else
constexpr int kSignCases = 1200;
constexpr int kValueCases = 100;
constexpr int kGradCases = 200;
#endif

using V3 = Eigen::Vector3d;

struct Rng {
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  V3 unit() {
    std::normal_distribution<double> n(0.0, 1.0);
    for (;;) {
      V3 v(n(gen), n(gen), n(gen));
      const double len = v.norm();
      if (len > 1e-6) return v / len;
    }
  }
  V3 in_ball(double radius) { return unit() * radius * std::cbrt(uniform(0.0, 1.0)); }
  V3 in_box(const V3& half) {
    return V3(uniform(-half.x(), half.x()), uniform(-half.y(), half.y()), uniform(-half.z(), half.z()));
  }
  Eigen::Matrix3d rotation() {
    const Eigen::Vector4d a = unit4();
    const Eigen::Quaterniond q(a[0], a[1], a[2], a[3]);
    return q.normalized().toRotationMatrix();
  }
  Eigen::Vector4d unit4() {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector4d v(n(gen), n(gen), n(gen), n(gen));
    return v / v.norm();
  }
  std::mt19937_64 gen;
};

}  // namespace cfik_test
