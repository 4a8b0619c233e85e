// Input checks of the CFIK solver (Status::invalid_input). Real-time safe: yes.
#pragma once

#include <cmath>

#include "cfik/scene.hpp"
#include "cfik/solver/params.hpp"
#include "cfik/solver/task.hpp"

namespace cfik::solver_detail {

inline constexpr double kRotationTolerance = 1e-6;  // |R^T R - I| entries
inline constexpr int kMaxStallWindow = 32;
// Upper ends of the iteration budgets: far beyond any use (the defaults are 100 x 61 and 8 + 8),
// and small enough that the counts (SolveResult::iterations, an int) and the attempt loop
// cannot overflow: 10^4 x (1 + 10^4) and 2 x 10^4 stay far below 2^31.
inline constexpr int kMaxIterationsLimit = 10000;
inline constexpr int kMaxRestartsLimit = 10000;
inline constexpr int kMaxTrackIterationsLimit = 10000;
// The shortest dt of a step (s): 1 / dt turns motion into velocities, and a smaller one
// overflows them (then psi is NaN, which must never read as clear).
inline constexpr double kMinDt_s = 1e-6;

template <typename S>
inline bool finite(S v) noexcept {
  return std::isfinite(v);
}

template <typename S>
inline bool params_valid(const SolverParams<S>& p) noexcept {
  const bool eps_ok = p.eps_pose_norm > S(0) || (p.eps_pos_m > S(0) && p.eps_rot_rad > S(0));
  return finite(p.tau_s) && p.tau_s > S(0) && finite(p.gamma) && p.gamma >= S(0) && eps_ok &&
         finite(p.eps_pos_m) && finite(p.eps_rot_rad) && finite(p.eps_pose_norm) && finite(p.nr_factor) &&
         p.nr_factor >= S(0) && finite(p.margin_m) && p.margin_m >= S(0) && finite(p.damping) &&
         p.damping > S(0) && finite(p.damping_error_gain) && p.damping_error_gain >= S(0) &&
         finite(p.max_step_rad) && p.max_step_rad > S(0) && p.max_iterations >= 1 && p.max_restarts >= 0 &&
         p.max_iterations <= kMaxIterationsLimit && p.max_restarts <= kMaxRestartsLimit &&
         p.stall_window >= 1 && p.stall_window <= kMaxStallWindow && finite(p.stall_ratio) &&
         p.stall_ratio > S(0) && p.track_iterations >= 1 && p.track_fallback_iterations >= 0 &&
         p.track_iterations <= kMaxTrackIterationsLimit && p.track_fallback_iterations <= kMaxTrackIterationsLimit &&
         finite(p.track_task_fraction) && p.track_task_fraction > S(0) && p.track_task_fraction <= S(1) &&
         (p.track_warm_start == WarmStart::off || p.track_warm_start == WarmStart::always ||
          p.track_warm_start == WarmStart::after_miss) &&
         finite(p.track_warm_beta) && p.track_warm_beta > S(0) && p.track_warm_beta <= S(1) &&
         finite(p.solve_dt_s) && (p.solve_dt_s == S(0) || p.solve_dt_s >= static_cast<S>(kMinDt_s)) &&
         p.tau_s <= S(1e4) && p.nr_factor <= S(1e3) && p.margin_m <= S(1e3) &&
         finite(p.psi_clearance) && p.psi_clearance >= S(0);
}

/// The target: finite and within the scene's position bound (1e4 m, scene.hpp), R orthonormal
/// (pose mode), point tasks with valid indices, non-zero directions and offsets within the same
/// bound. A target beyond the bound is a bad input, not a far one: no arm reaches 10 km, and at
/// 1e200 m the task error is so large that the step cannot move (an off_target that holds).
template <typename S>
inline bool target_valid(const Target<S>& t, int n_points) noexcept {
  using scene_detail::bounded;
  using scene_detail::kMaxPosition_m;
  if (!bounded(t.X_BT.p, kMaxPosition_m)) return false;
  if (t.mode == TaskMode::pose && !is_rotation(t.X_BT.R, static_cast<S>(kRotationTolerance))) return false;
  if (t.mode != TaskMode::pose && t.mode != TaskMode::position) return false;
  if (t.n_tasks < 0 || t.n_tasks > kMaxPointTasks) return false;
  for (int i = 0; i < t.n_tasks; ++i) {
    const auto& k = t.tasks[static_cast<std::size_t>(i)];
    if (k.point < 0 || k.point >= n_points) return false;
    // A direction's scale does not matter (it is normalised), but its norm must not overflow.
    if (!bounded(k.direction_B, kMaxPosition_m) || !finite(k.target_m)) return false;
    if (!(std::abs(k.target_m) <= static_cast<S>(kMaxPosition_m))) return false;
    if (!(k.direction_B.norm() > S(1e-6))) return false;
  }
  return true;
}

/// Every obstacle by Scene's own rules (scene.hpp, is_valid: finite and within the bounds
/// positions 1e4 m, sizes 1e3 m, speeds 1e3 m/s, radii and sizes > 0, poses rotations), checked
/// again for scenes that are not a cfik::Scene. A sphere's owner is not checked here.
template <typename S, class SceneT>
inline bool scene_valid(const SceneT& scene) noexcept {
  for (int i = 0; i < scene.sphere_count(); ++i) {
    if (!scene_detail::sphere_geometry_ok<S>(scene.sphere(i))) return false;
  }
  for (int i = 0; i < scene.box_count(); ++i) {
    if (!is_valid<S>(scene.box(i))) return false;
  }
  for (int i = 0; i < scene.cylinder_count(); ++i) {
    if (!is_valid<S>(scene.cylinder(i))) return false;
  }
  return true;
}

/// A scene type with nothing in it (the obstacle-free overloads).
struct NoScene {
  static constexpr int sphere_count() noexcept { return 0; }
  static constexpr int box_count() noexcept { return 0; }
  static constexpr int cylinder_count() noexcept { return 0; }
};

}  // namespace cfik::solver_detail
