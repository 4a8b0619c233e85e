// The CFIK solver (the paper's Algorithms 1 and 2 as ../shared/paper/ERRATA.md defines them):
// one-shot IK with random restarts (solve) and one control step (track), collision-free
// against a scene of moving spheres and static boxes / cylinders, generic over any generated
// arm model (Chain) and sphere set (Spheres), float or double. docs/solver.md describes the
// algorithm, the parameters and every status. Everything is in the arm's base frame B.
// Real-time safe: yes for every member (fixed-size Eigen, workspace in the object, no heap,
// no exceptions, fixed iteration budgets). Not thread-safe: one Solver per thread.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "cfik/solver/base.hpp"
#include "cfik/solver/constraints.hpp"
#include "cfik/solver/params.hpp"
#include "cfik/status.hpp"

namespace cfik {

/// The previous track call of the same arm, as its caller saw it: what a warm start
/// (SolverParams::track_warm_start) continues. An explicit input, so that a call stays a pure
/// function of its arguments (replays, tests). Real-time safe: yes (plain data).
template <typename S, int N>
struct TrackPrevious {
  Eigen::Matrix<S, N, 1> q_now = Eigen::Matrix<S, N, 1>::Zero();  ///< that call's q_now (rad)
  Eigen::Matrix<S, N, 1> q_cmd = Eigen::Matrix<S, N, 1>::Zero();  ///< the command it returned (rad)
  Status status = Status::invalid_input;  ///< its status; hold or invalid_input: nothing to continue
};

template <class Chain, class Spheres, typename S = double>
class Solver : private solver_detail::SolverBase<Chain, Spheres, S> {
  using Base = solver_detail::SolverBase<Chain, Spheres, S>;

 public:
  static constexpr int kDof = Chain::kDof;
  static constexpr int kSpheres = Spheres::kSpheres;
  using JointVector = Eigen::Matrix<S, kDof, 1>;
  using Previous = TrackPrevious<S, kDof>;

  explicit Solver(const SolverParams<S>& params = SolverParams<S>{}) noexcept : Base(params) {}

  const SolverParams<S>& params() const noexcept { return p_; }
  /// Replaces the parameters (checked at the next call). Real-time safe: yes.
  void set_params(const SolverParams<S>& params) noexcept { p_ = params; }

  /// One-shot IK from q_seed to `target` (Algorithm 1; Algorithm 2 when the scene has
  /// obstacles): damped Newton iterations with the Table 1 wrap rule, random restarts (seeded,
  /// deterministic) when an attempt stalls. q_out is always inside the position limits:
  /// converged -> the solution; off_target -> the best collision-free configuration found;
  /// hold -> q_seed (nothing collision-free found); invalid_input -> q_seed made safe.
  template <class SceneT>
  SolveResult<S> solve(const Target<S>& target, const JointVector& q_seed, const SceneT& scene,
                       JointVector& q_out) noexcept {
    return solve_impl(target, q_seed, &scene, q_out);
  }
  SolveResult<S> solve(const Target<S>& target, const JointVector& q_seed, JointVector& q_out) noexcept {
    return solve_impl<solver_detail::NoScene>(target, q_seed, nullptr, q_out);
  }

  /// One control step of period dt_s from q_now toward `target` (Algorithm 2): at most
  /// track_iterations + track_fallback_iterations iterations (two passes) inside the box
  /// [q_min, q_max] and |q_cmd - q_now| <= vmax dt_s (clamped, never wrapped); near an obstacle
  /// each task step is at most track_task_fraction of vmax dt. The final command is checked
  /// against holding before it is returned; statuses: converged, off_target (collision-free,
  /// not there yet), evading (collision predicted even when holding; the step lowers the worst
  /// psi), hold (q_cmd = q_now), invalid_input (q_cmd = q_now made safe).
  template <class SceneT>
  SolveResult<S> track(const Target<S>& target, const JointVector& q_now, const SceneT& scene, S dt_s,
                       JointVector& q_cmd) noexcept {
    return track_impl(target, q_now, &scene, dt_s, nullptr, q_cmd);
  }
  SolveResult<S> track(const Target<S>& target, const JointVector& q_now, S dt_s, JointVector& q_cmd) noexcept {
    return track_impl<solver_detail::NoScene>(target, q_now, nullptr, dt_s, nullptr, q_cmd);
  }
  /// The same step, told what the previous call of this arm did (`previous`, normally the
  /// control loop's last call). With SolverParams::track_warm_start off, or when `previous`
  /// does not qualify (see warm_iterate), the result is exactly that of the call without it.
  template <class SceneT>
  SolveResult<S> track(const Target<S>& target, const JointVector& q_now, const SceneT& scene, S dt_s,
                       const Previous& previous, JointVector& q_cmd) noexcept {
    return track_impl(target, q_now, &scene, dt_s, &previous, q_cmd);
  }

 private:
  using typename Base::AvoidMode;
  using typename Base::Eval;
  using Base::better;
  using Base::candidate_safe;
  using Base::clamp_into_limits;
  using Base::config;
  using Base::fill;
  using Base::has_obstacles;
  using Base::inputs_valid;
  using Base::limit_track_step;
  using Base::lock_at_box;
  using Base::lock_saturated;
  using Base::mode;
  using Base::random_configuration;
  using Base::sphere_speed_bounds;
  using Base::worse_than_hold_at;
  using Base::velocity_box;
  using Base::best_q_;
  using Base::cand_;
  using Base::core_;
  using Base::dq_fixed_;
  using Base::hi_;
  using Base::lo_;
  using Base::locked_;
  using Base::p_;
  using Base::q_first_;
  using Base::q_max_;
  using Base::q_min_;
  using Base::rng_;
  using Base::step_cap_;
  using EvalState = typename Base::Core::EvalState;
  using Centres = typename Base::Core::Centres;

  // track's workspace: the evaluation at q_now, the centres of the best and of the first pass's
  // candidate (the safety checks read them), and the first pass's first Newton iterate with its
  // worst psi (the line search's far end when it is predicted to collide; psi_newton_ is -inf
  // when the pass made no Newton iterate).
  EvalState hold_state_{};
  JointVector q_warm_ = JointVector::Zero();
  Centres cand_centres_ = Centres::Zero();
  Centres first_centres_ = Centres::Zero();
  JointVector q_newton_ = JointVector::Zero();
  S psi_newton_ = -std::numeric_limits<S>::infinity();

  template <class SceneT>
  SolveResult<S> solve_impl(const Target<S>& target, const JointVector& q_seed, const SceneT* scene,
                            JointVector& q_out) noexcept {
    SolveResult<S> r;
    if (!inputs_valid(target, q_seed, scene)) {
      solver_detail::make_safe<S, kDof>(q_seed, Chain::kQMin, Chain::kQMax, q_out);
      r.status = Status::invalid_input;
      return r;
    }
    const bool obstacles = has_obstacles(scene);
    const SceneT* sc = obstacles ? scene : nullptr;
    const ConstraintConfig<S> cfg = config(p_.solve_dt_s);
    core_.set_target(target);
    core_.limit_task_step(nullptr, S(1));
    rng_.reseed(p_.seed);
    JointVector q = q_seed;
    clamp_into_limits(q);
    if (obstacles) {  // reference of the sphere velocities: the arm's current configuration
      Chain::link_frames(q, core_.frames());
      Spheres::centres(core_.frames(), core_.centres0());
    }
    const JointVector cap = JointVector::Constant(p_.max_step_rad);
    bool have_best = false;
    S best_V = std::numeric_limits<S>::infinity();
    Eval best_ev;
    const int window = p_.stall_window;
    std::array<S, solver_detail::kMaxStallWindow + 1> hist{};
    const S stall_ratio2 = p_.stall_ratio * p_.stall_ratio;
    for (int attempt = 0; attempt <= p_.max_restarts; ++attempt) {
      if (attempt > 0) {
        random_configuration(q);
        ++r.restarts;
      }
      for (int k = 0;; ++k) {
        const Eval ev = core_.evaluate(q, p_, sc, cfg, true);
        const bool clear = !(ev.psi_max > S(0));
        if (clear && ev.task_ok) {
          q_out = q;
          r.status = Status::converged;
          fill(r, ev);
          return r;
        }
        if (clear && ev.V < best_V) {
          best_V = ev.V;
          best_q_ = q;
          best_ev = ev;
          have_best = true;
        }
        if (k >= p_.max_iterations) break;
        // Stall: the error did not shrink enough over the last `window` iterations.
        hist[static_cast<std::size_t>(k % (window + 1))] = ev.V;
        if (k >= window && ev.V > stall_ratio2 * hist[static_cast<std::size_t>((k - window) % (window + 1))]) break;
        const bool avoid = obstacles && ev.banded > 0;
        if (!core_.compute_step(p_, ev, avoid, mode())) break;
        solver_detail::limit_step<S, kDof>(core_.dq(), cap);
        if (lock_saturated(q)) {
          if (!core_.compute_step(p_, ev, avoid, mode(), &locked_, &dq_fixed_)) break;
          solver_detail::limit_step<S, kDof>(core_.dq(), cap);
        }
        const JointVector& dq = core_.dq();
        q += dq;
        for (int i = 0; i < kDof; ++i) q[i] = solver_detail::wrap_table1(q[i], q_min_[i], q_max_[i]);
        ++r.iterations;
      }
    }
    if (have_best) {
      q_out = best_q_;
      r.status = Status::off_target;
      fill(r, best_ev);
    } else {
      q_out = q_seed;
      clamp_into_limits(q_out);
      r.status = Status::hold;
      Eval ev = core_.evaluate(q_out, p_, sc, cfg, true);
      fill(r, ev);
    }
    return r;
  }

  // The warm iterate q_now + beta (q_cmd' - q_now') clamped into the box [lo_, hi_] (in q_warm_),
  // or nullptr when there is none: the warm start is off, `prev` is absent, not finite or of a
  // status the policy excludes, the arm is not within half a step cap of q_cmd' on every joint
  // (the previous command was not carried out, so its motion says nothing about this step), or
  // the iterate does not move. Needs velocity_box first.
  const JointVector* warm_iterate(const Previous* prev, const JointVector& q0) noexcept {
    if (prev == nullptr || p_.track_warm_start == WarmStart::off) return nullptr;
    const Status st = prev->status;
    const bool missed = st == Status::off_target || st == Status::evading;
    const bool moved = missed || st == Status::converged;
    if (!(p_.track_warm_start == WarmStart::always ? moved : missed)) return nullptr;
    if (!solver_detail::all_finite(prev->q_now) || !solver_detail::all_finite(prev->q_cmd)) return nullptr;
    S shift = S(0);
    for (int i = 0; i < kDof; ++i) {
      if (!(std::abs(q0[i] - prev->q_cmd[i]) <= S(0.5) * step_cap_[i])) return nullptr;
      q_warm_[i] = solver_detail::clamp(q0[i] + p_.track_warm_beta * (prev->q_cmd[i] - prev->q_now[i]), lo_[i], hi_[i]);
      const S d = std::abs(q_warm_[i] - q0[i]);
      shift = d > shift ? d : shift;
    }
    return shift > std::numeric_limits<S>::epsilon() ? &q_warm_ : nullptr;
  }

  // One tracking pass of at most `budget` iterations from q_now inside [lo_, hi_]; the core
  // holds the evaluation at q_now (ev_now). With q_first, the first iteration goes there
  // instead of taking a Newton step (the warm start). Returns the best iterate in cand_ (its evaluation;
  // the core's centres are set back to its centres): the collision-free one (psi <= 0) with
  // the smallest task error, else the one with the smallest worst psi. Keeps the first Newton
  // iterate and its worst psi in q_newton_ / psi_newton_.
  template <class SceneT>
  Eval track_pass(const JointVector& q_now, const SceneT* sc, const ConstraintConfig<S>& cfg, AvoidMode m,
                  const Eval& ev_now, int budget, const JointVector* q_first, int& iterations) noexcept {
    JointVector q = q_now;
    Eval ev = ev_now;
    cand_ = q;
    cand_centres_ = core_.centres();
    Eval best = ev;
    bool best_is_last = true;
    psi_newton_ = -std::numeric_limits<S>::infinity();
    // Every iteration that does not break evaluates, so the first Newton iterate is iteration 0,
    // or 1 after the warm iterate.
    const int first_newton = q_first != nullptr ? 1 : 0;
    for (int it = 0; it < budget; ++it) {
      if (ev.task_ok && !(ev.psi_max > S(0))) break;
      if (it == 0 && q_first != nullptr) {
        q = *q_first;  // inside the box and away from q_now (warm_iterate)
      } else {
        const bool avoid = sc != nullptr && ev.banded > 0;
        if (!core_.compute_step(p_, ev, avoid, m)) break;
        limit_track_step();
        // Active set on the box: joints the step pushes out of [lo, hi] are held on that bound
        // and the others redo the step (one round).
        if (lock_at_box(q, avoid)) {
          if (!core_.compute_step(p_, ev, avoid, m, &locked_, &dq_fixed_)) break;
          limit_track_step();
        }
        const JointVector& dq = core_.dq();
        JointVector next = q + dq;
        S moved = S(0);
        for (int i = 0; i < kDof; ++i) {
          next[i] = solver_detail::clamp(next[i], lo_[i], hi_[i]);
          const S d = std::abs(next[i] - q[i]);
          moved = d > moved ? d : moved;
        }
        if (!(moved > std::numeric_limits<S>::epsilon())) break;
        q = next;
      }
      ++iterations;
      ev = core_.evaluate(q, p_, sc, cfg, false);
      if (it == first_newton) {
        q_newton_ = q;
        psi_newton_ = ev.psi_max;
      }
      if (better(ev, best)) {
        best = ev;
        cand_ = q;
        cand_centres_ = core_.centres();
        best_is_last = true;
      } else {
        best_is_last = false;
      }
    }
    if (!best_is_last) core_.centres() = cand_centres_;
    return best;
  }

  // The second pass when holding is clear (docs/solver.md, "The second pass"): a collision-free
  // part of a step from q_now. The first pass's iterates are thrown between the velocity
  // obstacle and a step that undoes the motion when the allowed speed is far below the task
  // step's (a wall the arm may approach only at gap / tau); along q_now + alpha dq, alpha in
  // [0, 1], psi starts <= 0 (holding is clear) and the boundary lies in between, so a bracketed
  // search finds a step that makes progress without needing a gradient of psi. dq is the step
  // to the first pass's first Newton iterate when that iterate is predicted to collide: its psi
  // is already known, so the bracket [0, 1] is closed without evaluating alpha = 1 again (with
  // the warm start that iterate is the warm motion plus a Newton step from there, which the
  // search then shortens). Otherwise dq is the task step at q_now, and alpha = 1 is tried first.
  // Regula falsi on the worst psi aims at kLineSearchAim psi_clearance, kept inside the bracket
  // by kLineSearchInner of its width (bisection when a psi is not finite). psi rises steeply
  // and then levels off along alpha (it is a distance to the cone's boundary in velocity
  // space), so plain regula falsi keeps landing beyond the boundary: when the same end is kept
  // twice in a row, its distance to the aim is halved (the Illinois rule). The pass stops when the
  // whole step is clear, the task is met, a clear iterate has psi >= -psi_clearance (any clear
  // iterate is acceptable, as a first-pass iterate is: the rows aim at -psi_clearance but the
  // final check asks psi <= 0), or the bracket is narrower than kLineSearchBracket: a blocked
  // step usually costs a few iterations, not the budget. Returns the best iterate in cand_ as
  // track_pass does (better(): collision-free first, then the smallest V, which is normally the
  // largest clear alpha; q_now itself when nothing beats holding, as a pass that finds nothing).
  static constexpr double kLineSearchAim = -0.5;
  static constexpr double kLineSearchInner = 0.05;
  static constexpr double kLineSearchBracket = 1e-3;
  template <class SceneT>
  Eval track_line_search(const JointVector& q0, const SceneT* sc, const ConstraintConfig<S>& cfg,
                         const Eval& ev_hold, int budget, int& iterations) noexcept {
    cand_ = q0;
    cand_centres_ = core_.centres();
    Eval best = ev_hold;
    if (budget <= 0) return best;
    const S clearance_mps = p_.psi_clearance;
    const S aim_mps = S(kLineSearchAim) * clearance_mps;
    S a = S(0), psi_a = ev_hold.psi_max, b = S(1), psi_b = S(0);
    bool have_b = false;
    S alpha = S(1);
    JointVector d;
    if (psi_newton_ > S(0) && std::isfinite(psi_newton_)) {
      d = q_newton_ - q0;  // both in the box, so is every point between
      psi_b = psi_newton_;
      have_b = true;
      alpha = next_alpha(a, psi_a, b, psi_b, aim_mps);
    } else {
      if (!core_.compute_step(p_, ev_hold, false, AvoidMode::nullspace)) return best;
      limit_track_step();
      d = core_.dq();
      for (int i = 0; i < kDof; ++i) d[i] = solver_detail::clamp(q0[i] + d[i], lo_[i], hi_[i]) - q0[i];
    }
    if (!(d.cwiseAbs().maxCoeff() > std::numeric_limits<S>::epsilon())) return best;
    int kept = 0;  // the end kept by the last iterate: -1 a (it moved b), +1 b (it moved a)
    for (int it = 0; it < budget; ++it) {
      JointVector q;
      for (int i = 0; i < kDof; ++i) q[i] = solver_detail::clamp(q0[i] + alpha * d[i], lo_[i], hi_[i]);
      ++iterations;
      const Eval ev = core_.evaluate(q, p_, sc, cfg, false);
      if (!(ev.psi_max > S(0))) {
        if (better(ev, best)) {
          best = ev;
          cand_ = q;
          cand_centres_ = core_.centres();
        }
        a = alpha, psi_a = ev.psi_max;
        if (!have_b || ev.task_ok || psi_a >= -clearance_mps) break;
        if (kept == 1) psi_b = aim_mps + S(0.5) * (psi_b - aim_mps);
        kept = 1;
      } else {
        b = alpha, psi_b = ev.psi_max, have_b = true;
        if (kept == -1) psi_a = aim_mps + S(0.5) * (psi_a - aim_mps);
        kept = -1;
      }
      if (!(b - a > S(kLineSearchBracket))) break;
      alpha = next_alpha(a, psi_a, b, psi_b, aim_mps);
    }
    core_.centres() = cand_centres_;
    return best;
  }

  // The regula falsi point of [a, b] for psi = aim_mps, kept kLineSearchInner of the width inside
  // the bracket; the midpoint when a psi is not finite or psi does not rise from a to b.
  static S next_alpha(S a, S psi_a, S b, S psi_b, S aim_mps) noexcept {
    const S w = b - a;
    S next = a + S(0.5) * w;
    if (std::isfinite(psi_a) && std::isfinite(psi_b) && psi_b > psi_a) next = a + w * ((aim_mps - psi_a) / (psi_b - psi_a));
    const S lo_a = a + S(kLineSearchInner) * w, hi_a = b - S(kLineSearchInner) * w;
    return next < lo_a ? lo_a : (next > hi_a ? hi_a : next);
  }

  template <class SceneT>
  SolveResult<S> track_impl(const Target<S>& target, const JointVector& q_now, const SceneT* scene, S dt_s,
                            const Previous* prev, JointVector& q_cmd) noexcept {
    SolveResult<S> r;
    if (!inputs_valid(target, q_now, scene) || !std::isfinite(dt_s) || !(dt_s >= static_cast<S>(solver_detail::kMinDt_s))) {
      solver_detail::make_safe<S, kDof>(q_now, Chain::kQMin, Chain::kQMax, q_cmd);
      r.status = Status::invalid_input;
      return r;
    }
    const bool obstacles = has_obstacles(scene);
    const SceneT* sc = obstacles ? scene : nullptr;
    const ConstraintConfig<S> cfg = config(dt_s);
    core_.set_target(target);
    core_.limit_task_step(&step_cap_, p_.track_task_fraction);
    JointVector q0 = q_now;
    clamp_into_limits(q0);
    velocity_box(q_now, dt_s);  // around q_now: the bound is on |q_cmd - q_now| (base.hpp)
    if (obstacles) {
      Chain::link_frames(q0, core_.frames());
      Spheres::centres(core_.frames(), core_.centres0());
      sphere_speed_bounds();
    }
    // Holding: v_m = 0 at q_now.
    const Eval ev_hold = core_.evaluate(q0, p_, sc, cfg, false);
    if (obstacles) core_.save(hold_state_);
    const JointVector* q_warm = warm_iterate(prev, q0);
    const Eval ev = track_pass(q0, sc, cfg, mode(), ev_hold, p_.track_iterations, q_warm, r.iterations);
    if constexpr (std::is_same_v<SceneT, solver_detail::NoScene>) {
      q_cmd = cand_;
      r.status = ev.task_ok ? Status::converged : Status::off_target;
      fill(r, ev);
      return r;
    } else {
      if (!obstacles) {
        q_cmd = cand_;
        r.status = ev.task_ok ? Status::converged : Status::off_target;
        fill(r, ev);
        return r;
      }
      Eval best = ev;
      bool safe = candidate_safe(ev, *scene, dt_s);
      const bool hold_clear = !(ev_hold.psi_max > S(0));
      // The null space could not clear the collision (unsafe), or clearing it there left no
      // progress on the task: a second pass, and keep the better command. While holding is
      // clear, a line search along a step from q_now (toward the first pass's first Newton
      // iterate, else the task step) finds a safe part of it; while
      // holding is predicted to collide, the arm must move away: avoidance first (errata,
      // fallback).
      const bool stalled = !best.task_ok && !(best.V < ev_hold.V);
      if ((!safe || stalled) && mode() == AvoidMode::nullspace && p_.track_fallback_iterations > 0) {
        q_first_ = cand_;
        first_centres_ = core_.centres();
        core_.restore(hold_state_);
        const Eval ev2 = hold_clear
            ? track_line_search(q0, sc, cfg, ev_hold, p_.track_fallback_iterations, r.iterations)
            : track_pass(q0, sc, cfg, AvoidMode::priority, ev_hold, p_.track_fallback_iterations, nullptr, r.iterations);
        const bool safe2 = candidate_safe(ev2, *scene, dt_s);
        if ((safe2 && (!safe || ev2.V < best.V)) || (!safe && !safe2 && ev2.psi_max < best.psi_max)) {
          best = ev2;
          safe = safe2;
        } else {
          cand_ = q_first_;
          core_.centres() = first_centres_;
        }
      }
      if (safe) {
        q_cmd = cand_;
        r.status = best.task_ok ? Status::converged : Status::off_target;
        fill(r, best);
        return r;
      }
      // Holding is predicted to collide: a step that lowers the worst psi and makes no contact
      // worse than holding would (the arm may still be touched, but less) beats standing still.
      if (!hold_clear && best.psi_max < ev_hold.psi_max && !worse_than_hold_at(cand_, *scene, dt_s)) {
        q_cmd = cand_;
        r.status = Status::evading;
        fill(r, best);
        return r;
      }
      q_cmd = q0;
      r.status = Status::hold;
      fill(r, ev_hold);
      return r;
    }
  }
};

}  // namespace cfik
