// Small numeric helpers shared by the velocity-obstacle headers. Not part of the public API.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "cfik/types.hpp"

namespace cfik::vo::detail {

/// A unit vector perpendicular to the unit vector n, chosen deterministically (crossed with the
/// axis n is least aligned with). Real-time safe: yes.
template <typename S>
Vec3<S> any_perpendicular(const Vec3<S>& n) noexcept {
  const S ax = Eigen::numext::abs(n.x());
  const S ay = Eigen::numext::abs(n.y());
  const S az = Eigen::numext::abs(n.z());
  Vec3<S> axis = Vec3<S>::UnitX();
  if (ay <= ax && ay <= az) {
    axis = Vec3<S>::UnitY();
  } else if (az <= ax && az <= ay) {
    axis = Vec3<S>::UnitZ();
  }
  Vec3<S> p = n.cross(axis);
  const S len = p.norm();
  return len > S(0) ? Vec3<S>(p / len) : Vec3<S>(Vec3<S>::UnitX());
}

/// sqrt(a^2 + b^2) without overflow or underflow of the squares. Real-time safe: yes.
template <typename S>
S hypot2(S a, S b) noexcept {
  const S aa = Eigen::numext::abs(a);
  const S ab = Eigen::numext::abs(b);
  const S m = Eigen::numext::maxi(aa, ab);
  if (!(m > S(0))) return S(0);
  const S x = aa / m;
  const S y = ab / m;
  return m * Eigen::numext::sqrt(x * x + y * y);
}

/// +1 for x >= 0, -1 otherwise. Real-time safe: yes.
template <typename S>
S sign_nonneg(S x) noexcept {
  return x >= S(0) ? S(1) : S(-1);
}

}  // namespace cfik::vo::detail
