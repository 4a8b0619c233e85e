#include "cfik_cell/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cfik::cell {

double point_box_signed_distance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& h) {
  const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
  const Eigen::Vector3d d = p_O.cwiseAbs() - h;
  const double outside = d.cwiseMax(0.0).norm();
  const double inside = std::min(d.maxCoeff(), 0.0);
  return outside + inside;
}

double point_cylinder_signed_distance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WO, double radius, double half_length) {
  const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
  const double dr = std::hypot(p_O.x(), p_O.y()) - radius;
  const double dz = std::abs(p_O.z()) - half_length;
  const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  const double inside = std::min(std::max(dr, dz), 0.0);
  return outside + inside;
}

}  // namespace cfik::cell
