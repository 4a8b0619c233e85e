// Parameters, targets and results of the CFIK solver (docs/solver.md explains every field).
// Units: metres, radians, seconds; psi (the constraint factor) is in m/s. All geometry is in
// the arm's base frame B. Real-time safe: yes (plain data, no allocation).
#pragma once

#include <array>
#include <cstdint>

#include "cfik/status.hpp"
#include "cfik/types.hpp"

namespace cfik {

/// When track starts its null-space pass from the previous step's motion (TrackPrevious).
enum class WarmStart : std::uint8_t {
  off,         ///< never: every pass starts from q_now
  always,      ///< after every previous call that moved the arm (converged, off_target, evading)
  after_miss,  ///< only after a previous call that did not converge (off_target, evading)
};

/// Tuning of Solver. The first six fields carry the paper's defaults (Section 6.1).
template <typename S>
struct SolverParams {
  S tau_s = S(2);           ///< velocity-obstacle time window tau (s), > 0
  S gamma = S(0.5);         ///< avoidance gain: upper bound of the gradient step q -= gamma * grad psi
  S eps_pos_m = S(1e-6);    ///< converged when every axis of the position error is <= this (m)
  S eps_rot_rad = S(1e-6);  ///< ... and the rotation error angle is <= this (rad)
  S nr_factor = S(5);       ///< neighbour region NR_m = nr_factor * r_m (widened by speed, errata 6.1)
  S margin_m = S(0);        ///< extra clearance added to every sphere-sphere radius sum (m), >= 0
  /// If > 0, replaces eps_pos_m / eps_rot_rad: converged when ||[p_err; rot_err]||_2 <= this
  /// (the TRAC-IK protocol's criterion; metres and radians stacked).
  S eps_pose_norm = S(0);
  /// Damped least squares: lambda^2 = damping^2 + damping_error_gain * ||e||^2 (adaptive,
  /// Levenberg-Marquardt style: heavy far from the target and near singularities where the
  /// steps stall, vanishing near convergence for a fast final approach).
  S damping = S(1e-3);
  S damping_error_gain = S(0.05);
  S max_step_rad = S(0.6);  ///< solve: the largest joint change of one iteration (step limiting)
  int max_iterations = 100;  ///< solve: iterations per attempt (fixed budget)
  int max_restarts = 60;     ///< solve: random restarts after the seed attempt (fixed budget)
  /// solve: restart early when ||e|| has not dropped below stall_ratio times its value
  /// stall_window iterations earlier (and the error is not yet small).
  int stall_window = 6;
  S stall_ratio = S(0.5);
  /// track: iterations of the first pass, the null-space one (fixed budget, >= 1).
  int track_iterations = 8;
  /// track: iterations of the second pass, which runs only when the first cannot clear a
  /// predicted collision or makes no progress (fixed budget, >= 0; 0: no second pass): a line
  /// search along a step from q_now while holding is clear (toward the first pass's first
  /// Newton iterate when that one is predicted to collide, else the task step), else the
  /// avoidance-first pass. A call runs at most track_iterations + track_fallback_iterations
  /// iterations.
  int track_fallback_iterations = 8;
  /// track, near an obstacle (some pair within the avoidance band): each iteration's
  /// end-effector task step is scaled so that no joint moves more than this fraction of
  /// vmax dt before the avoidance rows are stacked on it, in (0, 1]. Short task steps keep the
  /// rows' linearisation of psi true, so an iteration near an obstacle lands collision-free
  /// instead of being thrown back (docs/solver.md, "Short task steps near obstacles").
  S track_task_fraction = S(0.25);
  /// track: when the caller passes the previous call (TrackPrevious; ControlLoop does), the
  /// null-space pass spends its first iteration on q_now + track_warm_beta (q_cmd' - q_now'),
  /// the previous step's motion, instead of a Newton step from q_now (docs/solver.md, "Warm
  /// start"). Holding stays the reference of every check, so it changes where the search
  /// starts, not what is safe. A call without the previous is not warm-started.
  WarmStart track_warm_start = WarmStart::always;
  /// The share of the previous step's motion, in (0, 1]. Below 1 the carried motion decays; at
  /// 1 it is momentum, which stalls the paper's Section 5.2 example at 8 + 8 iterations.
  S track_warm_beta = S(0.75);
  std::uint64_t seed = 1;    ///< seed of the restart generator (re-seeded at every solve call)
  /// solve: the dt that turns configuration changes into sphere velocities,
  /// v_m = (p_m(q) - p_m(q_seed)) / solve_dt_s. 0 (the default) means a static check: the
  /// returned configuration is held (v_m = 0) and must be clear of the moving obstacles over tau.
  S solve_dt_s = S(0);
  bool nullspace_avoidance = true;  ///< project the avoidance step into the task null space first
  /// psi target of the avoidance step: it aims at sum(psi) = -psi_clearance (m/s), so that a
  /// step ends strictly outside the velocity obstacle instead of creeping towards its boundary.
  S psi_clearance = S(0.01);
  /// Scene spheres whose owner equals this (>= 0) are ignored (the arm's own published spheres).
  int self_owner = -1;

  /// The same parameters in scalar type T: every real field converted, the counts, flags and
  /// the seed copied. Kept next to the fields so that a field added above is added here too.
  /// Real-time safe: yes.
  template <typename T>
  SolverParams<T> cast() const noexcept {
    SolverParams<T> t;
    t.tau_s = static_cast<T>(tau_s);
    t.gamma = static_cast<T>(gamma);
    t.eps_pos_m = static_cast<T>(eps_pos_m);
    t.eps_rot_rad = static_cast<T>(eps_rot_rad);
    t.nr_factor = static_cast<T>(nr_factor);
    t.margin_m = static_cast<T>(margin_m);
    t.eps_pose_norm = static_cast<T>(eps_pose_norm);
    t.damping = static_cast<T>(damping);
    t.damping_error_gain = static_cast<T>(damping_error_gain);
    t.max_step_rad = static_cast<T>(max_step_rad);
    t.max_iterations = max_iterations;
    t.max_restarts = max_restarts;
    t.stall_window = stall_window;
    t.stall_ratio = static_cast<T>(stall_ratio);
    t.track_iterations = track_iterations;
    t.track_fallback_iterations = track_fallback_iterations;
    t.track_task_fraction = static_cast<T>(track_task_fraction);
    t.track_warm_start = track_warm_start;
    t.track_warm_beta = static_cast<T>(track_warm_beta);
    t.seed = seed;
    t.solve_dt_s = static_cast<T>(solve_dt_s);
    t.nullspace_avoidance = nullspace_avoidance;
    t.psi_clearance = static_cast<T>(psi_clearance);
    t.self_owner = self_owner;
    return t;
  }
};

enum class TaskMode : std::uint8_t {
  pose,      ///< 6-D: position and orientation of E
  position,  ///< 3-D: position of E only (the rotation of X_BT is ignored, not even checked)
};

/// A scalar position task on a named point of the chain (Chain::point(i)):
/// direction_B . p_BP(q) = target_m. Lower priority than the end-effector task, in order.
template <typename S>
struct PointTask {
  int point = 0;                          ///< index into the model's points (e.g. points::k_wrist)
  Vec3<S> direction_B = Vec3<S>::UnitX();  ///< non-zero; normalised by the solver
  S target_m = S(0);
};

inline constexpr int kMaxPointTasks = 4;

template <typename S>
struct Target {
  Pose<S> X_BT;  ///< target pose of E in B (R orthonormal to 1e-6)
  TaskMode mode = TaskMode::pose;
  std::array<PointTask<S>, kMaxPointTasks> tasks{};
  int n_tasks = 0;  ///< 0..kMaxPointTasks
};

template <typename S>
struct SolveResult {
  Status status = Status::invalid_input;
  int iterations = 0;     ///< iterations used (all attempts)
  int restarts = 0;       ///< random restarts used (solve); 0 for track
  S pos_err_m = S(0);     ///< Euclidean norm of p_T - p_E at the returned configuration
  S rot_err_rad = S(0);   ///< angle of R_T R_E^T (0 in position mode)
  S max_psi = S(0);       ///< largest psi at the returned configuration; -inf when no pair counted
  int active_pairs = 0;   ///< pairs with psi > 0 at the returned configuration
  bool overlap = false;   ///< some robot sphere overlaps an obstacle at the returned configuration
  int pairs_in_region = 0;  ///< pairs inside the neighbour region at the returned configuration
  S task_err_m = S(0);    ///< largest |error| of the point tasks at the returned configuration
};

}  // namespace cfik
