// Run-time access to the generated models the cell supports: their limits, sphere sets and
// kinematics, and a factory for each (model, avoidance set) control loop. The templates are
// instantiated once per supported combination in src/models_*.cpp. Not real-time code.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cfik_hal/joint_bus.hpp"

namespace cfik::cell {

/// A sphere set of a generated model, read at run time (for clearance and the report).
struct SphereSetView {
  std::string name;
  int count = 0;
  const int* link = nullptr;                     ///< link frame of each centre (arms); null for bodies
  const std::array<double, 3>* centre = nullptr;  ///< in the link (or body) frame
  const double* radius = nullptr;
};

/// A world sphere: centre and velocity in some frame, radius; `link` on its arm (-1 otherwise).
struct Sphere {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double r = 0.0;
  int link = -1;
};

/// The CFIK track call of the control cycle that just ran, to be run again on its own: for
/// counting the instructions of exactly that call over a scenario (bench/worst_case's
/// cfik_scenario_track). The cell's control loop is left as it is; the re-run uses a second solver
/// with the loop's parameters and the cycle's inputs (target, measured q, scene, dt).
class TrackReplay {
 public:
  virtual ~TrackReplay() = default;
  /// The track call again, and nothing else (the region to count).
  virtual void run() = 0;
  /// After run(): the same status, iterations and command as the loop's call, bit for bit
  /// (track is a function of its inputs; a mismatch would make the count not the loop's).
  virtual bool reproduced() const = 0;
  /// After run(): its status (cfik::to_string), iterations and pairs inside the neighbour region.
  virtual const char* status() const = 0;
  virtual int iterations() const = 0;
  virtual int pairs_in_region() const = 0;
};

/// Called after every control cycle of an arm with avoidance on whose bus read was good.
using TrackProbe = std::function<void(TrackReplay& replay)>;

struct ControllerConfig {
  std::uint32_t period_us = 10000;
  bool avoidance = true;
  double lag_s = 0.0;
  double tau_s = 2.0, gamma = 0.5, margin_m = 0.0;
  int track_iterations = -1;           // > 0: both passes of track
  int track_fallback_iterations = -1;  // >= 0: then the second pass alone
  int track_warm_start = -1;           // >= 0: a cfik::WarmStart (0 off, 1 always, 2 after_miss)
  double track_warm_beta = -1.0;       // > 0: its share of the previous step
  std::vector<double> start_q;
  /// Makes the arm's joint bus, configured and active; empty = a LoopbackBus (simulated joints).
  /// The CANopen runs (docs/can-bus.md) plug their backend in here.
  std::function<std::unique_ptr<hal::JointBus>(const hal::BusConfig&)> make_bus;
  /// Empty: no probe (the normal case; nothing extra is built or run).
  TrackProbe track_probe;
};

/// What one arm's control cycle did, for the trace.
struct CycleOutput {
  std::string status;
  std::vector<double> q_measured, q_command;
  int iterations = 0;
  double step_us = 0.0;
  double max_psi = 0.0;
  int active_pairs = 0;
  bool hold = false;
};

/// One arm's control loop on its own loopback bus, with a fixed-capacity scene in its base frame.
class ArmController {
 public:
  virtual ~ArmController() = default;
  virtual void clear_scene() = 0;
  /// Obstacles in the arm's base frame B; owner -1 = environment, >= 0 = the arm of that index.
  /// Return false when the scene is full or the input invalid.
  virtual bool add_sphere(const Sphere& s_B, int owner) = 0;
  virtual bool add_box(const Eigen::Isometry3d& X_BO, const Eigen::Vector3d& half_extents_m) = 0;
  virtual bool add_cylinder(const Eigen::Isometry3d& X_BO, double radius_m, double half_length_m) = 0;
  /// One control cycle at nominal time now_us toward the target pose X_BT (in B).
  virtual CycleOutput cycle(std::uint64_t now_us, const Eigen::Isometry3d& X_BT) = 0;
  /// The joints' true positions (ground truth for clearance): the simulation's own state on a
  /// loopback bus, otherwise the last measured positions.
  virtual std::vector<double> actual_q() const = 0;
};

struct ArmModelInfo {
  std::string name;
  int dof = 0;
  std::vector<double> q_min, q_max, v_max;
  std::vector<SphereSetView> sets;
  std::vector<std::string> avoidance_sets;  ///< sets a controller can be built with
  /// All link frames X_BL (k = 0..n) and the end-effector X_BE at q.
  std::function<void(const std::vector<double>& q, std::vector<Eigen::Isometry3d>& X_BL, Eigen::Isometry3d& X_BE)> fk;
  std::function<std::unique_ptr<ArmController>(const std::string& avoidance_set, const ControllerConfig&)> make_controller;

  bool has_avoidance_set(const std::string& set) const;
  std::string avoidance_set_names() const;
  const SphereSetView* find_sphere_set(const std::string& set) const;
};

const ArmModelInfo* find_arm_model(const std::string& name);
std::string arm_model_names();

/// Sphere sets of the jointless bodies (baxter_body, human).
const SphereSetView* find_body_set(const std::string& model, const std::string& set);

/// Sphere centres of `set` at link frames X_BL, in the frame the link frames are given in.
void sphere_centres(const SphereSetView& set, const std::vector<Eigen::Isometry3d>& X_BL, std::vector<Sphere>& out);

}  // namespace cfik::cell
