// psi of a moving sphere against a static capped cylinder (ERRATA.md, "Static obstacles").
#pragma once

#include <Eigen/Core>

#include "cfik/types.hpp"
#include "cfik/vo/detail.hpp"
#include "cfik/vo/swept.hpp"

namespace cfik::vo {
namespace detail {

/// Exact signed distance (m) to the solid cylinder sqrt(x^2 + y^2) <= radius, |z| <= half_length
/// of frame O, and a subgradient (unit vector, frame O). With a = sqrt(x^2 + y^2) - radius and
/// b = |z| - half_length: inside max(a, b), outside ||(max(a, 0), max(b, 0))||.
/// Real-time safe: yes.
template <typename S>
struct CylinderSignedDistance {
  S radius_m;
  S half_length_m;
  S operator()(const Vec3<S>& x_O, Vec3<S>& grad_O) const noexcept {
    const S rho = hypot2(x_O.x(), x_O.y());
    const S a = rho - radius_m;
    const S b = Eigen::numext::abs(x_O.z()) - half_length_m;
    Vec3<S> e_r = Vec3<S>::UnitX();
    if (rho > S(0)) {
      e_r = Vec3<S>(x_O.x() / rho, x_O.y() / rho, S(0));
    }
    const Vec3<S> e_z(S(0), S(0), x_O.z() >= S(0) ? S(1) : S(-1));
    if (a > S(0) && b > S(0)) {
      const S d = hypot2(a, b);
      grad_O = (a / d) * e_r + (b / d) * e_z;
      return d;
    }
    if (a > b) {
      grad_O = e_r;
      return a;
    }
    grad_O = e_z;
    return b;
  }
};

}  // namespace detail

/// psi of sphere S (centre p_BS (m), radius r (m) including any margin, velocity v_BS (m/s), all
/// in frame B) against the static solid cylinder of pose X_BO (axis = z of O, centred at O),
/// radius radius_m (m) and half length half_length_m (m), over the window tau_s (s):
///   value = (r - min_{t in [0, tau]} sd_cyl(p_BS + t v_BS)) / tau   (m/s),
/// > 0 exactly when the swept sphere penetrates the cylinder within tau; continuous. Same
/// minimisation and gradients as sphere_box (docs/collision.md).
/// Preconditions: finite inputs, r > 0, radius and half length > 0, tau_s > 0, X_BO.R a rotation.
///
/// Real-time safe: yes.
template <typename S>
PsiStatic<S> sphere_cylinder(const Vec3<S>& p_BS, S r, const Vec3<S>& v_BS, const Pose<S>& X_BO,
                             S radius_m, S half_length_m, S tau_s) noexcept {
  const detail::CylinderSignedDistance<S> sd{radius_m, half_length_m};
  return detail::swept_sphere_psi(sd, p_BS, r, v_BS, X_BO, tau_s);
}

}  // namespace cfik::vo
