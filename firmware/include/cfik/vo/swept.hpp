// psi of a sphere swept along a straight line against a static convex shape (ERRATA.md, "Static
// obstacles"); shared by sphere_box.hpp and sphere_cylinder.hpp. Formulas and derivations:
// docs/collision.md, section 2 ("Sphere vs static box and cylinder").
#pragma once

#include <Eigen/Core>

#include "cfik/types.hpp"

namespace cfik::vo {

/// psi of a moving sphere against a static shape, and its partial derivatives. Frame B (the
/// caller's frame, the arm's base frame in cfik) for every vector.
template <typename S>
struct PsiStatic {
  /// (r - min_{t in [0, tau]} sd(p_BS + t v_BS)) / tau (m/s), sd the exact signed distance to the
  /// shape. > 0 exactly when the swept sphere penetrates the shape within tau; continuous.
  S value = S(0);
  /// d value / d p_BS at fixed v_BS (1/s).
  Vec3<S> d_dp = Vec3<S>::Zero();
  /// d value / d v_BS at fixed p_BS (1).
  Vec3<S> d_dv = Vec3<S>::Zero();
  /// sd(p_BS) < r: the sphere already penetrates the shape at t = 0 (then value > 0).
  bool overlap = false;
  /// Added member: the time (s) in [0, tau] of the closest approach (the minimiser t*).
  S t_closest_s = S(0);
  /// Added member: min over t in [0, tau] of sd(p_BS + t v_BS) (m), the clearance of the centre
  /// path; the sphere's surface clearance is this minus r.
  S min_sd_m = S(0);
};

namespace detail {

/// Bisection steps on the slope of t -> sd(p + t v): the bracket ends at tau * 2^-steps.
template <typename S>
struct SweptSteps {
  static constexpr int value = 42;
};
template <>
struct SweptSteps<float> {
  static constexpr int value = 24;
};

/// The shared minimisation. `sd(x_O, grad_O)` returns the signed distance (m) of a point given in
/// the shape's frame O and writes a subgradient; it must be the signed distance of a convex set,
/// so t -> sd(p + t v) is convex and its slope non-decreasing. Fixed step count, deterministic.
/// Real-time safe: yes.
template <typename S, typename SignedDistance>
PsiStatic<S> swept_sphere_psi(const SignedDistance& sd, const Vec3<S>& p_BS, S r,
                              const Vec3<S>& v_BS, const Pose<S>& X_BO, S tau_s) noexcept {
  PsiStatic<S> out;
  // R_OB = R_BO^T copied element by element: Eigen's `= R.transpose()` tripped GCC 12's
  // -Wmaybe-uninitialized inside its aliasing check (a false positive, assert builds only), and
  // using the transpose as an expression changes the rounding of the products below.
  Mat3<S> R_OB;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R_OB(i, j) = X_BO.R(j, i);
  }
  const Vec3<S> p_O = R_OB * (p_BS - X_BO.p);
  const Vec3<S> v_O = R_OB * v_BS;

  Vec3<S> n_lo;
  const S sd_0 = sd(p_O, n_lo);
  const S slope_0 = n_lo.dot(v_O);
  S t_star = S(0);
  S v_min = sd_0;
  Vec3<S> n_O = n_lo;
  if (slope_0 < S(0)) {
    Vec3<S> n_hi;
    const S sd_tau = sd(Vec3<S>(p_O + tau_s * v_O), n_hi);
    const S slope_tau = n_hi.dot(v_O);
    if (!(slope_tau > S(0))) {
      // Still approaching at tau: the closest point is the end of the path.
      t_star = tau_s;
      v_min = sd_tau;
      n_O = n_hi;
    } else {
      // Interior minimum: bisect on the sign of the slope, keeping the bracket [lo, hi] with a
      // negative slope at lo and a non-negative one at hi.
      S lo = S(0), hi = tau_s, sd_lo = sd_0, sd_hi = sd_tau, s_lo = slope_0, s_hi = slope_tau;
      for (int k = 0; k < SweptSteps<S>::value; ++k) {
        const S mid = S(0.5) * (lo + hi);
        Vec3<S> n_mid;
        const S sd_mid = sd(Vec3<S>(p_O + mid * v_O), n_mid);
        const S s_mid = n_mid.dot(v_O);
        if (s_mid < S(0)) {
          lo = mid, sd_lo = sd_mid, s_lo = s_mid, n_lo = n_mid;
        } else {
          hi = mid, sd_hi = sd_mid, s_hi = s_mid, n_hi = n_mid;
        }
      }
      // The supporting lines at lo and hi meet at the minimum of a kink (exact for the piecewise
      // linear inside of a box) and within O(bracket^2) of a smooth minimum.
      const S denom = s_hi - s_lo;  // > 0
      S t_x = (sd_hi - sd_lo + s_lo * lo - s_hi * hi) / (s_lo - s_hi);
      t_x = t_x < lo ? lo : (t_x > hi ? hi : t_x);
      t_star = t_x;
      v_min = sd_lo + s_lo * (t_x - lo);
      // Envelope theorem at a kink between two pieces: the weights that make the combined slope
      // zero (docs/collision.md); at a smooth minimum both normals agree.
      const S w_lo = s_hi / denom;
      const S w_hi = -s_lo / denom;
      n_O = w_lo * n_lo + w_hi * n_hi;
    }
  }
  const S inv_tau = S(1) / tau_s;
  const Vec3<S> n_B = X_BO.R * n_O;
  out.value = (r - v_min) * inv_tau;
  out.d_dp = -inv_tau * n_B;
  out.d_dv = -(t_star * inv_tau) * n_B;
  out.overlap = sd_0 < r;
  out.t_closest_s = t_star;
  out.min_sd_m = v_min;
  return out;
}

}  // namespace detail
}  // namespace cfik::vo
