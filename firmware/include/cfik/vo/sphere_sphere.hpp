// The constraint factor psi of a pair of spheres: the signed distance, in velocity space, from
// the relative velocity to the boundary of the truncated velocity-obstacle cone (ERRATA.md,
// "Velocity obstacle" and "Constraint factor psi"). Formulas and derivations: docs/collision.md.
#pragma once

#include <Eigen/Core>

#include "cfik/types.hpp"
#include "cfik/vo/detail.hpp"

namespace cfik::vo {

/// psi of a sphere pair and its partial derivatives. All vectors in the caller's frame (the arm's
/// base frame B in cfik); the value is a speed (m/s).
template <typename S>
struct PsiPair {
  /// Signed distance (m/s) from v_rel to the boundary of VO^tau; > 0 inside (collision within
  /// tau), < 0 outside, 0 on the boundary. With `overlap`, the overlap rule of docs/collision.md.
  S value = S(0);
  /// d value / d v_rel (1). A unit vector when not overlapping.
  Vec3<S> d_dv = Vec3<S>::Zero();
  /// d value / d c (1/s), c = p_A - p_m. Since c = p_A - p_m, d value / d p_m = -d_dc at fixed
  /// v_rel.
  Vec3<S> d_dc = Vec3<S>::Zero();
  /// ||c|| < R: the spheres already overlap. Then value > 0, c_hat . d_dc < 0 (the value drops
  /// when the centres move apart) and d_dv is along +c_hat (closing speed raises the value).
  bool overlap = false;
};

namespace detail {

// Overlap rule (docs/collision.md, "Overlapping spheres"):
//   z = (R - ||c||) / tau + v_rel . c_hat,   nu = R / tau,
//   value = (z + sqrt(z^2 + nu^2)) / 2      (a smooth, strictly positive, increasing function of z)
// z is the closing speed plus the speed that would undo the penetration within tau.
template <typename S>
PsiPair<S> sphere_sphere_overlap(const Vec3<S>& c, S c_norm, S R, const Vec3<S>& v_rel,
                                 S tau_s) noexcept {
  PsiPair<S> out;
  out.overlap = true;
  const S inv_tau = S(1) / tau_s;
  // Below this separation the direction of c is numerically meaningless (concentric spheres):
  // use a fixed direction and drop the direction-change term of the gradient.
  const bool has_direction = c_norm > R * Eigen::NumTraits<S>::epsilon();
  Vec3<S> c_hat = Vec3<S>::UnitX();
  if (has_direction) {
    c_hat = c / c_norm;
  }
  const S x = v_rel.dot(c_hat);
  const S z = (R - c_norm) * inv_tau + x;
  const S nu = R * inv_tau;
  const S q = hypot2(z, nu);
  // Both forms equal (z + q) / 2; the second avoids cancellation for z << 0.
  S phi = z >= S(0) ? (z + q) * S(0.5) : (nu * S(0.5)) * (nu / (q - z));
  phi = Eigen::numext::maxi(phi, (std::numeric_limits<S>::min)());  // stays > 0
  const S dphi = q > S(0) ? phi / q : S(0.5);  // = (1 + z / q) / 2, in (0, 1)
  out.value = phi;
  out.d_dv = dphi * c_hat;
  out.d_dc = -(dphi * inv_tau) * c_hat;
  if (has_direction) {
    out.d_dc += (dphi / c_norm) * (v_rel - x * c_hat);
  }
  return out;
}

}  // namespace detail

/// psi for sphere S_m (centre p_m, velocity v_m) and sphere obstacle A (p_A, v_A).
///
/// Inputs, all in one frame (B): c = p_A - p_m (m); R = r_m + r_A + margin (m), R > 0;
/// v_rel = v_m - v_A (m/s); tau_s > 0 the time window (s). Preconditions: finite inputs,
/// R > 0, tau_s > 0 (the scene and the solver validate them).
///
/// VO^tau = { v : there is t in [0, tau] with ||t v - c|| <= R }, the cone from the origin around
/// c with half-angle asin(R / ||c||), cut off by the sphere of centre c / tau and radius R / tau.
/// Without overlap, value is the exact signed distance from v_rel to the boundary of VO^tau,
/// positive inside: R / tau - ||v_rel - c / tau|| where the closest boundary point lies on the
/// cut-off sphere, the distance to the cone's side where it lies there. Continuous; C^1 except on
/// the cone axis beyond c / tau (inside, where the side is equidistant all around). Near contact
/// (||c|| -> R) the true d_dc grows without bound; its 1/cos(alpha) factor is capped at
/// 1/sqrt(epsilon) so outputs stay finite. With overlap (||c|| < R) see PsiPair::overlap and
/// docs/collision.md. Outputs are finite for every finite input satisfying the preconditions
/// (v_rel = 0, v_rel along c, tiny R, large speeds).
///
/// Real-time safe: yes.
template <typename S>
PsiPair<S> sphere_sphere(const Vec3<S>& c, S R, const Vec3<S>& v_rel, S tau_s) noexcept {
  using Eigen::numext::maxi;
  using Eigen::numext::sqrt;
  const S c_norm2 = c.squaredNorm();
  const S c_norm = sqrt(c_norm2);
  if (c_norm < R) {
    return detail::sphere_sphere_overlap(c, c_norm, R, v_rel, tau_s);
  }
  PsiPair<S> out;
  const S inv_tau = S(1) / tau_s;
  const Vec3<S> c_hat = c / c_norm;  // c_norm >= R > 0
  const S sin_a = R / c_norm;
  const S tangent_len = sqrt(maxi(S(0), (c_norm - R) * (c_norm + R)));  // ||c|| cos(alpha)
  const S cos_a = tangent_len / c_norm;
  // In the plane of c and v_rel: axial x, radial y >= 0, e_perp the radial unit vector.
  const S x = v_rel.dot(c_hat);
  const Vec3<S> v_perp = v_rel - x * c_hat;
  const S y = v_perp.norm();
  const Vec3<S> e_perp = y > S(0) ? Vec3<S>(v_perp / y) : detail::any_perpendicular(c_hat);
  // s: coordinate of v_rel along the cone generator through its half-plane. The generator touches
  // the cut-off sphere at distance L = ||c|| cos(alpha) / tau from the apex, and the line through
  // the tangent point and the sphere's centre c / tau is s = L. Closest boundary point: on the
  // cut-off sphere for s < L, on the cone side for s >= L (docs/collision.md).
  const S s = x * cos_a + y * sin_a;
  const S L = tangent_len * inv_tau;
  if (s < L) {
    const Vec3<S> from_centre = v_rel - c * inv_tau;
    const S dist_centre = from_centre.norm();
    if (dist_centre > S(0)) {
      const Vec3<S> u = from_centre / dist_centre;
      out.value = R * inv_tau - dist_centre;
      out.d_dv = -u;
      out.d_dc = inv_tau * u;
      return out;
    }
  }
  // Cone side: value = ||v|| sin(alpha - theta), theta the angle between v_rel and c.
  out.value = x * sin_a - y * cos_a;
  out.d_dv = sin_a * c_hat - cos_a * e_perp;
  // d value / d c = s (d alpha / d c - d theta / d c), d alpha / d c = -tan(alpha) / ||c|| c_hat,
  // d theta / d c = -e_perp / ||c||.
  const S cos_floor = sqrt(Eigen::NumTraits<S>::epsilon());
  const S tan_a = sin_a / maxi(cos_a, cos_floor);
  out.d_dc = (s / c_norm) * (e_perp - tan_a * c_hat);
  return out;
}

}  // namespace cfik::vo
