// The paper's three scenarios on the loopback HAL at reduced duration: with CFIK, no collision,
// no limit violation and tracking (a bounded worst error, a small median, the path's end
// reached); with CFIK off, each of A, B and C does collide
// (so each scenario really tests avoidance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cfik_cell/arm_registry.hpp"

#include "cfik_cell/cell.hpp"
#include "cfik_cell/scenario.hpp"

namespace {

cfik::cell::Scenario load(const std::string& name) {
  std::string error;
  auto s = cfik::cell::load_scenario(std::string(CFIK_SOURCE_DIR) + "/tools/scenarios/" + name + ".yaml", error);
  EXPECT_TRUE(s.has_value()) << error;
  return s.value_or(cfik::cell::Scenario{});
}

// Tracking, per arm: the worst error below max_ee_error_m, the median below 0.1 m and the last
// cycle's below 1 cm (the arm reached the end of its path). An arm that stood still would miss
// the median: its median error against its own path is 0.19 to 0.37 m in these runs, while the
// CFIK arms measured at most 0.049 m (2026-12-24, 50 Hz); the worst error alone (0.19 to 0.36 m)
// would not tell the two apart. The last error (measured under 1e-4 m) catches an arm that stops
// short in B and C; in A the path ends where it starts, so there only the median does.
void expect_safe(const cfik::cell::RunResult& r, double max_ee_error_m) {
  EXPECT_EQ(r.collisions, 0) << "min clearance " << r.min_clearance_m;
  EXPECT_EQ(r.limit_violations, 0);
  EXPECT_LT(r.max_ee_error_m, max_ee_error_m);
  for (const auto& p : r.pairs) EXPECT_GE(p.min_clearance_m, 0.0) << p.name << " at t = " << p.t_min_s;
  ASSERT_EQ(r.arm_traces.size(), r.arm_names.size());
  for (std::size_t a = 0; a < r.arm_traces.size(); ++a) {
    const auto& trace = r.arm_traces[a];
    ASSERT_FALSE(trace.empty()) << r.arm_names[a];
    std::vector<double> e;
    for (const auto& row : trace) e.push_back(row.ee_error_m);
    std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
    EXPECT_LT(e[e.size() / 2], 0.1) << r.arm_names[a] << ": median end-effector error";
    EXPECT_LT(trace.back().ee_error_m, 0.01) << r.arm_names[a] << ": did not reach the end of its path";
  }
}

}  // namespace

// Reduced rate keeps the debug (ASan) build fast; the cell and the solver are rate-independent.
TEST(PaperScenarios, A_HumanWalksPast) {
  auto s = load("paper_a_human");
  s.rate_hz = 50;
  expect_safe(cfik::cell::run_cell(s, true), 1.0);
}

TEST(PaperScenarios, A_WithoutAvoidanceCollides) {
  auto s = load("paper_a_human");
  s.rate_hz = 50;
  const auto off = cfik::cell::run_cell(s, false);
  EXPECT_GT(off.collisions, 0);
  EXPECT_LT(off.max_ee_error_m, 0.01);  // plain IK tracks its path: the collisions are the path's
}

TEST(PaperScenarios, B_DualArm) {
  auto s = load("paper_b_dual_arm");
  s.rate_hz = 50;
  expect_safe(cfik::cell::run_cell(s, true), 1.0);
  EXPECT_GT(cfik::cell::run_cell(s, false).collisions, 0);
}

TEST(PaperScenarios, C_ThreeArms) {
  auto s = load("paper_c_three_arms");
  s.rate_hz = 50;
  s.duration_s = 16;
  expect_safe(cfik::cell::run_cell(s, true), 1.0);
  // The control, at the same rate and duration: without avoidance the arms do collide (the right
  // arm runs into the iiwa about 8 s in), so the run above really tests avoidance.
  const auto off = cfik::cell::run_cell(s, false);
  EXPECT_GT(off.collisions, 0);
  const auto right_iiwa = std::find_if(off.pairs.begin(), off.pairs.end(), [](const auto& p) { return p.name == "right-iiwa"; });
  ASSERT_NE(right_iiwa, off.pairs.end());
  EXPECT_LT(right_iiwa->min_clearance_m, 0.0) << "at t = " << right_iiwa->t_min_s;
  EXPECT_GT(right_iiwa->collision_events, 0);
}

// At a rate whose period is not whole microseconds (600 Hz: 1667 us), the cell's time base is the
// loop's rounded period. With 1 / rate_hz, an arm moving at full speed looked too fast to the
// cell's limit check (1667 us of motion against 1666.7 us allowed).
TEST(PaperScenarios, A_AtARateWithARoundedPeriodHasNoLimitViolation) {
  auto s = load("paper_a_human");
  s.rate_hz = 600;
  s.duration_s = 1.0;
  ASSERT_FALSE(s.arms.empty());
  // Start 0.3 rad off the path on joint 1, so that the arm has to hurry back at full speed.
  s.arms[0].start_q.at(1) += 0.3;
  const auto* info = cfik::cell::find_arm_model(s.arms[0].model);
  ASSERT_NE(info, nullptr);
  ASSERT_LE(s.arms[0].start_q[1], info->q_max[1]);
  const auto r = cfik::cell::run_cell(s, false);
  EXPECT_EQ(r.limit_violations, 0);
  // The test means something only if some cycle moved joint 1 at (nearly) its full speed.
  const double period_s = std::lround(1e6 / s.rate_hz) * 1e-6;
  double fastest = 0.0;
  const auto& trace = r.arm_traces.at(0);
  for (std::size_t k = 1; k < trace.size(); ++k) fastest = std::max(fastest, std::abs(trace[k].q[1] - trace[k - 1].q[1]));
  EXPECT_GT(fastest, 0.99 * info->v_max[1] * period_s);
}
