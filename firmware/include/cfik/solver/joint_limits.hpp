// Joint-limit rules (errata, "Joint limits"): the paper's Table 1 wrap for the one-shot solve,
// plain clamping (position and velocity over dt) for the tracking step. Real-time safe: yes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

namespace cfik::solver_detail {

/// Table 1: a joint that left its range is moved back by whole turns (2 pi) when that lands
/// inside the range; when it does not, it is clamped to the limit it left through.
template <typename S>
inline S wrap_table1(S q, S q_min, S q_max) noexcept {
  constexpr S kTwoPi = S(6.283185307179586476925286766559);
  if (q < q_min) {
    const S w = q + kTwoPi * std::ceil((q_min - q) / kTwoPi);
    return w <= q_max ? w : q_min;
  }
  if (q > q_max) {
    const S w = q - kTwoPi * std::ceil((q - q_max) / kTwoPi);
    return w >= q_min ? w : q_max;
  }
  return q;
}

/// A limit in S, rounded inwards: never outside the double-precision limit (float rounding
/// would otherwise put a clamped joint up to half an ulp beyond it).
template <typename S>
inline S limit_in(double v, bool is_min) noexcept {
  S f = static_cast<S>(v);
  if (is_min && static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<S>::infinity());
  if (!is_min && static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<S>::infinity());
  return f;
}

/// The tolerance on an input joint outside its limit: 1e-9 rad, or two ulps of S at the limit
/// when S is coarser (float).
template <typename S>
inline double limit_tolerance(double limit) noexcept {
  const double ulp2 = 2.0 * static_cast<double>(std::numeric_limits<S>::epsilon()) * std::abs(limit);
  return ulp2 > 1e-9 ? ulp2 : 1e-9;
}

template <typename S>
inline S clamp(S v, S lo, S hi) noexcept {
  return v < lo ? lo : (v > hi ? hi : v);
}

/// Every joint of q finite and inside [q_min - tol, q_max + tol], tol = limit_tolerance<S>.
template <typename S, int N>
inline bool within_limits(const Eigen::Matrix<S, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& q_min,
                          const std::array<double, static_cast<std::size_t>(N)>& q_max) noexcept {
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double v = static_cast<double>(q[i]);
    if (!std::isfinite(v) || v < q_min[k] - limit_tolerance<S>(q_min[k]) ||
        v > q_max[k] + limit_tolerance<S>(q_max[k]))
      return false;
  }
  return true;
}

/// A safe stand-in for an invalid configuration: finite entries clamped into the limits,
/// non-finite ones replaced by the middle of their range.
template <typename S, int N>
inline void make_safe(const Eigen::Matrix<S, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& q_min,
                      const std::array<double, static_cast<std::size_t>(N)>& q_max, Eigen::Matrix<S, N, 1>& out) noexcept {
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const S lo = limit_in<S>(q_min[k], true);
    const S hi = limit_in<S>(q_max[k], false);
    out[i] = std::isfinite(q[i]) ? clamp(q[i], lo, hi) : S(0.5) * (lo + hi);
  }
}

}  // namespace cfik::solver_detail
