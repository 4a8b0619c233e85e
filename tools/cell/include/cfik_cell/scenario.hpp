// A scenario as plain data: the cell's arms, people, static obstacles, timing. Loaded from the
// YAML files in tools/scenarios/ (format: docs/scenario-format.md). All poses are in the cell's
// world frame W (for the paper's scenarios: Baxter's torso frame). Not real-time code.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cfik::cell {

struct PoseSpec {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< URDF roll-pitch-yaw, rad
  Eigen::Isometry3d isometry() const;
};

/// An end-effector waypoint: a pose in W, or a joint configuration whose FK gives the pose.
struct Waypoint {
  double t_s = 0.0;
  std::optional<PoseSpec> pose;
  std::vector<double> q;  ///< when not empty: the pose is FK(q) of this arm
};

struct ArmSpec {
  std::string name;
  std::string model;            ///< generated model name (baxter_right, baxter_left, iiwa7, iiwa14)
  std::string avoidance_set;    ///< sphere set the solver uses
  std::string clearance_set;    ///< sphere set the report measures clearance with (dense)
  bool cfik = true;             ///< false: plain closed-loop IK (Algorithm 1), as in the paper
  PoseSpec base;                ///< pose of the model's base frame B in W
  std::vector<double> start_q;  ///< rad
  std::vector<Waypoint> path;
  double lag_s = 0.0;           ///< loopback first-order lag of the simulated joints
  double max_ee_error_m = 0.05; ///< test bound on the tracking error while not avoiding
  /// Resolution of the measured joint positions (rad per joint; empty = exact, as on the
  /// loopback bus). A quantised bus (encoder counts) sets one count: the limit check then allows
  /// one count of reading error. Not read from scenario files: the bus sets it (cfik_can_run).
  std::vector<double> position_resolution_rad;
};

struct HumanWaypoint {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
};

struct HumanSpec {
  std::string name;
  std::string avoidance_set = "coarse";
  std::string clearance_set = "detailed";
  double floor_z_m = -0.93;  ///< the floor in W (Baxter: 0.93 m below the torso frame)
  double scale = 1.0;        ///< stature / 1.75 m
  std::vector<HumanWaypoint> path;
};

struct BoxSpec {
  std::string name;
  PoseSpec pose;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

struct CylinderSpec {
  std::string name;
  PoseSpec pose;
  double radius_m = 0.0, half_length_m = 0.0;
};

/// A rigid sphere body (Baxter's torso and head) fixed in W.
struct BodySpec {
  std::string name;
  std::string model;   ///< generated body model (baxter_body)
  std::string set;     ///< its sphere set
  PoseSpec pose;       ///< pose of the body frame in W
  /// The report's clearance ignores the arm's clearance-set spheres on links <= this number
  /// against this body (the arm's own mount: its shoulder spheres touch the torso by
  /// construction). -1 = ignore none. The solver sees the whole body; pick an avoidance set
  /// that does not touch it by construction (Baxter: arm_gripper).
  int ignore_arm_links_upto = -1;
  /// The arms ignore_arm_links_upto applies to (the ones mounted on this body); empty: every arm.
  std::vector<std::string> ignore_arms;
};

/// A closed interval [lo, hi] that cfik_sweep draws uniformly from.
struct Range {
  double lo = 0.0, hi = 0.0;
};

/// How cfik_sweep randomises a scenario (the optional `sweep:` block; docs/scenario-format.md).
/// People: every waypoint shifted by (dx, dy), times divided by `speed` and shifted by `shift_s`,
/// body scaled by `scale`. Plain-IK arms: path times scaled by `arm_time_scale` and shifted by
/// `arm_shift_s`. CFIK arms keep their task.
struct SweepSpec {
  Range dx_m{-0.3, 0.3}, dy_m{-0.3, 0.3}, speed{0.6, 1.6}, shift_s{-1.5, 1.5}, scale{0.9, 1.1};
  Range arm_time_scale{0.8, 1.25}, arm_shift_s{-1.0, 1.0};
};

/// The ranges the loader accepts for rate_hz and the solver budgets; the programs that override
/// them on the command line (cfik_sweep --rate, cfik_scenario_track) check the same ranges.
inline constexpr double kMinRateHz = 1.0, kMaxRateHz = 10000.0;
/// Bounds far beyond any cell, within which every computation of the cell and the solver stays
/// exact enough (a person at x = 1e17 m moved by cancellation; a base at 1e300 m gave NaN
/// clearances that read as safe). Positions and offsets (m), sizes (m), times (s), angles (rad).
inline constexpr double kMaxCoordinateM = 1000.0;
inline constexpr double kMaxSizeM = 100.0;
inline constexpr double kMaxTimeS = 86400.0;   ///< duration_s, waypoint times, sweep shifts
inline constexpr double kMaxAngleRad = 1000.0;
/// The longest run the cell records: every cycle keeps a row per arm and the clearance of every
/// pair in memory (about 1.8 kB per cycle for scenario A), so this is about 0.7 GB. One hour at
/// 100 Hz or six minutes at 1 kHz, with the samples at both ends (t = 0 and t = duration_s:
/// cell_cycles). A longer run is refused.
inline constexpr double kMaxCellCycles = 360001.0;
/// sweep: speed and arm_time_scale factors in [kMinSweepFactor, kMaxSweepFactor]; humans[].scale
/// (and sweep.scale, which replaces it) in the open interval (kMinHumanScale, kMaxHumanScale).
inline constexpr double kMinSweepFactor = 0.1, kMaxSweepFactor = 10.0;
inline constexpr double kMinHumanScale = 0.3, kMaxHumanScale = 2.0;
/// The solver's own bound on tau (cfik/solver/validate.hpp refuses larger ones on every call).
inline constexpr double kMaxTauS = 1e4;

/// The cycles a run of `duration_s` at `rate_hz` has: the cell runs on the period rounded to
/// whole microseconds. Both must be in range (the loader's checks), otherwise the result is
/// meaningless.
inline double cell_cycles(double duration_s, double rate_hz) {
  const double period_us = std::round(1e6 / rate_hz);
  return std::floor(duration_s * 1e6 / period_us) + 1.0;
}
inline constexpr int kMaxTrackIterations = 1000;          ///< solver.track_iterations: 1 to this
inline constexpr int kMaxTrackFallbackIterations = 1000;  ///< solver.track_fallback_iterations: 0 to this

struct Scenario {
  std::string name;
  std::string description;
  double rate_hz = 100.0;
  double duration_s = 10.0;
  std::vector<ArmSpec> arms;
  std::vector<HumanSpec> humans;
  std::vector<BoxSpec> boxes;
  std::vector<CylinderSpec> cylinders;
  std::vector<BodySpec> bodies;
  // Solver parameter overrides (NaN / -1 = keep the default).
  double tau_s = 2.0;
  double gamma = 0.5;
  double margin_m = 0.0;
  int track_iterations = -1;           // > 0: both passes of track
  int track_fallback_iterations = -1;  // >= 0: then the second pass alone
  int track_warm_start = -1;           // >= 0: a cfik::WarmStart (0 off, 1 always, 2 after_miss)
  double track_warm_beta = -1.0;       // > 0: its share of the previous step
  SweepSpec sweep;
};

/// Loads and validates a scenario file. On error returns nullopt and sets `error` to
/// "FILE:LINE: field: what is wrong".
std::optional<Scenario> load_scenario(const std::string& path, std::string& error);

}  // namespace cfik::cell
