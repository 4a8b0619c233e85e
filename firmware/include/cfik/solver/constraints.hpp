// The collision-free constraints of the CFIK solver: every psi of the robot's spheres against a
// scene, summed over the pairs with psi > 0, with d(sum psi)/d p_m per robot sphere; and the
// exact swept-contact check of one control step. Exposed for tests (gradient vs finite
// differences). All positions in the arm's base frame B. Real-time safe: yes.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "cfik/types.hpp"
#include "cfik/vo/neighbour.hpp"
#include "cfik/vo/sphere_box.hpp"
#include "cfik/vo/sphere_cylinder.hpp"
#include "cfik/vo/sphere_sphere.hpp"

namespace cfik {

/// How psi is evaluated (see docs/solver.md, "Constraints").
template <typename S>
struct ConstraintConfig {
  S tau_s = S(2);      ///< time window (s), > 0
  /// dt of the sphere velocities v_m = (p_m(q) - p_m(q0)) / dt_s; 0 = static (v_m = 0).
  S dt_s = S(0);
  S nr_factor = S(5);  ///< neighbour region factor (NR_m = nr_factor r_m, widened by speed)
  S margin_m = S(0);   ///< added to every radius sum / robot sphere radius (m)
  int self_owner = -1; ///< scene spheres with this owner (>= 0) are skipped
  /// Pairs with psi > -band_mps also enter dpsi_dp and psi_sphere (the solver keeps pairs just
  /// outside the velocity obstacle as constraints, so the task step cannot push them back in).
  /// 0: exactly the pairs with psi > 0 (the errata's sum).
  S band_mps = S(0);
};

/// Result of evaluate_constraints for M robot spheres.
template <typename S, int M>
struct ConstraintEval {
  S psi_sum = S(0);   ///< sum of psi over the pairs with psi > 0 (m/s)
  S psi_max = -std::numeric_limits<S>::infinity();  ///< largest psi of the pairs in the region
  int active = 0;     ///< pairs with psi > 0
  int in_region = 0;  ///< pairs inside the neighbour region (evaluated)
  bool overlap = false;
  /// d psi_sum / d p_m for every robot sphere m (1/s when dt_s > 0), the velocity dependence
  /// v_m = (p_m - p_m0) / dt included: d_dv / dt - d_dc for spheres, d_dv / dt + d_dp for shapes.
  Eigen::Matrix<S, 3, M> dpsi_dp = Eigen::Matrix<S, 3, M>::Zero();
  /// Sum of psi over each robot sphere's pairs with psi > -band (m/s).
  Eigen::Matrix<S, 1, M> psi_sphere = Eigen::Matrix<S, 1, M>::Zero();
  int banded = 0;  ///< pairs with psi > -band (includes the active ones)
};

namespace solver_detail {

template <typename S>
inline S bounding_radius(const Vec3<S>& h) noexcept {
  return h.norm();
}

// A psi that is not a number (an overflow the input bounds should prevent) is a predicted
// collision: every caller reads "clear" as !(psi > 0), which NaN would pass.
template <typename S>
inline S unsafe_if_not_finite(S psi) noexcept {
  return std::isfinite(psi) ? psi : std::numeric_limits<S>::infinity();
}

// Whether a sphere that penetrates a static shape at the start of a step is deeper in it at some
// time of the step: the smallest signed distance of its centre over the whole segment (`swept`,
// the swept psi with tau = the step) below the start's (`start`) by more than tol. The whole
// segment, not sampled points: the distance to a convex shape is convex along a line, so it can
// dip between samples (a sphere sliding past a box edge went 1.3 mm deeper between s = 0 and the
// middle, with the middle and the end no deeper). The swept minimum is a lower bound of the true
// one, so this errs towards "deeper". NaN counts as deeper.
template <typename S>
inline bool deeper_in_static(const vo::PsiStatic<S>& start, const vo::PsiStatic<S>& swept, S tol) noexcept {
  return !(swept.min_sd_m >= start.min_sd_m - tol);
}

}  // namespace solver_detail

/// psi of every (robot sphere, obstacle) pair inside the neighbour region.
/// p_BS: robot sphere centres now; p_BS0: at q0 (used only when cfg.dt_s > 0); radius_m: robot
/// radii; speed_bound: a bound on each robot sphere's speed (m/s) for the neighbour region.
template <typename S, int M, class SceneT>
inline void evaluate_constraints(const Eigen::Matrix<S, 3, M>& p_BS, const Eigen::Matrix<S, 3, M>& p_BS0,
                                 const std::array<double, static_cast<std::size_t>(M)>& radius_m, const std::array<S, static_cast<std::size_t>(M)>& speed_bound,
                                 const SceneT& scene, const ConstraintConfig<S>& cfg,
                                 ConstraintEval<S, M>& out) noexcept {
  out.psi_sum = S(0);
  out.psi_max = -std::numeric_limits<S>::infinity();
  out.active = 0;
  out.in_region = 0;
  out.overlap = false;
  out.dpsi_dp.setZero();
  out.psi_sphere.setZero();
  out.banded = 0;
  const S band = -cfg.band_mps;
  const bool moving = cfg.dt_s > S(0);
  const S inv_dt = moving ? S(1) / cfg.dt_s : S(0);
  const int ns = scene.sphere_count();
  const int nb = scene.box_count();
  const int nc = scene.cylinder_count();
  for (int m = 0; m < M; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    const S r_m = static_cast<S>(radius_m[mi]);
    const Vec3<S> p_m = p_BS.col(m);
    const Vec3<S> v_m = moving ? Vec3<S>((p_m - p_BS0.col(m)) * inv_dt) : Vec3<S>(Vec3<S>::Zero());
    Vec3<S> g = Vec3<S>::Zero();
    S psi_m = S(0);  // positive pairs
    S band_m = S(0); // pairs above -band
    for (int i = 0; i < ns; ++i) {
      const auto& o = scene.sphere(i);
      if (cfg.self_owner >= 0 && o.owner == cfg.self_owner) continue;
      const Vec3<S> c = o.p_B - p_m;
      const S gap = c.norm() - r_m - o.radius_m - cfg.margin_m;  // psi counts the margin: so must the region
      if (!vo::in_neighbour_region(gap, r_m, cfg.nr_factor, o.v_B.norm(), speed_bound[mi], cfg.tau_s)) continue;
      auto pp = vo::sphere_sphere(c, r_m + o.radius_m + cfg.margin_m, Vec3<S>(v_m - o.v_B), cfg.tau_s);
      pp.value = solver_detail::unsafe_if_not_finite(pp.value);
      ++out.in_region;
      out.overlap = out.overlap || pp.overlap;
      if (pp.value > out.psi_max) out.psi_max = pp.value;
      if (pp.value > S(0)) {
        ++out.active;
        psi_m += pp.value;
      }
      if (pp.value > band) {
        ++out.banded;
        band_m += pp.value;
        g += inv_dt * pp.d_dv - pp.d_dc;
      }
    }
    for (int i = 0; i < nb; ++i) {
      const auto& o = scene.box(i);
      const S gap = (p_m - o.X_BO.p).norm() - solver_detail::bounding_radius(o.half_extents_m) - r_m - cfg.margin_m;
      if (!vo::in_neighbour_region(gap, r_m, cfg.nr_factor, S(0), speed_bound[mi], cfg.tau_s)) continue;
      auto ps = vo::sphere_box(p_m, r_m + cfg.margin_m, v_m, o.X_BO, o.half_extents_m, cfg.tau_s);
      ps.value = solver_detail::unsafe_if_not_finite(ps.value);
      ++out.in_region;
      out.overlap = out.overlap || ps.overlap;
      if (ps.value > out.psi_max) out.psi_max = ps.value;
      if (ps.value > S(0)) {
        ++out.active;
        psi_m += ps.value;
      }
      if (ps.value > band) {
        ++out.banded;
        band_m += ps.value;
        g += inv_dt * ps.d_dv + ps.d_dp;
      }
    }
    for (int i = 0; i < nc; ++i) {
      const auto& o = scene.cylinder(i);
      const S bound = std::sqrt(o.radius_m * o.radius_m + o.half_length_m * o.half_length_m);
      const S gap = (p_m - o.X_BO.p).norm() - bound - r_m - cfg.margin_m;
      if (!vo::in_neighbour_region(gap, r_m, cfg.nr_factor, S(0), speed_bound[mi], cfg.tau_s)) continue;
      auto ps = vo::sphere_cylinder(p_m, r_m + cfg.margin_m, v_m, o.X_BO, o.radius_m, o.half_length_m, cfg.tau_s);
      ps.value = solver_detail::unsafe_if_not_finite(ps.value);
      ++out.in_region;
      out.overlap = out.overlap || ps.overlap;
      if (ps.value > out.psi_max) out.psi_max = ps.value;
      if (ps.value > S(0)) {
        ++out.active;
        psi_m += ps.value;
      }
      if (ps.value > band) {
        ++out.banded;
        band_m += ps.value;
        g += inv_dt * ps.d_dv + ps.d_dp;
      }
    }
    out.dpsi_dp.col(m) = g;
    out.psi_sphere(m) = band_m;
    out.psi_sum += psi_m;
  }
}

/// True when a sphere of radius rr (margin included) moving from p0 by dp during [0, dt_s]
/// touches a static box or cylinder it did not touch at the start (through their VO with
/// tau = dt_s, i.e. the swept segment). With `deeper_than_start` (the evading test), a shape the
/// sphere already penetrates at the start counts too when the sphere gets deeper in it at any
/// time of the step (by more than tol): holding keeps a static penetration as it is.
template <typename S, class SceneT>
inline bool swept_contact_static(const Vec3<S>& p0, const Vec3<S>& dp, S rr, const SceneT& scene, S dt_s,
                                 bool deeper_than_start = false, S tol = S(0)) noexcept {
  const S travel = dp.norm();
  const Vec3<S> v = dp / dt_s;
  const Vec3<S> zero = Vec3<S>::Zero();
  for (int i = 0; i < scene.box_count(); ++i) {
    const auto& o = scene.box(i);
    if ((p0 - o.X_BO.p).norm() - solver_detail::bounding_radius(o.half_extents_m) - rr > travel) continue;
    const auto swept = [&] { return vo::sphere_box(p0, rr, v, o.X_BO, o.half_extents_m, dt_s); };
    const auto start = vo::sphere_box(p0, rr, zero, o.X_BO, o.half_extents_m, dt_s);
    if (start.overlap) {
      if (deeper_than_start && solver_detail::deeper_in_static(start, swept(), tol)) return true;
      continue;
    }
    if (!(swept().value <= S(0))) return true;  // NaN: contact
  }
  for (int i = 0; i < scene.cylinder_count(); ++i) {
    const auto& o = scene.cylinder(i);
    const S bound = std::sqrt(o.radius_m * o.radius_m + o.half_length_m * o.half_length_m);
    if ((p0 - o.X_BO.p).norm() - bound - rr > travel) continue;
    const auto swept = [&] { return vo::sphere_cylinder(p0, rr, v, o.X_BO, o.radius_m, o.half_length_m, dt_s); };
    const auto start = vo::sphere_cylinder(p0, rr, zero, o.X_BO, o.radius_m, o.half_length_m, dt_s);
    if (start.overlap) {
      if (deeper_than_start && solver_detail::deeper_in_static(start, swept(), tol)) return true;
      continue;
    }
    if (!(swept().value <= S(0))) return true;
  }
  return false;
}

/// The smallest gap over a step of one robot sphere vs one moving obstacle sphere: relative
/// start offset d0, relative displacement w over the step (the closest point of the segment
/// d0 + s w, s in [0, 1]), contact distance R.
template <typename S>
inline S swept_min_gap(const Vec3<S>& d0, const Vec3<S>& w, S R) noexcept {
  const S ww = w.squaredNorm();
  S s = ww > S(0) ? -d0.dot(w) / ww : S(0);
  s = s < S(0) ? S(0) : (s > S(1) ? S(1) : s);
  return (d0 + s * w).norm() - R;
}

/// True when the step p_BS0 -> p_BS1 makes some contact worse than holding (p_BS1 = p_BS0)
/// would: against a sphere obstacle, a smallest gap over the step or a final gap that is
/// negative and below holding's; against a static box or cylinder, any contact the sphere did not
/// already have (holding never touches a static shape it does not touch), or a penetration it had
/// made deeper at any time of the step (holding keeps it as it is). The acceptance test
/// of an evading step: when every step collides, the arm must still move away rather than be
/// run into. Exact, no neighbour filter.
template <typename S, int M, class SceneT>
inline bool swept_contact_worse_than_hold(const Eigen::Matrix<S, 3, M>& p_BS0, const Eigen::Matrix<S, 3, M>& p_BS1,
                                          const std::array<double, static_cast<std::size_t>(M)>& radius_m,
                                          const SceneT& scene, S dt_s, S margin_m, int self_owner) noexcept {
  // Below this a difference of gaps is rounding, not motion (float resolves ~1e-7 m at 1 m).
  const S tol = std::numeric_limits<S>::epsilon() * S(64);
  for (int m = 0; m < M; ++m) {
    const S r_m = static_cast<S>(radius_m[static_cast<std::size_t>(m)]);
    const Vec3<S> p0 = p_BS0.col(m);
    const Vec3<S> dp = p_BS1.col(m) - p0;
    for (int i = 0; i < scene.sphere_count(); ++i) {
      const auto& o = scene.sphere(i);
      if (self_owner >= 0 && o.owner == self_owner) continue;
      const S R = r_m + o.radius_m + margin_m;
      const Vec3<S> d0 = p0 - o.p_B;
      const Vec3<S> w_hold = -o.v_B * dt_s;
      const S step_min = swept_min_gap<S>(d0, dp + w_hold, R);
      const S hold_min = swept_min_gap<S>(d0, w_hold, R);
      const S step_end = (d0 + dp + w_hold).norm() - R;
      const S hold_end = (d0 + w_hold).norm() - R;
      if (!(step_min > S(0)) && !(step_min >= hold_min - tol)) return true;  // NaN: worse
      if (!(step_end > S(0)) && !(step_end >= hold_end - tol)) return true;
    }
    if (swept_contact_static(p0, dp, r_m + margin_m, scene, dt_s, true, tol)) return true;
  }
  return false;
}

/// True when some robot sphere, moving linearly from p_BS0 to p_BS1 during [0, dt_s], touches an
/// obstacle it did not already touch at the start (sphere obstacles keep their velocity; static
/// shapes through their VO with tau = dt_s, i.e. the swept segment). With `end_too`, a sphere
/// pair already in contact at the start that is still in contact at the end also counts.
/// Exact, no neighbour filter.
template <typename S, int M, class SceneT>
inline bool swept_contact(const Eigen::Matrix<S, 3, M>& p_BS0, const Eigen::Matrix<S, 3, M>& p_BS1,
                          const std::array<double, static_cast<std::size_t>(M)>& radius_m, const SceneT& scene, S dt_s, S margin_m,
                          int self_owner, bool end_too = false) noexcept {
  for (int m = 0; m < M; ++m) {
    const S r_m = static_cast<S>(radius_m[static_cast<std::size_t>(m)]);
    const Vec3<S> p0 = p_BS0.col(m);
    const Vec3<S> dp = p_BS1.col(m) - p0;
    for (int i = 0; i < scene.sphere_count(); ++i) {
      const auto& o = scene.sphere(i);
      if (self_owner >= 0 && o.owner == self_owner) continue;
      const S R = r_m + o.radius_m + margin_m;
      const Vec3<S> d0 = p0 - o.p_B;
      const S d0n = d0.norm();
      const Vec3<S> w = dp - o.v_B * dt_s;  // relative displacement over the step
      if (d0n <= R) {  // already in contact at the start
        if (end_too && (d0 + w).norm() <= R) return true;
        continue;
      }
      if (d0n - R > w.norm()) continue;  // cannot reach within the step
      if (!(swept_min_gap<S>(d0, w, R) > S(0))) return true;  // NaN counts as contact
    }
    if (swept_contact_static(p0, dp, r_m + margin_m, scene, dt_s)) return true;
  }
  return false;
}

/// psi summed over the pairs with psi > 0 at q, and its gradient grad = sum_m J_m(q)^T
/// d psi / d p_m (errata, "Gradient"), with v_m = (p_m(q) - p_m(q0)) / cfg.dt_s (static when
/// dt_s = 0). Every pair is evaluated (no neighbour filter). For tests and tools; the solver
/// computes the same quantities in place. Real-time safe: yes.
template <class Chain, class Spheres, typename S, class SceneT>
inline ConstraintEval<S, Spheres::kSpheres> constraint_gradient(const Eigen::Matrix<S, Chain::kDof, 1>& q,
                                                                const Eigen::Matrix<S, Chain::kDof, 1>& q0,
                                                                const SceneT& scene, const ConstraintConfig<S>& cfg,
                                                                Eigen::Matrix<S, Chain::kDof, 1>& grad) noexcept {
  constexpr int M = Spheres::kSpheres;
  typename Chain::template Frames<S> f;
  Eigen::Matrix<S, 3, M> p0, p;
  Chain::link_frames(q0, f);
  Spheres::centres(f, p0);
  Chain::link_frames(q, f);
  Spheres::centres(f, p);
  std::array<S, static_cast<std::size_t>(M)> unbounded;
  unbounded.fill(std::numeric_limits<S>::infinity());
  ConstraintEval<S, M> ev;
  evaluate_constraints(p, p0, Spheres::kRadius, unbounded, scene, cfg, ev);
  std::array<Eigen::Matrix<S, 3, Chain::kDof>, static_cast<std::size_t>(M)> J;
  Spheres::jacobians(f, p, J);
  grad.setZero();
  for (int m = 0; m < M; ++m) grad.noalias() += J[static_cast<std::size_t>(m)].transpose() * ev.dpsi_dp.col(m);
  return ev;
}

}  // namespace cfik
