// The fixed-capacity scene (cfik/scene.hpp): capacity, validation, clear, view.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "cfik/scene.hpp"

namespace {

using cfik::AddResult;
using V3 = Eigen::Vector3d;

cfik::SphereObstacle<double> sphere(double x) {
  return cfik::SphereObstacle<double>{V3(x, 0.0, 0.0), 0.1, V3(0.0, 0.05, 0.0), -1};
}
cfik::BoxObstacle<double> box(double x) {
  cfik::BoxObstacle<double> b;
  b.X_BO.R = Eigen::AngleAxisd(0.3, V3(1, 2, 3).normalized()).toRotationMatrix();
  b.X_BO.p = V3(x, 1.0, 0.0);
  b.half_extents_m = V3(0.1, 0.2, 0.3);
  return b;
}
cfik::CylinderObstacle<double> cylinder(double x) {
  cfik::CylinderObstacle<double> c;
  c.X_BO.p = V3(x, -1.0, 0.0);
  c.radius_m = 0.2;
  c.half_length_m = 0.5;
  return c;
}

TEST(Scene, CapacityExceededLeavesTheSceneUnchanged) {
  cfik::Scene<double, 3, 2, 1> scene;
  static_assert(decltype(scene)::kMaxSpheres == 3 && decltype(scene)::kMaxBoxes == 2 &&
                decltype(scene)::kMaxCylinders == 1);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(scene.add_sphere(sphere(i)), AddResult::ok);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(scene.add_box(box(i)), AddResult::ok);
  EXPECT_EQ(scene.add_cylinder(cylinder(0)), AddResult::ok);

  EXPECT_EQ(scene.add_sphere(sphere(9)), AddResult::capacity_exceeded);
  EXPECT_EQ(scene.add_box(box(9)), AddResult::capacity_exceeded);
  EXPECT_EQ(scene.add_cylinder(cylinder(9)), AddResult::capacity_exceeded);
  EXPECT_EQ(scene.sphere_count(), 3);
  EXPECT_EQ(scene.box_count(), 2);
  EXPECT_EQ(scene.cylinder_count(), 1);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(scene.sphere(i).p_B.x(), double(i));
  for (int i = 0; i < 2; ++i) EXPECT_EQ(scene.box(i).X_BO.p.x(), double(i));
  EXPECT_EQ(scene.cylinder(0).X_BO.p.x(), 0.0);

  const auto view = scene.view();
  EXPECT_EQ(view.n_spheres, 3);
  EXPECT_EQ(view.n_boxes, 2);
  EXPECT_EQ(view.n_cylinders, 1);
  EXPECT_EQ(view.spheres[2].p_B.x(), 2.0);

  scene.clear();
  EXPECT_EQ(scene.sphere_count() + scene.box_count() + scene.cylinder_count(), 0);
  EXPECT_EQ(scene.add_sphere(sphere(5)), AddResult::ok);
  EXPECT_EQ(scene.sphere(0).p_B.x(), 5.0);
}

TEST(Scene, InvalidInputIsRefusedAndLeavesTheSceneUnchanged) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  cfik::Scene<double> scene;

  auto s = sphere(0);
  s.p_B.y() = nan;
  EXPECT_EQ(scene.add_sphere(s), AddResult::invalid_input);
  s = sphere(0);
  s.v_B.z() = inf;
  EXPECT_EQ(scene.add_sphere(s), AddResult::invalid_input);
  for (double r : {0.0, -0.1, nan, inf}) {
    s = sphere(0);
    s.radius_m = r;
    EXPECT_EQ(scene.add_sphere(s), AddResult::invalid_input) << r;
  }
  s = sphere(0);
  s.owner = -2;
  EXPECT_EQ(scene.add_sphere(s), AddResult::invalid_input);
  s.owner = 3;  // another arm's sphere
  EXPECT_EQ(scene.add_sphere(s), AddResult::ok);

  auto b = box(0);
  b.X_BO.R *= 1.0 + 1e-5;  // not orthonormal
  EXPECT_EQ(scene.add_box(b), AddResult::invalid_input);
  b = box(0);
  b.X_BO.R.col(0) *= -1.0;  // orthonormal, but a reflection
  EXPECT_EQ(scene.add_box(b), AddResult::invalid_input);
  b = box(0);
  b.X_BO.R(1, 2) = nan;
  EXPECT_EQ(scene.add_box(b), AddResult::invalid_input);
  b = box(0);
  b.X_BO.p.x() = inf;
  EXPECT_EQ(scene.add_box(b), AddResult::invalid_input);
  for (int i = 0; i < 3; ++i) {
    b = box(0);
    b.half_extents_m[i] = 0.0;
    EXPECT_EQ(scene.add_box(b), AddResult::invalid_input);
  }
  b = box(0);
  b.X_BO.R *= 1.0 + 1e-8;  // within the 1e-6 tolerance
  EXPECT_EQ(scene.add_box(b), AddResult::ok);

  auto c = cylinder(0);
  c.radius_m = -1.0;
  EXPECT_EQ(scene.add_cylinder(c), AddResult::invalid_input);
  c = cylinder(0);
  c.half_length_m = nan;
  EXPECT_EQ(scene.add_cylinder(c), AddResult::invalid_input);
  c = cylinder(0);
  c.X_BO.R(0, 1) = 0.01;
  EXPECT_EQ(scene.add_cylinder(c), AddResult::invalid_input);

  EXPECT_EQ(scene.sphere_count(), 1);
  EXPECT_EQ(scene.box_count(), 1);
  EXPECT_EQ(scene.cylinder_count(), 0);
}

TEST(Scene, SetSphereUpdatesInPlace) {
  cfik::Scene<double, 2, 1, 1> scene;
  EXPECT_EQ(scene.add_sphere(sphere(1)), AddResult::ok);
  EXPECT_EQ(scene.set_sphere(0, sphere(7)), AddResult::ok);
  EXPECT_EQ(scene.sphere(0).p_B.x(), 7.0);
  EXPECT_EQ(scene.set_sphere(1, sphere(8)), AddResult::capacity_exceeded);  // not an entry
  EXPECT_EQ(scene.set_sphere(-1, sphere(8)), AddResult::capacity_exceeded);
  auto bad = sphere(8);
  bad.radius_m = 0.0;
  EXPECT_EQ(scene.set_sphere(0, bad), AddResult::invalid_input);
  EXPECT_EQ(scene.sphere(0).p_B.x(), 7.0);
  EXPECT_EQ(scene.sphere_count(), 1);
}

TEST(Scene, FloatScene) {
  cfik::Scene<float, 1, 1, 1> scene;
  cfik::SphereObstacle<float> s{Eigen::Vector3f(1.f, 0.f, 0.f), 0.1f, Eigen::Vector3f::Zero(), -1};
  EXPECT_EQ(scene.add_sphere(s), AddResult::ok);
  EXPECT_EQ(scene.add_sphere(s), AddResult::capacity_exceeded);
  cfik::BoxObstacle<float> b;
  b.X_BO.R = Eigen::AngleAxisf(1.1f, Eigen::Vector3f(0.f, 0.6f, 0.8f)).toRotationMatrix();
  b.half_extents_m = Eigen::Vector3f(0.1f, 0.1f, 0.1f);
  EXPECT_EQ(scene.add_box(b), AddResult::ok);  // a float rotation passes the 1e-6 test
  EXPECT_STREQ(cfik::to_string(AddResult::capacity_exceeded), "capacity_exceeded");
}

}  // namespace
