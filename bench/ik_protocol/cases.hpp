// The protocol's query set (random q inside the limits -> FK target; mid and near seeds) and the
// statistics of one solver on it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cfik/types.hpp"
#include "rng.hpp"
#include "robots.hpp"

namespace cfik::bench {

/// Fixed generator seed of the query set (the same targets for every solver and every run).
inline constexpr std::uint64_t kQuerySeed = 0x5EEDC0DE2015ull;
/// Half-width of the near-seed perturbation (rad per joint).
inline constexpr double kNearRad = 0.1;

/// A configuration uniform inside the position limits. Real-time safe: yes.
template <class R>
typename R::Q random_q(Rng& rng) {
  typename R::Q q;
  for (int j = 0; j < R::kDof; ++j)
    q[j] = rng.uniform(R::kQMin[static_cast<std::size_t>(j)], R::kQMax[static_cast<std::size_t>(j)]);
  return q;
}

template <class R>
struct Cases {
  std::vector<typename R::Q> truth, mid, near;
  std::vector<Eigen::Matrix4d> X_BT;
  std::vector<Pose<double>> target;  ///< X_BT as cfik's Pose
};

/// n random reachable targets with their mid and near seeds. Real-time safe: no (it fills
/// std::vectors; set-up before the timed loop).
template <class R>
Cases<R> make_cases(int n) {
  Cases<R> c;
  Rng rng(kQuerySeed ^ static_cast<std::uint64_t>(R::kDof) ^ (R::kLabel[0] == 'i' ? 0x11ull : 0x22ull));
  typename R::Q q_mid;
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    q_mid[j] = 0.5 * (R::kQMin[u] + R::kQMax[u]);
  }
  for (int i = 0; i < n; ++i) {
    const typename R::Q q = random_q<R>(rng);
    typename R::Q qn;
    for (int j = 0; j < R::kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      qn[j] = std::clamp(q[j] + rng.uniform(-kNearRad, kNearRad), R::kQMin[u], R::kQMax[u]);
    }
    Eigen::Matrix4d X;
    R::fk(q, X);
    Pose<double> P;
    P.R = X.topLeftCorner<3, 3>();
    P.p = X.topRightCorner<3, 1>();
    c.truth.push_back(q);
    c.mid.push_back(q_mid);
    c.near.push_back(qn);
    c.X_BT.push_back(X);
    c.target.push_back(P);
  }
  return c;
}

struct Stats {
  double rate_pct = 0, mean_us = 0, median_us = 0, max_us = 0;
  int late = 0;  ///< accurate results that came after the timeout (counted as failures)
};

/// Success rate, mean, true median (the mean of the two middle values for an even count) and
/// maximum. Real-time safe: no (it sorts a copy; report time only).
inline Stats summarize(std::vector<double> us, int ok) {
  Stats s;
  if (us.empty()) return s;
  s.rate_pct = 100.0 * ok / static_cast<double>(us.size());
  double sum = 0;
  for (double v : us) sum += v;
  s.mean_us = sum / static_cast<double>(us.size());
  std::sort(us.begin(), us.end());
  const std::size_t m = us.size() / 2;
  s.median_us = us.size() % 2 ? us[m] : 0.5 * (us[m - 1] + us[m]);
  s.max_us = us.back();
  return s;
}

}  // namespace cfik::bench
