// The scenes and the moving target of cfik_bench_track (Baxter right arm, torso frame B).
#pragma once

#include <cmath>

#include "cfik/model/baxter_right.hpp"
#include "cfik/model/human.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"

namespace cfik::bench::track {

using Chain = cfik::model::baxter_right::Chain;
using Compact = cfik::model::baxter_right::spheres_compact::Set;
using Solver = cfik::Solver<Chain, Compact, double>;
using Q = Solver::JointVector;
using SceneT = cfik::Scene<double>;

/// A working posture in front of the right side of the torso (inside every limit). Real-time
/// safe: yes.
inline Q working_posture() {
  Q q;
  q << 0.2, -0.6, 0.3, 1.4, -0.3, 0.9, 0.2;
  return q;
}

/// Height of Baxter's torso frame above the floor (robots.md 4.1).
inline constexpr double kFloorZ = -0.93;
/// The person walks along +y at this speed (m/s), from kWalkY0 to kWalkY1, then again.
inline constexpr double kWalkSpeed = 1.0;
inline constexpr double kWalkY0 = -1.6, kWalkY1 = 1.0;
/// Walking lines (x in B, m): `pass` keeps 7 cm between the person's arm spheres and the
/// arm's hand sphere (inside the neighbour region, clear); `cross` walks through the arm's reach
/// (avoidance active, the arm evades or holds).
inline constexpr double kWalkPass = 1.35, kWalkCross = 0.95;

/// Which obstacle set: 0, 5 generic spheres, the coarse human (14), the detailed human (38).
enum class Obstacles { none = 0, five = 5, human_coarse = 14, human_detailed = 38 };

/// The scene at time t (s): a person at (walk_x, y(t)) facing the way they walk (theta = pi/2),
/// p_B = (x_H, y_H, kFloorZ) + Rz(theta) p_H, every sphere with v_B = (0, kWalkSpeed, 0); or 5
/// spheres: three still ones near the arm (inside the neighbour region, clear of it) and two
/// balls moving at 1 m/s along lines 0.1 m and 0.25 m nearer than walk_x. Real-time safe: yes
/// once the scene holds the set (it only overwrites entries then; it runs in the timed loops).
template <class SceneType>
void fill_scene(Obstacles which, double walk_x, double t, SceneType& scene) {
  const double period = (kWalkY1 - kWalkY0) / kWalkSpeed;
  const double y = kWalkY0 + kWalkSpeed * std::fmod(t, period);
  auto set = [&](int i, const Vec3<double>& p, double r, const Vec3<double>& v) {
    SphereObstacle<double> s;
    s.p_B = p;
    s.radius_m = r;
    s.v_B = v;
    if (i < scene.sphere_count()) {
      scene.set_sphere(i, s);
    } else {
      scene.add_sphere(s);
    }
  };
  const Vec3<double> v_walk(0.0, kWalkSpeed, 0.0);
  switch (which) {
    case Obstacles::none:
      scene.clear();
      return;
    case Obstacles::five: {
      set(0, Vec3<double>(1.10, -0.40, 0.50), 0.08, Vec3<double>::Zero());
      set(1, Vec3<double>(0.50, -1.15, 0.05), 0.06, Vec3<double>::Zero());
      set(2, Vec3<double>(0.75, -0.15, -0.45), 0.10, Vec3<double>::Zero());
      set(3, Vec3<double>(walk_x - 0.10, y, 0.10), 0.07, v_walk);
      set(4, Vec3<double>(walk_x - 0.25, -y - 0.6, -0.10), 0.05, -v_walk);
      return;
    }
    case Obstacles::human_coarse:
    case Obstacles::human_detailed: {
      const bool coarse = which == Obstacles::human_coarse;
      const int n = coarse ? cfik::model::human::spheres_coarse::kSpheres
                           : cfik::model::human::spheres_detailed::kSpheres;
      const double c = std::cos(M_PI / 2), s = std::sin(M_PI / 2);
      for (int i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const auto& pH = coarse ? cfik::model::human::spheres_coarse::kCentre[u]
                                : cfik::model::human::spheres_detailed::kCentre[u];
        const double r = coarse ? cfik::model::human::spheres_coarse::kRadius[u]
                                : cfik::model::human::spheres_detailed::kRadius[u];
        const Vec3<double> p(walk_x + c * pH[0] - s * pH[1], y + s * pH[0] + c * pH[1], kFloorZ + pH[2]);
        set(i, p, r, v_walk);
      }
      return;
    }
  }
}

/// The moving target: the end-effector pose of the working posture, its position moved on a
/// circle of radius 8 cm in the y-z plane at 0.2 m/s (0.2 mm per 1 ms step), orientation fixed.
class MovingTarget {
 public:
  MovingTarget() {
    Eigen::Matrix4d X;
    cfik::model::baxter_right::ee_pose(working_posture(), X);
    target_.X_BT.R = X.topLeftCorner<3, 3>();
    centre_ = X.topRightCorner<3, 1>();
    centre_.y() -= kRadius;  // the circle passes through the working posture's pose at angle 0
  }
  /// The target at time t (s). Real-time safe: yes.
  const Target<double>& at(double t) {
    const double a = kSpeed / kRadius * t;
    target_.X_BT.p = centre_ + kRadius * Vec3<double>(0.0, std::cos(a), std::sin(a));
    return target_;
  }

 private:
  static constexpr double kRadius = 0.08, kSpeed = 0.2;
  Target<double> target_;
  Vec3<double> centre_;
};

}  // namespace cfik::bench::track
