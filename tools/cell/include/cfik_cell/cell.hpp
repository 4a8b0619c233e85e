// A cell of N arms, people and static obstacles in one process, each arm running its control
// loop on its own loopback bus. The cell is the simulation around the firmware: it moves the
// people, hands every CFIK arm the others' spheres (with their velocities) as obstacles, and
// records the ground truth (true joint positions, exact clearance with the dense sphere sets).
// Not real-time code.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cfik_cell/arm_registry.hpp"
#include "cfik_cell/paths.hpp"
#include "cfik_cell/scenario.hpp"

namespace cfik::cell {

struct ArmTraceRow {
  double t_s = 0.0;
  std::vector<double> q, q_cmd;
  double ee_error_m = 0.0;  ///< |p_target(t) - p_E(q(t))|
  double ee_rot_error_rad = 0.0;
  std::string status;
  int iterations = 0;
  double step_us = 0.0;
  double max_psi = 0.0;
  Eigen::Vector3d p_target_W = Eigen::Vector3d::Zero(), p_ee_W = Eigen::Vector3d::Zero();
};

/// A pair of bodies whose clearance the report tracks.
struct BodyPair {
  std::string name;  ///< "right-person", "right-left", "right-table", ...
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< +inf: no sphere was compared
  double t_min_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no finite sample
  int collision_events = 0;  ///< entries into overlap (a clearance that is NaN counts as overlap)
  int collision_cycles = 0;
  bool in_collision = false;
  bool nan_noted = false;
};

/// A static obstacle seen from above, for the report's top view: the xy of a box's 8 corners,
/// or circles (x, y, radius) for a cylinder's two end caps and a body's spheres.
struct StaticOutline {
  std::string name;
  std::string kind;                   ///< "box", "cylinder", "body"
  std::vector<Eigen::Vector3d> xyr;   ///< box: corner (x, y, 0); others: circle (x, y, r)
};

struct RunResult {
  std::string scenario;
  bool avoidance = true;
  double rate_hz = 0.0, duration_s = 0.0;
  std::vector<std::string> arm_names;
  std::vector<std::vector<ArmTraceRow>> arm_traces;  ///< [arm][cycle]
  std::vector<std::string> human_names;
  std::vector<std::vector<Eigen::Vector3d>> human_placements;  ///< [human][cycle] (x, y, theta)
  std::vector<StaticOutline> statics;
  std::vector<BodyPair> pairs;
  std::vector<double> times;
  std::vector<std::vector<double>> clearance;  ///< [cycle][pair]
  int collisions = 0;
  /// Cycles x joints where the true position was outside a limit or moved more than v_max dt,
  /// or the command was outside a limit, or a fresh (non-hold) command was more than v_max dt
  /// from the reading.
  int limit_violations = 0;
  int holds = 0;
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< over the pairs; +inf: none
  double max_ee_error_m = 0.0;
  /// Wall-clock control-cycle work of the arms the scenario runs as CFIK arms (in the CFIK-off run
  /// the same arms, with avoidance off); NaN when the scenario has none.
  double step_us_median = std::numeric_limits<double>::quiet_NaN(), step_us_max = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> notes;  ///< scene capacity overflows and the like
  /// What the report says the run was on: "loopback HAL" from run_cell; cfik_can_run names its bus.
  std::string bus = "loopback HAL";
  /// The sphere sets the clearance was measured with ("right: dense", "person: detailed") and
  /// the links it left out ("right links <= 2 against baxter"), for the report.
  std::vector<std::string> clearance_sets, clearance_ignored;
};

/// Gives an arm a joint bus other than the loopback (e.g. CANopen over vcan0); returning null
/// keeps the loopback bus for that arm. The bus must come back configured and active.
using BusFactory = std::function<std::unique_ptr<hal::JointBus>(const ArmSpec& arm, const hal::BusConfig& config)>;

/// A TrackProbe of the whole cell: it also gets the name of the arm whose call it is.
using CellTrackProbe = std::function<void(const std::string& arm, TrackReplay& replay)>;

/// Runs the whole scenario. `avoidance = false` turns CFIK off for every arm (plain IK).
/// `progress` (may be empty) is called about every second of simulated time. With a bus
/// factory, `after_cycle` (may be empty) is called after every cycle (a real bus needs the
/// cycle's wall-clock pacing, e.g. SYNC and the drives' reply).
/// `track_probe` (may be empty) is called after every cycle of every arm with CFIK on (and a good
/// bus read) with the arm's name and that cycle's track call, to run it again on its own
/// (arm_registry.hpp, TrackReplay).
RunResult run_cell(const Scenario& scenario, bool avoidance, const std::function<void(double t_s)>& progress = {},
                   const BusFactory& bus_factory = {}, const std::function<void(double t_s)>& after_cycle = {},
                   const CellTrackProbe& track_probe = {});

}  // namespace cfik::cell
