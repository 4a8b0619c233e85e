#include "cfik_cell/paths.hpp"

#include <cmath>

namespace cfik::cell {

void locate(const std::vector<double>& times, double t, std::size_t& i, double& u) {
  if (times.size() < 2 || t <= times.front()) {
    i = 0;
    u = 0.0;
    return;
  }
  if (t >= times.back()) {
    i = times.size() - 2;
    u = 1.0;
    return;
  }
  i = 0;
  while (t > times[i + 1]) ++i;
  const double s = (t - times[i]) / (times[i + 1] - times[i]);
  u = s * s * (3.0 - 2.0 * s);
}

ArmPath::ArmPath(const ArmSpec& spec, const ArmModelInfo& model, const Eigen::Isometry3d& X_WB) {
  std::vector<Eigen::Isometry3d> X_BL;
  for (const Waypoint& w : spec.path) {
    Eigen::Isometry3d X_WE;
    if (!w.q.empty()) {
      Eigen::Isometry3d X_BE;
      model.fk(w.q, X_BL, X_BE);
      X_WE = X_WB * X_BE;
    } else {
      X_WE = w.pose->isometry();
    }
    t_.push_back(w.t_s);
    p_.push_back(X_WE.translation());
    Eigen::Quaterniond q(X_WE.linear());
    // Keep consecutive quaternions in the same hemisphere so slerp takes the short way.
    if (!q_.empty() && q_.back().dot(q) < 0) q.coeffs() *= -1.0;
    q_.push_back(q);
  }
}

Eigen::Isometry3d ArmPath::pose_W(double t_s) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (t_.size() == 1) {
    X.linear() = q_[0].toRotationMatrix();
    X.translation() = p_[0];
    return X;
  }
  std::size_t i = 0;
  double u = 0.0;
  locate(t_, t_s, i, u);
  X.linear() = q_[i].slerp(u, q_[i + 1]).toRotationMatrix();
  X.translation() = (1.0 - u) * p_[i] + u * p_[i + 1];
  return X;
}

HumanPath::HumanPath(const HumanSpec& spec, const SphereSetView& avoid, const SphereSetView& clearance)
    : spec_(spec), avoid_(avoid), clearance_(clearance) {}

Eigen::Vector3d HumanPath::placement(double t_s) const {
  const auto& path = spec_.path;
  if (path.size() == 1) return {path[0].x_m, path[0].y_m, path[0].theta_rad};
  std::vector<double> times;
  for (const auto& w : path) times.push_back(w.t_s);
  std::size_t i = 0;
  double u = 0.0;
  // People walk at a steady pace: linear in time, not eased.
  if (t_s <= times.front()) {
    i = 0;
    u = 0.0;
  } else if (t_s >= times.back()) {
    i = times.size() - 2;
    u = 1.0;
  } else {
    while (t_s > times[i + 1]) ++i;
    u = (t_s - times[i]) / (times[i + 1] - times[i]);
  }
  const auto& a = path[i];
  const auto& b = path[i + 1];
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m), a.theta_rad + u * (b.theta_rad - a.theta_rad)};
}

void HumanPath::place(double t_s, const SphereSetView& set, std::vector<Sphere>& out) const {
  const Eigen::Vector3d pl = placement(t_s);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(pl.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d o(pl.x(), pl.y(), spec_.floor_z_m);
  out.resize(static_cast<std::size_t>(set.count));
  for (int i = 0; i < set.count; ++i) {
    const Eigen::Vector3d c(set.centre[i][0], set.centre[i][1], set.centre[i][2]);
    auto& s = out[static_cast<std::size_t>(i)];
    s.p = o + R * (spec_.scale * c);
    s.r = spec_.scale * set.radius[i];
    s.link = -1;
  }
}

void HumanPath::spheres_W(double t_s, bool clearance_set, std::vector<Sphere>& out) const {
  const SphereSetView& set = clearance_set ? clearance_ : avoid_;
  place(t_s, set, out);
  // Velocity by a central difference of the placement: exact for the piecewise-linear path
  // except within h of a waypoint.
  constexpr double h = 1e-3;
  std::vector<Sphere> ahead, behind;
  place(t_s + h, set, ahead);
  place(t_s - h, set, behind);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].v = (ahead[i].p - behind[i].p) / (2.0 * h);
}

}  // namespace cfik::cell
