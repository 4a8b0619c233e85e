// Shared by cholesky_test.cpp and dls_test.cpp: the typed-test case (scalar, rows) and a
// seeded fill of a fixed-size matrix with U(-1, 1) entries.
#pragma once

#include <Eigen/Core>
#include <random>

namespace cfik_test {

template <typename S, int R>
struct LinalgCase {
  using Scalar = S;
  static constexpr int kR = R;
};

/// A matrix with every entry drawn from U(-1, 1) (in double, then cast to the scalar).
template <typename S, int R, int C>
Eigen::Matrix<S, R, C> random_uniform(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Matrix<S, R, C> m;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = static_cast<S>(uniform(gen));
  return m;
}

}  // namespace cfik_test
