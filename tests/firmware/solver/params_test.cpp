// SolverParams::cast: every field reaches the other scalar type with its own value. Each field
// is set to a value unlike its default and unlike every other field's, so a field left out of
// the cast (it keeps its default) or copied from another field fails here. A field added to
// SolverParams must be added to cast() and to the three lists below.
#include "cfik/solver/params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

cfik::SolverParams<double> distinct_params() {
  cfik::SolverParams<double> d;
  d.tau_s = 1.25;
  d.gamma = 0.375;
  d.eps_pos_m = 2.5e-5;
  d.eps_rot_rad = 3.5e-5;
  d.nr_factor = 6.5;
  d.margin_m = 0.03125;
  d.eps_pose_norm = 4.5e-4;
  d.damping = 2.25e-3;
  d.damping_error_gain = 0.0625;
  d.max_step_rad = 0.4375;
  d.max_iterations = 123;
  d.max_restarts = 45;
  d.stall_window = 7;
  d.stall_ratio = 0.625;
  d.track_iterations = 5;
  d.track_fallback_iterations = 3;
  d.track_task_fraction = 0.15625;
  d.track_warm_start = cfik::WarmStart::after_miss;
  d.track_warm_beta = 0.5625;
  d.seed = 987654321ULL;
  d.solve_dt_s = 0.015625;
  d.nullspace_avoidance = false;
  d.psi_clearance = 0.0234375;
  d.self_owner = 9;
  return d;
}

template <typename T>
void expect_same(const cfik::SolverParams<double>& d, const cfik::SolverParams<T>& t, double rel) {
  const auto near = [rel](double want, T got) { return std::abs(static_cast<double>(got) - want) <= rel * std::abs(want); };
  EXPECT_TRUE(near(d.tau_s, t.tau_s));
  EXPECT_TRUE(near(d.gamma, t.gamma));
  EXPECT_TRUE(near(d.eps_pos_m, t.eps_pos_m));
  EXPECT_TRUE(near(d.eps_rot_rad, t.eps_rot_rad));
  EXPECT_TRUE(near(d.nr_factor, t.nr_factor));
  EXPECT_TRUE(near(d.margin_m, t.margin_m));
  EXPECT_TRUE(near(d.eps_pose_norm, t.eps_pose_norm));
  EXPECT_TRUE(near(d.damping, t.damping));
  EXPECT_TRUE(near(d.damping_error_gain, t.damping_error_gain));
  EXPECT_TRUE(near(d.max_step_rad, t.max_step_rad));
  EXPECT_EQ(t.max_iterations, d.max_iterations);
  EXPECT_EQ(t.max_restarts, d.max_restarts);
  EXPECT_EQ(t.stall_window, d.stall_window);
  EXPECT_TRUE(near(d.stall_ratio, t.stall_ratio));
  EXPECT_EQ(t.track_iterations, d.track_iterations);
  EXPECT_EQ(t.track_fallback_iterations, d.track_fallback_iterations);
  EXPECT_TRUE(near(d.track_task_fraction, t.track_task_fraction));
  EXPECT_EQ(t.track_warm_start, d.track_warm_start);
  EXPECT_TRUE(near(d.track_warm_beta, t.track_warm_beta));
  EXPECT_EQ(t.seed, d.seed);
  EXPECT_TRUE(near(d.solve_dt_s, t.solve_dt_s));
  EXPECT_EQ(t.nullspace_avoidance, d.nullspace_avoidance);
  EXPECT_TRUE(near(d.psi_clearance, t.psi_clearance));
  EXPECT_EQ(t.self_owner, d.self_owner);
}

TEST(SolverParamsCast, EveryFieldReachesFloat) {
  const cfik::SolverParams<double> d = distinct_params();
  // The dyadic values are exact in float; the others round by at most 2^-24 (6e-8) relative.
  expect_same(d, d.cast<float>(), 1e-7);
}

TEST(SolverParamsCast, EveryFieldSurvivesTheRoundTrip) {
  const cfik::SolverParams<double> d = distinct_params();
  expect_same(d, d.cast<float>().cast<double>(), 1e-7);
  expect_same(d, d.cast<double>(), 0.0);
}

// The values above differ from the defaults, or a field left at its default by the cast would
// still pass.
TEST(SolverParamsCast, TheTestValuesDifferFromTheDefaults) {
  const cfik::SolverParams<double> d = distinct_params(), z;
  EXPECT_NE(d.tau_s, z.tau_s);
  EXPECT_NE(d.gamma, z.gamma);
  EXPECT_NE(d.eps_pos_m, z.eps_pos_m);
  EXPECT_NE(d.eps_rot_rad, z.eps_rot_rad);
  EXPECT_NE(d.nr_factor, z.nr_factor);
  EXPECT_NE(d.margin_m, z.margin_m);
  EXPECT_NE(d.eps_pose_norm, z.eps_pose_norm);
  EXPECT_NE(d.damping, z.damping);
  EXPECT_NE(d.damping_error_gain, z.damping_error_gain);
  EXPECT_NE(d.max_step_rad, z.max_step_rad);
  EXPECT_NE(d.max_iterations, z.max_iterations);
  EXPECT_NE(d.max_restarts, z.max_restarts);
  EXPECT_NE(d.stall_window, z.stall_window);
  EXPECT_NE(d.stall_ratio, z.stall_ratio);
  EXPECT_NE(d.track_iterations, z.track_iterations);
  EXPECT_NE(d.track_fallback_iterations, z.track_fallback_iterations);
  EXPECT_NE(d.track_task_fraction, z.track_task_fraction);
  EXPECT_NE(d.track_warm_start, z.track_warm_start);
  EXPECT_NE(d.track_warm_beta, z.track_warm_beta);
  EXPECT_NE(d.seed, z.seed);
  EXPECT_NE(d.solve_dt_s, z.solve_dt_s);
  EXPECT_NE(d.nullspace_avoidance, z.nullspace_avoidance);
  EXPECT_NE(d.psi_clearance, z.psi_clearance);
  EXPECT_NE(d.self_owner, z.self_owner);
}

}  // namespace
