// psi of a moving sphere against a static box (ERRATA.md, "Static obstacles").
#pragma once

#include <Eigen/Core>

#include "cfik/types.hpp"
#include "cfik/vo/swept.hpp"

namespace cfik::vo {
namespace detail {

/// Exact signed distance (m) to the box |x_i| <= h_i of frame O, and a subgradient (unit vector,
/// frame O): outside the distance to the closest point, inside the largest face term
/// |x_i| - h_i. Real-time safe: yes.
template <typename S>
struct BoxSignedDistance {
  Vec3<S> half_extents_m;
  S operator()(const Vec3<S>& x_O, Vec3<S>& grad_O) const noexcept {
    const Vec3<S> q = x_O.cwiseAbs() - half_extents_m;
    // The first largest face term (ties keep the lower axis). Written out: GCC 12 mis-reads the
    // unrolled loop form as indexing q[3] (-Warray-bounds).
    int k = 0;
    if (q[1] > q[k]) k = 1;
    if (q[2] > q[k]) k = 2;
    grad_O.setZero();
    if (q[k] > S(0)) {
      const Vec3<S> outside = q.cwiseMax(S(0));
      const S d = outside.norm();
      for (int i = 0; i < 3; ++i) {
        grad_O[i] = (x_O[i] >= S(0) ? outside[i] : -outside[i]) / d;
      }
      return d;
    }
    grad_O[k] = x_O[k] >= S(0) ? S(1) : S(-1);
    return q[k];
  }
};

}  // namespace detail

/// psi of sphere S (centre p_BS (m), radius r (m) including any margin, velocity v_BS (m/s), all
/// in frame B) against the static box of pose X_BO (O at the box centre, faces normal to O's
/// axes) and half extents half_extents_m (m, in O), over the window tau_s (s):
///   value = (r - min_{t in [0, tau]} sd_box(p_BS + t v_BS)) / tau   (m/s),
/// > 0 exactly when the swept sphere penetrates the box within tau; continuous. Gradients by the
/// envelope theorem (docs/collision.md). The minimisation over t is a bisection on the slope with
/// a fixed step count (42 in double, 24 in float): deterministic, bounded time.
/// Preconditions: finite inputs, r > 0, half extents > 0, tau_s > 0, X_BO.R a rotation.
///
/// Real-time safe: yes.
template <typename S>
PsiStatic<S> sphere_box(const Vec3<S>& p_BS, S r, const Vec3<S>& v_BS, const Pose<S>& X_BO,
                        const Vec3<S>& half_extents_m, S tau_s) noexcept {
  const detail::BoxSignedDistance<S> sd{half_extents_m};
  return detail::swept_sphere_psi(sd, p_BS, r, v_BS, X_BO, tau_s);
}

}  // namespace cfik::vo
