// Solver::solve without obstacles: random reachable targets (checked with an independent FK),
// position mode, the Table 1 wrap rule, point tasks, determinism.
#include <gtest/gtest.h>

#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class Solve : public ::testing::Test {};
using Arms = ::testing::Types<BaxterD, BaxterF, IiwaD, IiwaF>;
TYPED_TEST_SUITE(Solve, Arms);

TYPED_TEST(Solve, ReachesRandomTargetsFromMidLimits) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pose_norm = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(2024);
  int solved = 0;
  long iterations = 0;
  for (int t = 0; t < kSolveTargets; ++t) {
    const auto q_true = random_q<Arm>(rng);
    const auto target = target_of<Arm>(q_true);
    typename Sv::JointVector q;
    const auto r = solver.solve(target, mid_q<Arm>(), q);
    ASSERT_TRUE(inside_limits(q, Arm::Chain::kQMin, Arm::Chain::kQMax));
    iterations += r.iterations;
    if (r.status != cfik::Status::converged) continue;
    Eigen::Matrix4d X_BT = Eigen::Matrix4d::Identity();
    X_BT.topLeftCorner<3, 3>() = target.X_BT.R.template cast<double>();
    X_BT.topRightCorner<3, 1>() = target.X_BT.p.template cast<double>();
    const PoseErr e = pose_err(X_BT, independent_fk<Arm>(q));
    // The independent FK in double agrees with the solver's own error to float rounding.
    EXPECT_LE(e.norm(), 1.5 * tol<S>() + (sizeof(S) == 4 ? 2e-6 : 1e-12)) << "target " << t;
    EXPECT_NEAR(e.pos, static_cast<double>(r.pos_err_m), sizeof(S) == 4 ? 2e-6 : 1e-9);
    ++solved;
  }
  // The protocol asks 99.99% over 10,000; 500 targets here: allow one failure.
  EXPECT_GE(solved, kSolveTargets - 1) << "mean iterations " << double(iterations) / kSolveTargets;
}

TYPED_TEST(Solve, NearSeedConvergesInFewIterations) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pose_norm = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(7);
  int converged = 0, from_seed = 0;  // from_seed: converged in the seed attempt (no restart)
  long iters_from_seed = 0;
  for (int t = 0; t < 200; ++t) {
    const auto q_true = random_q<Arm>(rng, 0.05);
    typename Sv::JointVector seed = q_true;
    for (int i = 0; i < Sv::kDof; ++i) seed[i] += static_cast<S>(rng.uniform(-0.1, 0.1));
    typename Sv::JointVector q;
    const auto r = solver.solve(target_of<Arm>(q_true), seed, q);
    if (r.status != cfik::Status::converged) continue;
    ++converged;
    if (r.restarts == 0) {
      ++from_seed;
      iters_from_seed += r.iterations;
    }
  }
  // Which target needs a restart, or ends off_target, is chaotic (a last-bit change in a solve
  // changes it). Over 512 seeds of 200 targets (x86-64, -O3): every target converged except in
  // baxter_right double, where 6 seeds left one off_target (1 to 6 um away, over the 1e-6
  // tolerance) and none two; 198 to 200 per seed converged in the seed attempt (mean 199.74 to
  // 199.99, sd <= 0.50, every arm and scalar), in 2.67 to 3.51 iterations on average (sd <= 0.06).
  // The mean over all targets, restarts included, is heavy-tailed (up to 7.78 with every target
  // converged, iiwa7 double; 8.41 with one off_target): the old "all 200, mean below 8" failed for
  // 6 of the 512 seeds in baxter_right double (seed 7 passed). A solver that never converges gives
  // 0 here, one that only gets there by restarts 0 from the seed, a slow one a mean over 8.
  EXPECT_GE(converged, 199);
  EXPECT_GE(from_seed, 195);
  ASSERT_GT(from_seed, 0);
  EXPECT_LT(static_cast<double>(iters_from_seed) / from_seed, 8.0);
}

TYPED_TEST(Solve, PositionModeIgnoresOrientation) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pos_m = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(99);
  for (int t = 0; t < 50; ++t) {
    auto target = target_of<Arm>(random_q<Arm>(rng));
    target.mode = cfik::TaskMode::position;
    target.X_BT.R.setZero();  // not even checked in position mode
    typename Sv::JointVector q;
    const auto r = solver.solve(target, mid_q<Arm>(), q);
    ASSERT_EQ(r.status, cfik::Status::converged) << t;
    const Eigen::Matrix4d X = independent_fk<Arm>(q);
    EXPECT_LE((X.topRightCorner<3, 1>() - target.X_BT.p.template cast<double>()).cwiseAbs().maxCoeff(),
              tol<S>() * 1.5);
    EXPECT_EQ(r.rot_err_rad, S(0));
  }
}

TYPED_TEST(Solve, DeterministicForTheSameSeed) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  Sv a, b;
  cfik::Rng rng(5);
  for (int t = 0; t < 20; ++t) {
    const auto target = target_of<Arm>(random_q<Arm>(rng));
    typename Sv::JointVector qa, qb;
    const auto ra = a.solve(target, mid_q<Arm>(), qa);
    (void)b.solve(target_of<Arm>(random_q<Arm>(rng)), mid_q<Arm>(), qb);  // different history
    const auto rb = b.solve(target, mid_q<Arm>(), qb);
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_EQ(ra.restarts, rb.restarts);
    EXPECT_EQ(qa, qb);
  }
}

TYPED_TEST(Solve, SecondaryPointTasksInTheNullSpace) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pos_m = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(31);
  int ok = 0;
  for (int t = 0; t < 40; ++t) {
    // A feasible pair: EE position and the elbow's x coordinate of one random configuration.
    const auto q_true = random_q<Arm>(rng, 0.1);
    typename Chain::template Frames<S> f;
    Chain::link_frames(q_true, f);
    cfik::Vec3<S> p_elbow;
    Chain::point(f, 1, p_elbow);
    auto target = target_of<Arm>(q_true);
    target.mode = cfik::TaskMode::position;
    target.n_tasks = 1;
    target.tasks[0].point = 1;
    target.tasks[0].direction_B = cfik::Vec3<S>::UnitX();
    target.tasks[0].target_m = p_elbow.x();
    typename Sv::JointVector q;
    const auto r = solver.solve(target, mid_q<Arm>(), q);
    if (r.status == cfik::Status::converged) {
      ++ok;
      Chain::link_frames(q, f);
      Chain::point(f, 1, p_elbow);
      EXPECT_NEAR(static_cast<double>(p_elbow.x()), static_cast<double>(target.tasks[0].target_m), 2 * tol<S>());
      // The primary task still holds (the point task lives in its null space): the end-effector
      // position by the independent DH product, per axis within the tolerance (1.5x in float for
      // the FK's rounding).
      const Eigen::Vector3d p_E = independent_fk<Arm>(q).template topRightCorner<3, 1>();
      const Eigen::Vector3d p_T = target.X_BT.p.template cast<double>();
      EXPECT_LE((p_E - p_T).cwiseAbs().maxCoeff(), (sizeof(S) == 8 ? 1.0 : 1.5) * tol<S>() + kFkAgree_m) << "try " << t;
    }
  }
  EXPECT_GE(ok, 38);
}

TEST(Table1Wrap, WrapsByWholeTurnsOrClampsToTheLimitItLeft) {
  using cfik::solver_detail::wrap_table1;
  constexpr double kPi = 3.14159265358979323846;
  // [-3.1, 3.1] (6.2 rad, less than a turn): 3.2 - 2 pi = -3.083 lands inside.
  EXPECT_NEAR(wrap_table1(3.2, -3.1, 3.1), 3.2 - 2 * kPi, 1e-15);
  EXPECT_NEAR(wrap_table1(-3.2, -3.1, 3.1), -3.2 + 2 * kPi, 1e-15);
  EXPECT_NEAR(wrap_table1(3.2 + 4 * kPi, -3.1, 3.1), 3.2 - 2 * kPi, 1e-12);  // several turns
  EXPECT_EQ(wrap_table1(2.9, -3.1, 3.1), 2.9);                               // inside: unchanged
  // [-3, 3]: 3.2 - 2 pi = -3.083 is still outside -> clamped to the limit that was left (+3).
  EXPECT_EQ(wrap_table1(3.2, -3.0, 3.0), 3.0);
  EXPECT_EQ(wrap_table1(-3.2, -3.0, 3.0), -3.0);
  // Narrow range [-0.05, 2.618] (Baxter E1): the wrapped value is still outside -> clamp to the
  // limit that was left.
  EXPECT_EQ(wrap_table1(2.7, -0.05, 2.618), 2.618);
  EXPECT_EQ(wrap_table1(-0.2, -0.05, 2.618), -0.05);
  // ... but a value a whole turn away wraps back inside.
  EXPECT_NEAR(wrap_table1(1.0 + 2 * kPi, -0.05, 2.618), 1.0, 1e-12);
  EXPECT_NEAR(wrap_table1(1.0 - 2 * kPi, -0.05, 2.618), 1.0, 1e-12);
  // Float.
  EXPECT_NEAR(wrap_table1(3.2f, -3.1f, 3.1f), 3.2f - 2.0f * 3.14159265f, 1e-6f);
}

TEST(Table1Wrap, SolveUsesTheWrapAndTrackDoesNot) {
  // iiwa7 joint 7 spans [-3.054, 3.054]: a target whose joint-7 angle sits near +3.0 from a seed
  // near -3.0 is reached by the wrap in solve, and track only clamps at the limits.
  using Chain = cfik::model::iiwa7::Chain;
  using Sv = cfik::Solver<Chain, cfik::model::iiwa7::spheres_compact::Set, double>;
  Sv::JointVector q_true;
  q_true << 0.3, 0.7, -0.2, -1.1, 0.4, 0.9, 3.0;
  const auto target = target_of<IiwaD>(q_true);
  Sv::JointVector seed = q_true;
  seed[6] = -3.0;  // 6 rad away, 0.28 rad the other way round
  Sv solver;
  Sv::JointVector q;
  const auto r = solver.solve(target, seed, q);
  ASSERT_EQ(r.status, cfik::Status::converged);
  EXPECT_EQ(r.restarts, 0);  // the seed attempt got there, through the wrap of joint 7
  EXPECT_GT(q[6], 2.5);
  EXPECT_TRUE(inside_limits(q, Chain::kQMin, Chain::kQMax));
  // track from the same seed: never jumps, moves joint 7 at most vmax dt, stays in the limits.
  Sv::JointVector q_cmd;
  const double dt = 0.01;
  const auto rt = solver.track(target, seed, dt, q_cmd);
  EXPECT_NE(rt.status, cfik::Status::invalid_input);
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(q_cmd[i] - seed[i]), Chain::kVMax[std::size_t(i)] * dt + 1e-12);
  EXPECT_TRUE(inside_limits(q_cmd, Chain::kQMin, Chain::kQMax)) << q_cmd.transpose();
}

}  // namespace
