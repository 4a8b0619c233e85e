// The state and the small helpers of Solver (solver.hpp): limits in the solver's scalar,
// validation, the velocity box of track, the joint-limit active sets, the safety checks of a
// tracking candidate. Internal. Real-time safe: yes.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "cfik/solver/core.hpp"
#include "cfik/solver/joint_limits.hpp"
#include "cfik/solver/params.hpp"
#include "cfik/solver/rng.hpp"
#include "cfik/solver/validate.hpp"

namespace cfik::solver_detail {

template <class Chain, class Spheres, typename S>
class SolverBase {
 protected:
  static constexpr int kDof = Chain::kDof;
  static constexpr int kSpheres = Spheres::kSpheres;
  using JointVector = Eigen::Matrix<S, kDof, 1>;
  using Core = solver_detail::Core<Chain, Spheres, S>;
  using Eval = solver_detail::Eval<S>;
  using AvoidMode = solver_detail::AvoidMode;

  explicit SolverBase(const SolverParams<S>& params) noexcept : p_(params) {
    for (int i = 0; i < kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      q_min_[i] = solver_detail::limit_in<S>(Chain::kQMin[k], true);
      q_max_[i] = solver_detail::limit_in<S>(Chain::kQMax[k], false);
      v_max_[i] = static_cast<S>(Chain::kVMax[k]);
    }
  }

  template <class SceneT>
  bool inputs_valid(const Target<S>& target, const JointVector& q, const SceneT* scene) const noexcept {
    if (!solver_detail::params_valid(p_)) return false;
    if (!solver_detail::target_valid(target, Chain::kPoints)) return false;
    if (!solver_detail::within_limits<S, kDof>(q, Chain::kQMin, Chain::kQMax))
      return false;
    if constexpr (!std::is_same_v<SceneT, solver_detail::NoScene>) {
      if (!solver_detail::scene_valid<S>(*scene)) return false;
    } else {
      (void)scene;
    }
    return true;
  }

  template <class SceneT>
  static bool has_obstacles(const SceneT* scene) noexcept {
    if constexpr (std::is_same_v<SceneT, solver_detail::NoScene>) {
      (void)scene;
      return false;
    } else {
      return scene->sphere_count() + scene->box_count() + scene->cylinder_count() > 0;
    }
  }

  ConstraintConfig<S> config(S dt) const noexcept {
    ConstraintConfig<S> c;
    c.tau_s = p_.tau_s;
    c.dt_s = dt;
    c.nr_factor = p_.nr_factor;
    c.margin_m = p_.margin_m;
    c.self_owner = p_.self_owner;
    c.band_mps = S(2) * p_.psi_clearance;
    return c;
  }

  static void fill(SolveResult<S>& r, const Eval& ev) noexcept {
    r.pos_err_m = ev.pos_norm;
    r.rot_err_rad = ev.rot;
    r.max_psi = ev.psi_max;
    r.active_pairs = ev.active;
    r.overlap = ev.overlap;
    r.pairs_in_region = ev.in_region;
    r.task_err_m = ev.task_max;
  }

  void clamp_into_limits(JointVector& q) const noexcept {
    for (int i = 0; i < kDof; ++i) q[i] = solver_detail::clamp(q[i], q_min_[i], q_max_[i]);
  }

  void random_configuration(JointVector& q) noexcept {
    for (int i = 0; i < kDof; ++i) {
      q[i] = static_cast<S>(rng_.uniform(static_cast<double>(q_min_[i]), static_cast<double>(q_max_[i])));
    }
  }

  // Joints that q + dq moves out of their range where the Table 1 wrap would clamp them: they
  // are locked on that limit (locked_, dq_fixed_). Returns true when any is.
  bool lock_saturated(const JointVector& q) noexcept {
    const JointVector& dq = core_.dq();
    bool any = false;
    for (int i = 0; i < kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const S next = q[i] + dq[i];
      const S w = solver_detail::wrap_table1(next, q_min_[i], q_max_[i]);
      const bool clamped = (next < q_min_[i] && w == q_min_[i]) || (next > q_max_[i] && w == q_max_[i]);
      locked_[k] = clamped;
      dq_fixed_[i] = clamped ? w - q[i] : S(0);
      any = any || clamped;
    }
    return any;
  }

  AvoidMode mode() const noexcept { return p_.nullspace_avoidance ? AvoidMode::nullspace : AvoidMode::priority; }

  // Scales the last step to the per-iteration cap vmax dt; an avoidance-first step keeps its
  // avoidance part and gives the task what is left.
  void limit_track_step() noexcept {
    JointVector& dq = core_.dq();
    if (core_.split()) {
      const JointVector task = dq - core_.dq_avoid();
      solver_detail::limit_split_step<S, kDof>(core_.dq_avoid(), task, step_cap_, dq);
    } else {
      solver_detail::limit_step<S, kDof>(dq, step_cap_);
    }
  }

  // Joints that q + dq moves out of their position range, or, while avoiding (the avoidance
  // part must not be clipped), out of the box [lo_, hi_] (position and velocity limits): locked
  // on the bound (locked_, dq_fixed_). Returns true when any is. Without avoidance the velocity
  // box only scales and clips the step (its direction then follows the task).
  bool lock_at_box(const JointVector& q, bool velocity_box) noexcept {
    const JointVector& dq = core_.dq();
    bool any = false;
    for (int i = 0; i < kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const S next = q[i] + dq[i];
      const bool out = velocity_box ? (next < lo_[i] || next > hi_[i]) : (next < q_min_[i] || next > q_max_[i]);
      locked_[k] = out;
      dq_fixed_[i] = out ? solver_detail::clamp(next, lo_[i], hi_[i]) - q[i] : S(0);
      any = any || out;
    }
    return any;
  }

  // Safety first: a collision-free iterate beats any other; among them the smaller task error
  // wins; among colliding ones the smaller worst psi.
  static bool better(const Eval& a, const Eval& b) noexcept {
    const bool ca = !(a.psi_max > S(0));
    const bool cb = !(b.psi_max > S(0));
    if (ca != cb) return ca;
    if (ca) return a.V < b.V;
    return a.psi_max < b.psi_max;
  }

  // [lo_, hi_] = [q_min, q_max] intersected with q0 -+ vmax dt, rounded inwards so that even in
  // float |q - q0| <= vmax dt holds exactly (checked in double). track passes q_now itself, not
  // q_now clamped into the limits: inputs_valid accepts a joint up to 1e-9 rad (float: two ulps)
  // outside its limit, and a box around the clamped value let the command move that much more
  // than vmax dt (Track.JointJustOutsideItsLimitMovesAtMostVmaxDt). The box is empty only if the
  // joint is outside its limit by more than vmax dt (a dt_s below 1e-9 rad / vmax): then it is
  // the clamped value, inside the limits.
  //
  // The bounds start from q0 -+ vmax dt computed in double and rounded to S, so they are within
  // half an ulp of the exact box and at most kBoxRoundingSteps nextafter steps (one suffices;
  // the double check itself rounds, hence a few) bring them inside. A fixed count, not "until
  // inside": starting from the S product instead, a float joint at q = vmax dt (iiwa A3 at 1
  // degree, 100 Hz) put lo at 0 and stepped ~8e8 subnormals up to the bound. Should the steps
  // not suffice, the bound is q0 itself (no motion that way), which is inside.
  static constexpr int kBoxRoundingSteps = 4;
  void velocity_box(const JointVector& q0, S dt_s) noexcept {
    const S inf = std::numeric_limits<S>::infinity();
    for (int i = 0; i < kDof; ++i) {
      const double vd = Chain::kVMax[static_cast<std::size_t>(i)] * static_cast<double>(dt_s);
      const double qd = static_cast<double>(q0[i]);
      S lo = static_cast<S>(qd - vd);
      S hi = static_cast<S>(qd + vd);
      for (int k = 0; k < kBoxRoundingSteps && qd - static_cast<double>(lo) > vd; ++k) lo = std::nextafter(lo, inf);
      for (int k = 0; k < kBoxRoundingSteps && static_cast<double>(hi) - qd > vd; ++k) hi = std::nextafter(hi, -inf);
      if (qd - static_cast<double>(lo) > vd || lo > q0[i]) lo = q0[i];
      if (static_cast<double>(hi) - qd > vd || hi < q0[i]) hi = q0[i];
      lo_[i] = lo > q_min_[i] ? lo : q_min_[i];
      hi_[i] = hi < q_max_[i] ? hi : q_max_[i];
      if (lo_[i] > hi_[i]) lo_[i] = hi_[i] = solver_detail::clamp(q0[i], q_min_[i], q_max_[i]);
      step_cap_[i] = v_max_[i] * dt_s;
    }
  }

  // The sphere speed bound of the neighbour region at q_now: sum over the joints moving sphere
  // m of (distance to the joint axis point) * vmax_j >= |J_m column j| vmax_j summed.
  void sphere_speed_bounds() noexcept {
    auto& f = core_.frames();
    auto& bound = core_.speed_bound();
    const auto& c0 = core_.centres0();
    for (int m = 0; m < kSpheres; ++m) {
      const int link = Spheres::kLink[static_cast<std::size_t>(m)];
      S b = S(0);
      for (int j = 0; j < link && j < kDof; ++j) {
        b += (c0.col(m) - f.p_BJ[static_cast<std::size_t>(j)]).norm() * v_max_[j];
      }
      bound[static_cast<std::size_t>(m)] = b;
    }
  }

  // The last evaluated candidate (ev, centres in the core) is collision-free: no psi > 0 and
  // no new contact while moving there during dt.
  template <class SceneT>
  bool candidate_safe(const Eval& ev, const SceneT& scene, S dt_s) noexcept {
    if (ev.psi_max > S(0)) return false;
    return !swept_contact(core_.centres0(), core_.centres(), Spheres::kRadius, scene, dt_s, p_.margin_m,
                          p_.self_owner, true);
  }

  // Whether the step q_now -> q makes some contact worse than holding would (the test of an
  // evading step; swept_contact_worse_than_hold). Contact here is real contact, without
  // margin_m: an evading step may use the margin of what it does not touch. Counting the margin
  // pinned an arm that sat inside the margin of a static sphere (Baxter's torso) while a person
  // walked into it: every way out moved a millimetre deeper into that margin.
  template <class SceneT>
  bool worse_than_hold_at(const JointVector& q, const SceneT& scene, S dt_s) noexcept {
    Chain::link_frames(q, core_.frames());
    Spheres::centres(core_.frames(), c1_);
    return swept_contact_worse_than_hold(core_.centres0(), c1_, Spheres::kRadius, scene, dt_s, S(0), p_.self_owner);
  }


  SolverParams<S> p_;
  Rng rng_{1};
  Core core_{};
  JointVector q_min_ = JointVector::Zero();
  JointVector q_max_ = JointVector::Zero();
  JointVector v_max_ = JointVector::Zero();
  JointVector lo_ = JointVector::Zero();
  JointVector hi_ = JointVector::Zero();
  JointVector step_cap_ = JointVector::Zero();
  JointVector cand_ = JointVector::Zero();
  JointVector q_first_ = JointVector::Zero();
  JointVector best_q_ = JointVector::Zero();
  JointVector dq_fixed_ = JointVector::Zero();
  std::array<bool, static_cast<std::size_t>(kDof)> locked_{};
  Eigen::Matrix<S, 3, kSpheres> c1_ = Eigen::Matrix<S, 3, kSpheres>::Zero();
};

}  // namespace cfik::solver_detail
