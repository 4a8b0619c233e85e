// Exact clearance geometry for the report, written independently of the solver's psi:
// signed distances between spheres, boxes and cylinders. Not real-time code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cfik::cell {

/// Distance from point p to a solid box (pose X_WO, half extents h); negative inside (depth).
double point_box_signed_distance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& h);

/// Distance from point p to a solid finite cylinder (axis z of O, centred at O); negative inside.
double point_cylinder_signed_distance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WO, double radius, double half_length);

/// Gap between two spheres (negative = overlap depth).
inline double sphere_gap(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb) {
  return (a - b).norm() - ra - rb;
}

}  // namespace cfik::cell
