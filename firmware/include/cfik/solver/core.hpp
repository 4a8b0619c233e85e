// One CFIK iteration, shared by solve and track: evaluate the tasks and constraints at q (one
// link_frames call), then compute the step (damped least squares, prioritised point tasks,
// avoidance projected into the task null space or, as a fallback, above the task).
// Internal to Solver; the workspace lives here so that nothing is allocated. Real-time safe: yes.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "cfik/solver/constraints.hpp"
#include "cfik/solver/dls.hpp"
#include "cfik/solver/params.hpp"
#include "cfik/solver/task.hpp"
#include "cfik/solver/validate.hpp"

namespace cfik::solver_detail {

/// How the avoidance step enters the update (errata, "Update").
enum class AvoidMode : std::uint8_t {
  nullspace,  ///< q + J^+ e + (avoidance inside the null space of the end-effector task)
  priority,   ///< avoidance first, the end-effector task inside its null space
};

/// Task and constraint state at one configuration.
template <typename S>
struct Eval {
  S pos_inf = S(0);   ///< max |position error component| (m)
  S pos_norm = S(0);  ///< ||position error|| (m)
  S rot = S(0);       ///< rotation error angle (rad)
  S task_max = S(0);  ///< max |point task error| (m)
  S V = S(0);         ///< ||e||^2 + sum of point task errors^2
  bool task_ok = false;
  S psi_sum = S(0);
  S psi_max = -std::numeric_limits<S>::infinity();
  int active = 0;
  int in_region = 0;
  int banded = 0;  ///< pairs with psi > -band (kept as avoidance rows)
  bool overlap = false;
};

template <class Chain, class Spheres, typename S>
class Core {
 public:
  static constexpr int kDof = Chain::kDof;
  static constexpr int kM = Spheres::kSpheres;
  using JointVector = Eigen::Matrix<S, kDof, 1>;
  using JointMatrix = Eigen::Matrix<S, kDof, kDof>;
  using Centres = Eigen::Matrix<S, 3, kM>;

  /// Fraction of |grad psi|^2 that must survive the null-space projection for the projected
  /// avoidance step to be used (otherwise the step falls back to AvoidMode::priority).
  static constexpr double kNullspaceRoom = 1e-2;
  /// At most this many avoidance rows (robot spheres with psi > 0) are solved jointly.
  static constexpr int kRows = 6;

  /// Prepares the per-call constants of a target (normalised point-task directions).
  void set_target(const Target<S>& t) noexcept {
    target_ = &t;
    n_tasks_ = t.n_tasks;
    for (int i = 0; i < n_tasks_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      dir_[k] = t.tasks[k].direction_B.normalized();
    }
  }

  /// Task errors (and, with a scene, the constraints) at q. Leaves frames_ at q.
  template <class SceneT>
  Eval<S> evaluate(const JointVector& q, const SolverParams<S>& p, const SceneT* scene,
                   const ConstraintConfig<S>& cfg, bool actual_speed) noexcept {
    Chain::link_frames(q, frames_);
    const bool pose = target_->mode == TaskMode::pose;
    pose_error(target_->X_BT, frames_.R_BE, frames_.p_BE, pose, e_);
    Eval<S> ev;
    ev.pos_inf = e_.template head<3>().cwiseAbs().maxCoeff();
    ev.pos_norm = e_.template head<3>().norm();
    ev.rot = pose ? e_.template tail<3>().norm() : S(0);
    ev.V = e_.squaredNorm();
    for (int i = 0; i < n_tasks_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      Vec3<S> p_BP;
      Chain::point(frames_, target_->tasks[k].point, p_BP);
      task_err_[k] = target_->tasks[k].target_m - dir_[k].dot(p_BP);
      const S a = std::abs(task_err_[k]);
      ev.task_max = a > ev.task_max ? a : ev.task_max;
      ev.V += task_err_[k] * task_err_[k];
    }
    if (p.eps_pose_norm > S(0)) {
      ev.task_ok = std::sqrt(ev.pos_norm * ev.pos_norm + ev.rot * ev.rot) <= p.eps_pose_norm &&
                   ev.task_max <= p.eps_pose_norm;
    } else {
      ev.task_ok = ev.pos_inf <= p.eps_pos_m && ev.rot <= p.eps_rot_rad && ev.task_max <= p.eps_pos_m;
    }
    if constexpr (!std::is_same_v<SceneT, NoScene>) {
      if (scene != nullptr) {
        Spheres::centres(frames_, centres_);
        if (actual_speed) {
          const S inv_dt = cfg.dt_s > S(0) ? S(1) / cfg.dt_s : S(0);
          for (int m = 0; m < kM; ++m) {
            speed_[static_cast<std::size_t>(m)] = (centres_.col(m) - centres0_.col(m)).norm() * inv_dt;
          }
        }
        evaluate_constraints(centres_, centres0_, Spheres::kRadius, speed_, *scene, cfg, ce_);
        ev.psi_sum = ce_.psi_sum;
        ev.psi_max = ce_.psi_max;
        ev.active = ce_.active;
        ev.in_region = ce_.in_region;
        ev.banded = ce_.banded;
        ev.overlap = ce_.overlap;
      }
    } else {
      (void)cfg;
      (void)actual_speed;
    }
    return ev;
  }

  using Mask = std::array<bool, static_cast<std::size_t>(kDof)>;

  /// What evaluate() leaves for compute_step and the safety checks. track saves it once at
  /// q_now, so that its second pass starts there without evaluating every pair again (the
  /// constraint evaluation is most of an iteration's cost).
  struct EvalState {
    typename Chain::template Frames<S> frames{};
    Eigen::Matrix<S, 6, 1> e = Eigen::Matrix<S, 6, 1>::Zero();
    std::array<S, kMaxPointTasks> task_err{};
    Centres centres = Centres::Zero();
    ConstraintEval<S, kM> ce{};
  };
  void save(EvalState& st) const noexcept {
    st.frames = frames_;
    st.e = e_;
    st.task_err = task_err_;
    st.centres = centres_;
    st.ce = ce_;
  }
  void restore(const EvalState& st) noexcept {
    frames_ = st.frames;
    e_ = st.e;
    task_err_ = st.task_err;
    centres_ = st.centres;
    ce_ = st.ce;
  }

  /// track: every later compute_step scales its end-effector task step to |dq_j| <= fraction *
  /// cap_j before the avoidance rows are stacked on it (cap: vmax dt, owned by the caller and
  /// alive while it is set). nullptr (solve): the task step is not limited here.
  void limit_task_step(const JointVector* cap, S fraction) noexcept {
    task_cap_ = cap;
    task_fraction_ = fraction;
  }

  /// The step from the configuration of the last evaluate() into dq(). `avoid`: build the
  /// avoidance rows (some pair has psi > -band). `locked` / `dq_fixed` (optional): joints held at
  /// a bound, moved by exactly dq_fixed; the other joints take over every task (an active set on
  /// the position limits or the velocity box). Returns false when no finite step exists.
  bool compute_step(const SolverParams<S>& p, const Eval<S>& ev, bool avoid, AvoidMode mode,
                    const Mask* locked = nullptr, const JointVector* dq_fixed = nullptr) noexcept {
    split_ = false;
    Chain::jacobian(frames_, J_);
    const S lambda2 = p.damping * p.damping + p.damping_error_gain * ev.V;
    const bool pose = target_->mode == TaskMode::pose;
    if (avoid) avoid = build_avoidance_rows(p);
    fixed_.setZero();
    any_locked_ = false;
    if (locked != nullptr && dq_fixed != nullptr) {
      fixed_ = *dq_fixed;
      mask_ = *locked;
      for (int j = 0; j < kDof; ++j) any_locked_ = any_locked_ || mask_[static_cast<std::size_t>(j)];
    }
    // Residuals of the locked joints' motion, then their columns removed.
    r_e_ = e_;
    r_e_.noalias() -= J_ * fixed_;
    Jw_ = J_;
    if (avoid) {
      r_b_ = b_;
      r_b_.noalias() -= A_ * fixed_;
      Aw_ = A_;
    }
    if (any_locked_) {
      for (int j = 0; j < kDof; ++j) {
        if (!mask_[static_cast<std::size_t>(j)]) continue;
        Jw_.col(j).setZero();
        if (avoid) Aw_.col(j).setZero();
      }
    }
    bool need_null = avoid || n_tasks_ > 0;
    bool ok;
    bool have_task_step = false;
    if (task_cap_ != nullptr && ev.banded > 0) {
      // Short task steps (track) near an obstacle: the step is linear in the residual, so
      // scaling both keeps the later stacking consistent, and the rows below see the step that
      // will be taken. Away from obstacles the full step (and the box) lets the arm use its
      // whole speed.
      if (!task_step(pose, lambda2, true)) return false;
      have_task_step = true;
      const S scale = step_scale<S, kDof>(dq_, *task_cap_, task_fraction_);
      if (scale < S(1)) {
        dq_ *= scale;
        r_e_ *= scale;
      }
    }
    if (avoid) {
      // The rows are inequalities (d psi_m <= b_m): those the plain task step already meets are
      // dropped (an active set), so that avoidance only acts where the task would violate it.
      if (!have_task_step && !task_step(pose, lambda2, true)) return false;
      have_task_step = true;
      int kept = 0;
      for (int k = 0; k < kRows; ++k) {
        if (Aw_.row(k).squaredNorm() == S(0)) continue;
        if (Aw_.row(k).dot(dq_) <= r_b_(k)) {
          Aw_.row(k).setZero();
          r_b_(k) = S(0);
        } else {
          ++kept;
        }
      }
      avoid = kept > 0;
      need_null = avoid || n_tasks_ > 0;
    }
    if (!avoid || mode == AvoidMode::nullspace) {
      ok = have_task_step || task_step(pose, lambda2, need_null);
      if (ok && avoid) {
        mask_null();
        // Room check: how much of the avoidance rows survives the task's null space.
        const Eigen::Matrix<S, kRows, kDof> AN = Aw_ * N_;
        if (AN.squaredNorm() < static_cast<S>(kNullspaceRoom) * Aw_.squaredNorm()) {
          ok = priority_step(pose, lambda2, p);
        } else {
          const Eigen::Matrix<S, kRows, 1> r = r_b_ - Aw_ * dq_;
          JointVector dq_a;
          JointMatrix P;
          ok = dls<S, kRows, kDof>(AN, r, avoid_lambda2(p), dq_a, &P);
          if (ok) {
            dq_ += dq_a;
            N_ = N_ * P;
          }
        }
      }
    } else {
      ok = priority_step(pose, lambda2, p);
    }
    if (!ok) return false;
    if (n_tasks_ > 0) {
      mask_null();
      stack_point_tasks(lambda2);
    }
    dq_ += fixed_;
    if (split_) dq_avoid_ += fixed_;
    return finite_step();
  }

  /// After an avoidance-first step: the avoidance part of dq() (the rest is the task's).
  bool split() const noexcept { return split_; }
  const JointVector& dq_avoid() const noexcept { return dq_avoid_; }
  const JointVector& dq() const noexcept { return dq_; }
  JointVector& dq() noexcept { return dq_; }
  const Centres& centres() const noexcept { return centres_; }
  Centres& centres0() noexcept { return centres0_; }
  /// The centres the safety checks read (set back to a saved candidate's without evaluating).
  Centres& centres() noexcept { return centres_; }
  std::array<S, static_cast<std::size_t>(kM)>& speed_bound() noexcept { return speed_; }
  typename Chain::template Frames<S>& frames() noexcept { return frames_; }

 private:
  bool finite_step() const noexcept { return all_finite(dq_); }

  // The locked joints take no part in the null-space motions.
  void mask_null() noexcept {
    if (!any_locked_) return;
    for (int j = 0; j < kDof; ++j) {
      if (!mask_[static_cast<std::size_t>(j)]) continue;
      N_.row(j).setZero();
      N_.col(j).setZero();
    }
  }

  bool task_step(bool pose, S lambda2, bool need_null) noexcept {
    if (pose) return dls<S, 6, kDof>(Jw_, r_e_, lambda2, dq_, need_null ? &N_ : nullptr);
    const Eigen::Matrix<S, 3, kDof> Jp = Jw_.template topRows<3>();
    const Eigen::Matrix<S, 3, 1> ep = r_e_.template head<3>();
    return dls<S, 3, kDof>(Jp, ep, lambda2, dq_, need_null ? &N_ : nullptr);
  }

  // The avoidance rows: one per robot sphere with a pair above -band (up to kRows; further
  // spheres are summed into the last row), a_m = J_m^T d psi_m / d p_m, asking for the
  // linearised change b_m = -min(gamma |a_m|^2, psi_m + psi_clearance): the paper's step
  // -gamma grad psi, but never past the first-order clearing point. Returns false when no row
  // can move anything.
  bool build_avoidance_rows(const SolverParams<S>& p) noexcept {
    Spheres::jacobians(frames_, centres_, Jm_);
    A_.setZero();
    b_.setZero();
    int k = 0;
    for (int m = 0; m < kM; ++m) {
      if (ce_.dpsi_dp.col(m).squaredNorm() == S(0)) continue;  // no pair above -band
      const S psi_m = ce_.psi_sphere(m);
      const JointVector a = Jm_[static_cast<std::size_t>(m)].transpose() * ce_.dpsi_dp.col(m);
      const S aa = a.squaredNorm();
      if (!(aa > S(0)) || !std::isfinite(aa)) continue;  // a sphere no joint moves
      // want < 0 for a pair just outside (in the band): it may then drift back to -clearance.
      const S want = psi_m + p.psi_clearance;
      const S b = -(p.gamma * aa < want ? p.gamma * aa : want);
      const int row = k < kRows ? k : kRows - 1;
      A_.row(row) += a.transpose();
      b_(row) += b;
      if (k < kRows) ++k;
    }
    return k > 0;
  }

  // Damping of the avoidance rows: small against their scale (1/dt makes them large).
  static S avoid_lambda2(const SolverParams<S>& p) noexcept { return p.damping * p.damping; }

  // Avoidance first: the damped minimum-norm step that meets the avoidance rows, then the
  // end-effector task in their null space (the point tasks follow in compute_step).
  bool priority_step(bool pose, S lambda2, const SolverParams<S>& p) noexcept {
    JointVector dq_a;
    JointMatrix Na;
    if (!dls<S, kRows, kDof>(Aw_, r_b_, avoid_lambda2(p), dq_a, &Na)) return false;
    if (any_locked_) {
      for (int j = 0; j < kDof; ++j) {
        if (!mask_[static_cast<std::size_t>(j)]) continue;
        Na.row(j).setZero();
        Na.col(j).setZero();
      }
    }
    JointVector dq_t;
    JointMatrix P;
    bool ok;
    if (pose) {
      const Eigen::Matrix<S, 6, kDof> JN = Jw_ * Na;
      const Eigen::Matrix<S, 6, 1> r = r_e_ - Jw_ * dq_a;
      ok = dls<S, 6, kDof>(JN, r, lambda2, dq_t, &P);
    } else {
      const Eigen::Matrix<S, 3, kDof> JN = Jw_.template topRows<3>() * Na;
      const Eigen::Matrix<S, 3, 1> r = r_e_.template head<3>() - Jw_.template topRows<3>() * dq_a;
      ok = dls<S, 3, kDof>(JN, r, lambda2, dq_t, &P);
    }
    if (!ok) return false;
    dq_avoid_ = dq_a;
    dq_ = dq_a + Na * dq_t;
    N_.noalias() = Na * P;
    split_ = true;
    return true;
  }

  // Point tasks in order, each in the null space left by everything above it. Their residual
  // counts the whole step (locked joints included); their direction only the free joints.
  void stack_point_tasks(S lambda2) noexcept {
    for (int i = 0; i < n_tasks_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const int pt = target_->tasks[k].point;
      Vec3<S> p_BP;
      Chain::point(frames_, pt, p_BP);
      Chain::point_jacobian(frames_, Chain::point_link(pt), p_BP, Jp_);
      const JointVector a = Jp_.transpose() * dir_[k];
      const S residual = task_err_[k] - a.dot(dq_ + fixed_);
      const JointVector u = N_ * a;
      const S au = a.dot(u);
      if (!(au > S(0))) continue;  // no room left: skip
      const S denom = au + lambda2;
      const JointVector w = N_.transpose() * a;
      dq_ += u * (residual / denom);
      N_.noalias() -= (u / denom) * w.transpose();
    }
  }

  const JointVector* task_cap_ = nullptr;
  S task_fraction_ = S(1);
  const Target<S>* target_ = nullptr;
  int n_tasks_ = 0;
  std::array<Vec3<S>, kMaxPointTasks> dir_{};
  std::array<S, kMaxPointTasks> task_err_{};
  typename Chain::template Frames<S> frames_{};
  Eigen::Matrix<S, 6, kDof> J_ = Eigen::Matrix<S, 6, kDof>::Zero();
  Eigen::Matrix<S, 3, kDof> Jp_ = Eigen::Matrix<S, 3, kDof>::Zero();
  Eigen::Matrix<S, 6, 1> e_ = Eigen::Matrix<S, 6, 1>::Zero();
  JointVector dq_ = JointVector::Zero();
  JointVector fixed_ = JointVector::Zero();
  Mask mask_{};
  bool any_locked_ = false;
  Eigen::Matrix<S, 6, kDof> Jw_ = Eigen::Matrix<S, 6, kDof>::Zero();
  Eigen::Matrix<S, 6, 1> r_e_ = Eigen::Matrix<S, 6, 1>::Zero();
  Eigen::Matrix<S, kRows, kDof> Aw_ = Eigen::Matrix<S, kRows, kDof>::Zero();
  Eigen::Matrix<S, kRows, 1> r_b_ = Eigen::Matrix<S, kRows, 1>::Zero();
  JointVector dq_avoid_ = JointVector::Zero();
  bool split_ = false;
  Eigen::Matrix<S, kRows, kDof> A_ = Eigen::Matrix<S, kRows, kDof>::Zero();
  Eigen::Matrix<S, kRows, 1> b_ = Eigen::Matrix<S, kRows, 1>::Zero();
  JointMatrix N_ = JointMatrix::Identity();
  Centres centres_ = Centres::Zero();
  Centres centres0_ = Centres::Zero();
  std::array<Eigen::Matrix<S, 3, kDof>, static_cast<std::size_t>(kM)> Jm_{};
  std::array<S, static_cast<std::size_t>(kM)> speed_{};
  ConstraintEval<S, kM> ce_{};
};

}  // namespace cfik::solver_detail
