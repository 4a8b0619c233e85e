// The free-floor check: a person's clearance spheres against static shapes, checked against gaps
// worked out by hand from the human model's sphere table (model_gen/models/human.yaml), and the
// paper scenarios' people never walk through a table or the robot.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cfik_cell/free_floor.hpp"
#include "cfik_cell/scenario.hpp"

namespace {

constexpr double kFloorZ = -0.93;

// A person standing still at (x, y) facing +x, for 1 s.
cfik::cell::Scenario standing(double x, double y) {
  cfik::cell::Scenario s;
  s.duration_s = 1.0;
  cfik::cell::HumanSpec h;
  h.name = "person";
  h.avoidance_set = "coarse";
  h.clearance_set = "detailed";
  h.floor_z_m = kFloorZ;
  h.path = {{0.0, x, y, 0.0}, {1.0, x, y, 0.0}};
  s.humans.push_back(h);
  return s;
}

cfik::cell::BoxSpec box(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  cfik::cell::BoxSpec b;
  b.name = name;
  b.pose.xyz = centre;
  b.half_extents_m = half;
  return b;
}

}  // namespace

TEST(FreeFloor, GapToABoxAheadAtChestHeight) {
  // Box face at x = 1.5, spanning 1.1..1.3 m above the floor. The nearest spheres are the
  // torso's (centre x = 0, radius 0.165, at 1.18 m): gap 1.5 - 0.165. The arms (radius 0.09 at
  // y = +-0.18) give 1.41, the head is above the box.
  auto s = standing(0.0, 0.0);
  s.boxes.push_back(box("shelf", {2.0, 0.0, kFloorZ + 1.2}, {0.5, 0.5, 0.1}));
  const auto c = cfik::cell::free_floor_gap(s, 0.1);
  EXPECT_NEAR(c.min_gap_m, 1.5 - 0.165, 1e-9);
  EXPECT_EQ(c.obstacle, "shelf");
  EXPECT_EQ(c.human, "person");
}

TEST(FreeFloor, WalkingThroughATableOverlaps) {
  // A table top 0.48..0.88 m above the floor; the person walks from x = -2 to x = 2 through it.
  // Standing at x = 0 the thighs (radius 0.125 at 0.57..0.856 m) are inside the top: the depth is
  // at least the thigh radius.
  auto s = standing(-2.0, 0.0);
  s.duration_s = 4.0;
  s.humans[0].path = {{0.0, -2.0, 0.0, 0.0}, {4.0, 2.0, 0.0, 0.0}};
  s.boxes.push_back(box("table", {0.0, 0.0, kFloorZ + 0.68}, {0.3, 0.6, 0.2}));
  const auto c = cfik::cell::free_floor_gap(s, 0.05);
  EXPECT_LT(c.min_gap_m, -0.125);
  EXPECT_EQ(c.obstacle, "table");
  EXPECT_GT(c.t_s, 1.0);  // inside only around the middle of the walk
  EXPECT_LT(c.t_s, 3.0);
}

TEST(FreeFloor, RigidBodiesCount) {
  // Baxter's torso spheres (baxter_body/all) reach x = 0.156 + 0.14 = 0.296 at 0.195 m in W; a
  // person whose torso front is at x = 0.25 overlaps them.
  auto s = standing(0.25 + 0.165, -0.004);
  cfik::cell::BodySpec b;
  b.name = "baxter";
  b.model = "baxter_body";
  b.set = "all";
  s.bodies.push_back(b);
  const auto c = cfik::cell::free_floor_gap(s, 0.1);
  EXPECT_LT(c.min_gap_m, 0.0);
  EXPECT_EQ(c.obstacle, "baxter");
  s.humans[0].path = {{0.0, 2.0, 0.0, 0.0}, {1.0, 2.0, 0.0, 0.0}};
  EXPECT_GT(cfik::cell::free_floor_gap(s, 0.1).min_gap_m, 1.0);
}

TEST(FreeFloor, NoPeopleOrNoObstacles) {
  cfik::cell::Scenario empty;
  EXPECT_TRUE(std::isinf(cfik::cell::free_floor_gap(empty, 0.1).min_gap_m));
  EXPECT_TRUE(std::isinf(cfik::cell::free_floor_gap(standing(0, 0), 0.1).min_gap_m));
}

TEST(FreeFloor, PaperScenariosKeepPeopleOnFreeFloor) {
  for (const char* name : {"paper_a_human", "paper_b_dual_arm", "paper_c_three_arms"}) {
    std::string error;
    const auto s = cfik::cell::load_scenario(std::string(CFIK_SOURCE_DIR) + "/tools/scenarios/" + name + ".yaml", error);
    ASSERT_TRUE(s.has_value()) << error;
    const auto c = cfik::cell::free_floor_gap(*s, 0.01);
    EXPECT_GE(c.min_gap_m, 0.0) << name << ": " << c.human << " overlaps " << c.obstacle << " at t = " << c.t_s;
  }
}
