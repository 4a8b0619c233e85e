// Time-parametrised paths: an arm's end-effector pose and a person's planar placement.
// Between waypoints the motion is eased (3u^2 - 2u^3), so it starts and stops smoothly;
// position is interpolated linearly, orientation by slerp. Not real-time code.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "cfik_cell/arm_registry.hpp"
#include "cfik_cell/scenario.hpp"

namespace cfik::cell {

class ArmPath {
 public:
  /// Resolves q waypoints through the model's FK; X_WB places the arm's base frame in W.
  ArmPath(const ArmSpec& spec, const ArmModelInfo& model, const Eigen::Isometry3d& X_WB);
  /// The end-effector target in W at time t (clamped to the first/last waypoint).
  Eigen::Isometry3d pose_W(double t_s) const;

 private:
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> p_;
  std::vector<Eigen::Quaterniond> q_;
};

class HumanPath {
 public:
  HumanPath(const HumanSpec& spec, const SphereSetView& avoid, const SphereSetView& clearance);
  /// Spheres in W at time t, with velocities (m/s).
  void spheres_W(double t_s, bool clearance_set, std::vector<Sphere>& out) const;
  /// Planar placement (x, y, theta) at time t.
  Eigen::Vector3d placement(double t_s) const;

 private:
  void place(double t_s, const SphereSetView& set, std::vector<Sphere>& out) const;
  HumanSpec spec_;
  SphereSetView avoid_, clearance_;
};

/// The eased interpolation parameter of t in a list of increasing times: index i and u in [0,1].
void locate(const std::vector<double>& times, double t, std::size_t& i, double& u);

}  // namespace cfik::cell
