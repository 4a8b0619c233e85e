// Solver::track: limits and velocity limits, convergence over successive control steps, and the
// behaviour with an obstacle driving straight at the arm (evading, then clear) or at a sphere
// no joint can move (hold).
#include <algorithm>
#include <array>
#include <limits>

#include <gtest/gtest.h>

#include "cfik/scene.hpp"
#include "cfik/solver/constraints.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class Track : public ::testing::Test {};
using Arms = ::testing::Types<BaxterD, BaxterF, IiwaD, IiwaF>;
TYPED_TEST_SUITE(Track, Arms);

TYPED_TEST(Track, ConvergesOverControlStepsWithinTheLimits) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pose_norm = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(3);
  const double dt = 0.01;
  int converged = 0;
  for (int t = 0; t < 20; ++t) {
    const auto q_goal = random_q<Arm>(rng, 0.1);
    typename Sv::JointVector q = q_goal;
    for (int i = 0; i < Sv::kDof; ++i) q[i] += static_cast<S>(rng.uniform(-0.3, 0.3));
    for (int i = 0; i < Sv::kDof; ++i) {
      q[i] = std::clamp(q[i], static_cast<S>(Chain::kQMin[std::size_t(i)]), static_cast<S>(Chain::kQMax[std::size_t(i)]));
    }
    const auto target = target_of<Arm>(q_goal);
    cfik::Status last = cfik::Status::hold;
    for (int step = 0; step < 300; ++step) {
      typename Sv::JointVector q_cmd;
      const auto r = solver.track(target, q, static_cast<S>(dt), q_cmd);
      ASSERT_TRUE(r.status == cfik::Status::converged || r.status == cfik::Status::off_target);
      expect_step_ok<typename Sv::JointVector, Chain>(q, q_cmd, dt);
      ASSERT_LE(r.iterations, p.track_iterations);
      q = q_cmd;
      last = r.status;
      if (last == cfik::Status::converged) break;
    }
    if (last == cfik::Status::converged) ++converged;
  }
  EXPECT_GE(converged, 19);
}

TYPED_TEST(Track, FarTargetMovesAtMostVmaxDt) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  Sv solver;
  cfik::Rng rng(4);
  for (int t = 0; t < 50; ++t) {
    const auto target = target_of<Arm>(random_q<Arm>(rng));
    const auto q = random_q<Arm>(rng);
    typename Sv::JointVector q_cmd;
    const auto r = solver.track(target, q, S(0.004), q_cmd);
    EXPECT_EQ(r.status, cfik::Status::off_target);
    expect_step_ok<typename Sv::JointVector, Chain>(q, q_cmd, 0.004);
  }
}

// A joint may arrive up to the input tolerance outside its limit (joint_limits.hpp: 1e-9 rad, or
// two ulps in float), and the command must still be within vmax dt of it, not of the limit it is
// clamped to. Every joint just outside its minimum (then its maximum), the target at the middle
// of the range so that the joints step away from the limit by the whole vmax dt.
TYPED_TEST(Track, JointJustOutsideItsLimitMovesAtMostVmaxDt) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  Sv solver;
  const double dt = 0.01;
  for (const bool at_min : {true, false}) {
    typename Sv::JointVector q_now;
    for (int i = 0; i < Sv::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double limit = at_min ? Chain::kQMin[k] : Chain::kQMax[k];
      const double tol = cfik::solver_detail::limit_tolerance<S>(limit);
      S v = static_cast<S>(at_min ? limit - 0.9 * tol : limit + 0.9 * tol);
      // Rounding to S may have gone past the tolerance: back towards the limit until inside it.
      while (std::abs(static_cast<double>(v) - limit) > tol) v = std::nextafter(v, static_cast<S>(limit));
      ASSERT_TRUE(at_min ? static_cast<double>(v) < limit : static_cast<double>(v) > limit) << i;
      q_now[i] = v;
    }
    typename Sv::JointVector q_cmd;
    const auto r = solver.track(target_of<Arm>(mid_q<Arm>()), q_now, static_cast<S>(dt), q_cmd);
    ASSERT_NE(r.status, cfik::Status::invalid_input) << "the input tolerance, not the test, is off";
    expect_step_ok<typename Sv::JointVector, Chain>(q_now, q_cmd, dt);
    int full_steps = 0;  // joints that moved away from the limit by (nearly) the whole vmax dt
    for (int i = 0; i < Sv::kDof; ++i) {
      const double moved = (static_cast<double>(q_cmd[i]) - static_cast<double>(q_now[i])) * (at_min ? 1 : -1);
      if (moved > 0.999 * Chain::kVMax[static_cast<std::size_t>(i)] * static_cast<double>(static_cast<S>(dt))) ++full_steps;
    }
    EXPECT_GT(full_steps, 0) << "no joint stepped away by vmax dt: the case does not test the bound";
  }
}

// A joint standing at exactly +-v_max dt (as S) has its velocity box end at 0. In float the
// box used to be rounded inwards by "nextafter until inside" from the float product, which from
// 0 walked ~8e8 subnormals: this test took 56 s for IiwaF on the old code and milliseconds now.
// The cost is not asserted (no test asserts time); it is bounded by construction, a loop of
// kBoxRoundingSteps. What is asserted is that the fixed-step rounding still gives a box inside
// the bound at exactly these inputs: every joint at +-S(v_max) S(dt) and a few ulps either
// side, at 100 Hz and 1 kHz, each call within v_max dt of q_now and inside the limits.
TYPED_TEST(Track, JointAtVmaxDtFromZeroIsBoundedInFloat) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  Sv solver;
  const auto target = target_of<Arm>(mid_q<Arm>());
  for (const double dt : {0.01, 0.001}) {
    for (int i = 0; i < Sv::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      for (const double sign : {1.0, -1.0}) {
        S v = static_cast<S>(sign) * static_cast<S>(Chain::kVMax[k]) * static_cast<S>(dt);
        for (int u = 0; u < 3; ++u) v = std::nextafter(v, -std::numeric_limits<S>::infinity());
        for (int u = 0; u < 7; ++u, v = std::nextafter(v, std::numeric_limits<S>::infinity())) {
          typename Sv::JointVector q_now = mid_q<Arm>();
          q_now[i] = v;
          typename Sv::JointVector q_cmd;
          const auto r = solver.track(target, q_now, static_cast<S>(dt), q_cmd);
          ASSERT_NE(r.status, cfik::Status::invalid_input) << "joint " << i << " at " << v;
          expect_step_ok<typename Sv::JointVector, Chain>(q_now, q_cmd, dt);
        }
      }
    }
  }
}

TYPED_TEST(Track, AtTheTargetHoldsStill) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  cfik::SolverParams<S> p;
  p.eps_pose_norm = static_cast<S>(tol<S>());
  Sv solver(p);
  cfik::Rng rng(8);
  const auto q = random_q<Arm>(rng, 0.1);
  typename Sv::JointVector q_cmd;
  const auto r = solver.track(target_of<Arm>(q), q, S(0.01), q_cmd);
  EXPECT_EQ(r.status, cfik::Status::converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(q_cmd, q);
}

// Whether the segment p + s u, s in [0, length], comes within radius + extra of a robot sphere
// that no joint can move away at q: every joint alone moves its centre by less than 1 mm per rad
// (finite differences of 1e-3 rad, independent of the solver's Jacobians and speed bounds).
template <class Arm, class Q, class C>
bool path_meets_a_fixed_sphere(const Q& q, const C& c0, const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                               double length, double extra) {
  using Spheres = typename Arm::Spheres;
  std::array<double, Spheres::kSpheres> moved{};  // max over joints of |centre shift| (m)
  for (int j = 0; j < Q::RowsAtCompileTime; ++j) {
    Q qp = q;
    qp[j] += static_cast<typename Q::Scalar>(1e-3);
    const auto c = centres_of<Arm>(qp);
    for (int k = 0; k < Spheres::kSpheres; ++k) {
      moved[static_cast<std::size_t>(k)] = std::max(moved[static_cast<std::size_t>(k)], (c.col(k) - c0.col(k)).norm());
    }
  }
  for (int k = 0; k < Spheres::kSpheres; ++k) {
    if (!(moved[static_cast<std::size_t>(k)] < 1e-3 * 1e-3)) continue;
    const double s = std::clamp((c0.col(k) - p).dot(u), 0.0, length);
    if ((p + s * u - c0.col(k)).norm() < Spheres::kRadius[static_cast<std::size_t>(k)] + extra) return true;
  }
  return false;
}

// Near an obstacle (a pair within the avoidance band) one iteration's end-effector task step is
// scaled to track_task_fraction of vmax dt; away from obstacles it is not. One iteration, no
// second pass, a far target: the free step takes some joint the whole vmax dt. A still sphere
// then sits 1 cm behind the tip sphere, against its motion (psi = -gap / tau, inside the band):
// the step keeps its direction, the row is met (the tip moves away), and the largest joint
// fraction is track_task_fraction. The same sphere 0.5 m away changes nothing.
TYPED_TEST(Track, NearAnObstacleTheTaskStepIsShort) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  using Q = typename Sv::JointVector;
  cfik::SolverParams<S> p;
  p.track_iterations = 1;
  p.track_fallback_iterations = 0;
  Sv solver(p);
  const double dt = 0.01;
  const double tol = sizeof(S) == 8 ? 1e-9 : 2e-4;
  const auto fraction_of_box = [&](const Q& q, const Q& q_cmd) {
    double f = 0.0;
    for (int j = 0; j < Chain::kDof; ++j) {
      const double cap = Chain::kVMax[static_cast<std::size_t>(j)] * static_cast<double>(static_cast<S>(dt));
      f = std::max(f, std::abs(static_cast<double>(q_cmd[j]) - static_cast<double>(q[j])) / cap);
    }
    return f;
  };
  cfik::Rng rng(5);
  int checked = 0;
  for (int t = 0; t < 40 && checked < 5; ++t) {
    const Q q = random_q<Arm>(rng, 0.2);
    const auto target = target_of<Arm>(random_q<Arm>(rng, 0.2));
    Q q_free;
    ASSERT_EQ(solver.track(target, q, static_cast<S>(dt), q_free).status, cfik::Status::off_target);
    if (fraction_of_box(q, q_free) < 0.999) continue;  // the step must be longer than the fraction
    const int m = Spheres::kSpheres - 1;
    const auto c_all = centres_of<Arm>(q);
    const Eigen::Vector3d c0 = c_all.col(m);
    const Eigen::Vector3d d = centres_of<Arm>(q_free).col(m) - c0;
    if (d.norm() < 1e-4) continue;
    const double r_A = 0.02, r_m = Spheres::kRadius[static_cast<std::size_t>(m)];
    // The obstacle's centre `gap` behind the tip sphere's surface, against its motion.
    const auto behind_tip = [&](double gap) -> Eigen::Vector3d { return c0 - d.normalized() * (r_m + r_A + gap); };
    // No other sphere touching it or within 5 mm (iiwa7's spheres overlap the tip's), so that
    // holding is clear and the call ends off_target.
    const Eigen::Vector3d p_near = behind_tip(0.01);
    bool others_clear = true;
    for (int k = 0; k < m; ++k) {
      others_clear = others_clear && (c_all.col(k) - p_near).norm() - Spheres::kRadius[static_cast<std::size_t>(k)] - r_A > 0.005;
    }
    if (!others_clear) continue;
    for (const double gap : {0.01, 0.5}) {
      const auto scene = one_sphere_scene<S>(behind_tip(gap), Eigen::Vector3d::Zero(), r_A);
      Q q_cmd;
      const auto r = solver.track(target, q, scene, static_cast<S>(dt), q_cmd);
      ASSERT_EQ(r.status, cfik::Status::off_target) << "gap " << gap;
      const Eigen::Matrix<double, Chain::kDof, 1> dq = (q_cmd - q).template cast<double>();
      const Eigen::Matrix<double, Chain::kDof, 1> dq_free = (q_free - q).template cast<double>();
      EXPECT_GT(dq.normalized().dot(dq_free.normalized()), 1.0 - tol) << "gap " << gap << ": the direction is the task's";
      const double expected = gap < 0.1 ? static_cast<double>(p.track_task_fraction) : fraction_of_box(q, q_free);
      EXPECT_NEAR(fraction_of_box(q, q_cmd), expected, tol) << "gap " << gap;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5) << "too few set-ups with a step that fills the box";
}

TYPED_TEST(Track, ObstacleDrivingStraightAtTheArm) {
  // An obstacle aimed at the sphere second from the tip, 0.9 m away at 0.3 m/s, until it reaches
  // where that sphere started. Every step: converged / off_target leave no overlap at the end of
  // the step (the obstacle moved on by v dt); evading lowers the worst psi against holding;
  // hold returns q_now; a predicted collision is never answered by hold while evasion exists
  // (the first predicted step). Set-ups whose obstacle path, extrapolated over tau, passes
  // within reach of a sphere no joint moves (iiwa7's base spheres) are drawn again: there hold
  // is the right answer (TrackHold.HoldsWhenNoJointCanLowerPsi). Over 64 other seeds (2026-12-17)
  // iiwa7 held at the first predicted step in 10 (double) and 11 (float) of them; with the
  // redraw in 0 (double) and 2 (float), those 2 from the DLS damping (dls.hpp); now 0 of 64.
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  cfik::SolverParams<S> p;
  p.margin_m = S(0.05);
  Sv solver(p);
  cfik::Rng rng(12);
  const double dt = 0.01, r_A = 0.08, speed = 0.3;
  const double margin = 0.05, reach_m = 0.9 + speed * static_cast<double>(p.tau_s);
  constexpr int kRuns = 6;
  int evading_seen = 0, first_predicted_ok = 0, runs = 0, clean_runs = 0;
  for (int t = 0; runs < kRuns && t < 20 * kRuns; ++t) {
    auto q = random_q<Arm>(rng, 0.2);
    const auto target = target_of<Arm>(q);  // keep the current pose if possible
    const int m = Spheres::kSpheres - 2;
    const auto c0 = centres_of<Arm>(q);
    const Eigen::Vector3d p_m = c0.col(m);
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    Eigen::Vector3d p_A = p_m + dir * 0.9;
    const Eigen::Vector3d v_A = -dir * speed;
    if (path_meets_a_fixed_sphere<Arm>(q, c0, p_A, -dir, reach_m, r_A + margin)) continue;
    // The brute-force check below takes the centres from the independent DH product: it must
    // put them where the generated FK does (a wrong link index or offset, centimetres, fails
    // here; the two differ by a few nm from the generated code's rounded constants).
    ASSERT_LT((independent_centres<Arm>(q) - c0).cwiseAbs().maxCoeff(), kFkAgree_m);
    bool predicted = false, brute_predicted = false, hit = false;
    ++runs;
    for (int step = 0; step < static_cast<int>(0.9 / speed / dt); ++step) {
      const auto scene = one_sphere_scene<S>(p_A, v_A, r_A);
      typename Sv::JointVector q_cmd;
      const auto r = solver.track(target, q, scene, static_cast<S>(dt), q_cmd);
      ASSERT_NE(r.status, cfik::Status::invalid_input);
      expect_step_ok<typename Sv::JointVector, Chain>(q, q_cmd, dt);
      const double psi_hold = hold_psi<Arm>(q, scene, dt, 0.05);
      if (psi_hold > 0 && !predicted) {
        predicted = true;
        if (r.status != cfik::Status::hold) ++first_predicted_ok;
      }
      const Eigen::Vector3d p_A_next = p_A + v_A * dt;
      const auto c = independent_centres<Arm>(q_cmd);
      const double psi_cmd = step_psi<Arm>(q, q_cmd, scene, dt, 0.05);
      ASSERT_NO_FATAL_FAILURE(expect_single_sphere_step<Arm>(r, q, q_cmd, c, p_A_next, r_A, psi_hold, psi_cmd)) << "step " << step;
      // The same step judged without psi: the exact closest approach over tau.
      expect_step_over_tau<Arm>(r.status, q, q_cmd, dt, p_A, v_A, r_A, static_cast<double>(p.tau_s), margin, psi_hold);
      if (worst_gap_over_tau<Arm>(q, q, dt, p_A, v_A, r_A, static_cast<double>(p.tau_s), margin) < 0) brute_predicted = true;
      if (r.status == cfik::Status::evading) ++evading_seen;
      for (int k = 0; k < Spheres::kSpheres; ++k) {
        if ((c.col(k) - p_A_next).norm() <= Spheres::kRadius[std::size_t(k)] + r_A) hit = true;
      }
      q = q_cmd;
      p_A = p_A_next;
    }
    EXPECT_TRUE(predicted);
    EXPECT_TRUE(brute_predicted) << "holding never came within the margin over tau: nothing to evade";
    if (!hit) ++clean_runs;
  }
  ASSERT_EQ(runs, kRuns);
  EXPECT_EQ(first_predicted_ok, runs);
  this->RecordProperty("evading_steps", evading_seen);
  // The evading checks ran (155 to 257 evading steps per arm and scalar, 2026-12-24).
  EXPECT_GT(evading_seen, 0) << "no evading step: its checks saw nothing";
  // Velocity obstacles with a 5 cm margin: the arm gets out of the way in most runs (an obstacle
  // that keeps coming can corner the arm; docs/solver.md, open issues).
  EXPECT_GE(clean_runs, runs / 2);
}

TYPED_TEST(Track, EvadesFromInsideTheMarginOfAStaticSphere) {
  // The arm's hand sphere sits inside the 5 cm margin of a static sphere (1 cm gap, not
  // touching) while an obstacle drives straight at it from the other side. Getting out of the
  // way means moving into that margin: an evading step may use the margin of what it does not
  // touch, never touch it (docs/solver.md). Before, "no contact worse than holding" counted the
  // margin, every evasive step looked worse, and the arm held until it was hit.
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  cfik::SolverParams<S> p;
  p.margin_m = S(0.05);
  Sv solver(p);
  cfik::Rng rng(21);
  const double dt = 0.01, r_A = 0.08, speed = 0.3, r_S = 0.1, gap0 = 0.01;
  const int m = Spheres::kSpheres - 1;
  int runs = 0, clean_runs = 0, holds = 0, evading = 0;  // clean: the moving obstacle never touches
  for (int t = 0; runs < cfik_test::kEvadeRuns && t < 40 * cfik_test::kEvadeRuns; ++t) {
    auto q = random_q<Arm>(rng, 0.2);
    const auto c0 = centres_of<Arm>(q);
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const Eigen::Vector3d p_S = c0.col(m) - dir * (Spheres::kRadius[std::size_t(m)] + r_S + gap0);
    // Only set-ups where no other arm sphere touches or shares the static sphere's margin.
    bool usable = true;
    for (int k = 0; k < Spheres::kSpheres; ++k) {
      if (k != m && (c0.col(k) - p_S).norm() <= Spheres::kRadius[std::size_t(k)] + r_S + 0.05) usable = false;
    }
    if (!usable) continue;
    ++runs;
    const auto target = target_of<Arm>(q);
    Eigen::Vector3d p_A = c0.col(m) + dir * 0.9;
    const Eigen::Vector3d v_A = -dir * speed;
    bool hit = false;
    for (int step = 0; step < static_cast<int>(0.9 / speed / dt); ++step) {
      cfik::Scene<S> scene;
      cfik::SphereObstacle<S> moving, fixed;
      moving.p_B = p_A.cast<S>();
      moving.v_B = v_A.cast<S>();
      moving.radius_m = static_cast<S>(r_A);
      fixed.p_B = p_S.cast<S>();
      fixed.radius_m = static_cast<S>(r_S);
      ASSERT_EQ(scene.add_sphere(moving), cfik::AddResult::ok);
      ASSERT_EQ(scene.add_sphere(fixed), cfik::AddResult::ok);
      typename Sv::JointVector q_cmd;
      const auto r = solver.track(target, q, scene, static_cast<S>(dt), q_cmd);
      ASSERT_NE(r.status, cfik::Status::invalid_input);
      expect_step_ok<typename Sv::JointVector, Chain>(q, q_cmd, dt);
      holds += r.status == cfik::Status::hold ? 1 : 0;
      evading += r.status == cfik::Status::evading ? 1 : 0;
      // Never into the static sphere itself: brute force over the straight segment of every
      // robot sphere (the solver's motion model).
      const auto ca = independent_centres<Arm>(q), cb = independent_centres<Arm>(q_cmd);
      for (int k = 0; k < Spheres::kSpheres; ++k) {
        for (int j = 0; j <= 50; ++j) {
          const Eigen::Vector3d pk = ca.col(k) + (cb.col(k) - ca.col(k)) * (j / 50.0);
          ASSERT_GT((pk - p_S).norm(), Spheres::kRadius[std::size_t(k)] + r_S - (sizeof(S) == 8 ? 1e-9 : 1e-5) - kFkAgree_m)
              << "run " << runs << " step " << step << " sphere " << k << " status " << cfik::to_string(r.status);
        }
      }
      for (int k = 0; k < Spheres::kSpheres; ++k) {
        if ((cb.col(k) - (p_A + v_A * dt)).norm() <= Spheres::kRadius[std::size_t(k)] + r_A) hit = true;
      }
      q = q_cmd;
      p_A += v_A * dt;
    }
    if (!hit) ++clean_runs;
  }
  ASSERT_EQ(runs, cfik_test::kEvadeRuns);
  this->RecordProperty("clean_runs", clean_runs);
  this->RecordProperty("holds", holds);
  this->RecordProperty("evading_steps", evading);
  // The obstacle keeps coming and can corner the arm against the static sphere, so not every run
  // is clean, and which runs are clean is chaotic: a change in the last bit of a solve (another
  // Cholesky, FMA contraction on aarch64, -O1) changes it. Twelve runs were too few: over 16
  // seeds of 12 runs, Baxter got 1 to 9 clean runs (before and after the change from Eigen's LLT
  // to solver/cholesky.hpp alike), and the one seed this test used went from 5 to 1. Over 8 seeds
  // of 48 runs (x86-64, -O2): Baxter 12 to 25 clean (mean 19 to 20 in double, 18 to 19 in float),
  // iiwa7 24 to 34 (mean 28 to 30), so at least 8 of 48 is more than 3 standard deviations from
  // every mean; with 24 runs (sanitizers, qemu-user), at least 2 of 24 likewise. The count
  // catches an arm that no longer evades (one that only holds is hit in every run: the obstacle
  // drives straight at its hand sphere); it does not separate the old and new margin rules: the
  // sweep does (docs/sweep.md). What must hold every step is the brute-force check above: the
  // margin may be used, the static sphere never touched.
  EXPECT_GE(clean_runs, cfik_test::kEvadeCleanMin);
}

TEST(TrackHold, HoldsWhenNoJointCanLowerPsi) {
  // iiwa7's sphere B is fixed to the base (link 0): an obstacle heading at it keeps psi > 0
  // whatever the joints do, so no step lowers the worst psi: hold, q_cmd = q_now.
  using Chain = cfik::model::iiwa7::Chain;
  using Spheres = cfik::model::iiwa7::spheres_compact::Set;
  using Sv = cfik::Solver<Chain, Spheres, double>;
  Sv solver;
  Sv::JointVector q;
  q << 0.2, 0.5, 0.1, -1.2, 0.3, 0.8, 0.0;
  auto target = target_of<IiwaD>(q);
  target.X_BT.p.x() += 0.2;  // somewhere else: the arm would like to move
  cfik::Scene<double> scene;
  cfik::SphereObstacle<double> o;
  o.p_B = Eigen::Vector3d(-0.8, 0.0, 0.08);  // level with the base sphere, behind the arm
  o.v_B = Eigen::Vector3d(0.5, 0.0, 0.0);
  o.radius_m = 0.1;
  ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  Sv::JointVector q_cmd;
  const auto r = solver.track(target, q, scene, 0.01, q_cmd);
  EXPECT_EQ(r.status, cfik::Status::hold);
  EXPECT_EQ(q_cmd, q);
  EXPECT_GT(r.max_psi, 0.0);
}

namespace {

// A 0.6 x 0.6 x 0.1 m slab 10 cm below iiwa7's hand, the target 0.5 m straight down through it
// (position mode): 300 track steps at 100 Hz, in the scalar of Arm (IiwaD, IiwaF), with the
// solver parameters p (the default unless given); with told_previous, each call is told the one
// before (TrackPrevious, as the control loop tells it), so the default warm start is in play.
// Returns the hand's smallest gap to the slab, the status counts and the most iterations of a
// call; fails the test if any sphere ever enters the slab (brute-force signed distance at 8
// configurations along each step's joint-space segment and at its end) or a command leaves the
// limits or vmax dt.
struct SlabRun {
  double gap0_m = 0.0, hand_gap_min_m = 0.0;
  int counts[5] = {};
  int max_iterations = 0;
};
template <class Arm>
SlabRun run_toward_slab(const cfik::SolverParams<typename Arm::S>& p = {}, bool told_previous = false) {
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  SlabRun out;
  Sv solver(p);
  typename Sv::JointVector q;
  q << S(0.0), S(0.6), S(0.0), S(-1.2), S(0.0), S(0.9), S(0.0);
  const auto c0 = centres_of<Arm>(q);
  auto target = target_of<Arm>(q);
  target.mode = cfik::TaskMode::position;
  target.X_BT.p.z() -= S(0.5);  // straight down through the box
  cfik::Scene<S> scene;
  cfik::BoxObstacle<S> b;
  b.X_BO.p = Eigen::Vector3d(c0.col(6) - Eigen::Vector3d(0, 0, 0.055 + 0.1 + 0.05)).template cast<S>();
  b.half_extents_m = Eigen::Matrix<S, 3, 1>(S(0.3), S(0.3), S(0.05));
  EXPECT_EQ(scene.add_box(b), cfik::AddResult::ok);
  const Eigen::Vector3d box_p = b.X_BO.p.template cast<double>();
  const Eigen::Vector3d box_h = b.half_extents_m.template cast<double>();
  auto box_sd = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d d = (x - box_p).cwiseAbs() - box_h;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
  };
  constexpr int kHand = 6;  // sphere T, the one above the box
  out.gap0_m = box_sd(c0.col(kHand)) - Spheres::kRadius[kHand];  // 0.1 m
  out.hand_gap_min_m = out.gap0_m;
  typename Sv::Previous prev;  // none before the first step
  for (int step = 0; step < 300; ++step) {
    typename Sv::JointVector q_cmd;
    const auto r = told_previous ? solver.track(target, q, scene, S(0.01), prev, q_cmd)
                                 : solver.track(target, q, scene, S(0.01), q_cmd);
    prev.q_now = q;
    prev.q_cmd = q_cmd;
    prev.status = r.status;
    EXPECT_NE(r.status, cfik::Status::invalid_input);
    EXPECT_NE(r.status, cfik::Status::converged);
    ++out.counts[static_cast<int>(r.status)];
    out.max_iterations = std::max(out.max_iterations, r.iterations);
    expect_step_ok<typename Sv::JointVector, Chain>(q, q_cmd, 0.01);
    for (int k8 = 1; k8 <= 8; ++k8) {
      const typename Sv::JointVector q_s = q + (S(k8) / S(8)) * (q_cmd - q);
      const auto c = independent_centres<Arm>(q_s);
      for (int k = 0; k < Spheres::kSpheres; ++k) {
        EXPECT_GT(box_sd(c.col(k)), Spheres::kRadius[std::size_t(k)] - kFkAgree_m) << "step " << step << " sphere " << k << " at " << k8 << "/8";
      }
    }
    q = q_cmd;
    const auto c = independent_centres<Arm>(q);
    out.hand_gap_min_m = std::min(out.hand_gap_min_m, box_sd(c.col(kHand)) - Spheres::kRadius[kHand]);
  }
  std::printf("[ info     ] hand gap %.4g -> %.7g m; off_target %d, evading %d, hold %d; at most %d iterations a call\n",
              out.gap0_m, out.hand_gap_min_m, out.counts[1], out.counts[2], out.counts[3], out.max_iterations);
  return out;
}

}  // namespace

TEST(TrackStatic, NeverEntersABoxOnTheWayToTheTarget) {
  // A box between the hand and a target: the arm never overlaps it (run_toward_slab checks every
  // step) and never reports the unreachable target converged.
  const SlabRun r = run_toward_slab<IiwaD>();
  EXPECT_EQ(r.counts[static_cast<int>(cfik::Status::converged)], 0);
}

// The arm must really go for the target, toward the slab, by collision-free steps (an arm that
// only held would pass the test above). Until 2026-12-24 it did not: the first Newton step from
// q_now moves the hand at about 1.6 m/s, whose swept path over tau = 2 s crosses the whole slab,
// where the static psi (r - min sd) / tau saturates at (r + half thickness) / tau and has no
// gradient; neither pass pulled the step back, and the arm held 10 cm above the slab
// (off_target, zero motion, every call, 16 iterations each). Fixed by the line search of the
// second pass (docs/solver.md, "The second pass"), which needs no gradient.
// How close a correct solver can get: the velocity obstacle lets the gap g close at most at
// g / tau, so over the 3 s here g >= 0.1 exp(-3 / 2) = 0.022 m, more with the clearance the
// solver keeps below the boundary. Half the initial gap is within reach of a solver that moves
// at two thirds of what is allowed.
void expect_halves_the_gap(const SlabRun& r) {
  EXPECT_LT(r.hand_gap_min_m, 0.5 * r.gap0_m) << "the hand stayed " << r.hand_gap_min_m << " m above the box";
  EXPECT_GE(r.counts[static_cast<int>(cfik::Status::off_target)], 270)
      << "hold " << r.counts[static_cast<int>(cfik::Status::hold)] << " evading " << r.counts[static_cast<int>(cfik::Status::evading)];
}
template <class Arm>
void expect_approaches_slab(bool told_previous = false) {
  const SlabRun r = run_toward_slab<Arm>({}, told_previous);
  expect_halves_the_gap(r);
  // The second pass is a line search here (holding is clear) and stops near the velocity
  // obstacle's boundary: a blocked step does not spend the whole budget (8 + 8).
  EXPECT_LT(r.max_iterations, 16);
}

TEST(TrackStatic, ApproachesASlabBelowTheHand) { expect_approaches_slab<IiwaD>(); }
TEST(TrackStatic, ApproachesASlabBelowTheHandInFloat) { expect_approaches_slab<IiwaF>(); }
// As the control loop calls it: the line search's far end is then the warm iterate plus a Newton
// step from there.
TEST(TrackStatic, ApproachesASlabBelowTheHandToldThePrevious) { expect_approaches_slab<IiwaD>(true); }

// The same approach with a second pass of 3 evaluations (track_fallback_iterations: 3): the line
// search must find collision-free parts of the step in 3 tries often enough to halve the gap
// (run_toward_slab checks every step against the slab). It does since it closes its
// bracket with the first pass's first Newton iterate (whose psi is known, so no evaluation is
// spent on the full step again) and keeps regula falsi from landing inside the velocity
// obstacle every time (the Illinois rule; docs/solver.md, "The bracket from the first pass").
// Before that, the gap stayed at 0.1 m at 8 + 3 (and 4 + 3; checked in double). Not told the
// previous call: with the warm start, 3 tries close the gap only to 0.096 m (docs/solver.md).
template <class Arm>
void expect_approaches_slab_in_three_tries() {
  cfik::SolverParams<typename Arm::S> p;
  p.track_fallback_iterations = 3;
  expect_halves_the_gap(run_toward_slab<Arm>(p));
}

TEST(TrackStatic, ApproachesASlabWithThreeLineSearchTries) { expect_approaches_slab_in_three_tries<IiwaD>(); }
TEST(TrackStatic, ApproachesASlabWithThreeLineSearchTriesInFloat) { expect_approaches_slab_in_three_tries<IiwaF>(); }

// A sphere already inside a box, and a moving sphere obstacle that makes holding a predicted
// collision, so that track may evade: an evading step must not push any sphere deeper into the
// box (holding keeps that penetration as it is). Brute-force box signed distance, random cases.
TEST(TrackStatic, AnEvadingStepNeverPushesDeeperIntoABox) {
  using Chain = cfik::model::iiwa7::Chain;
  using Spheres = cfik::model::iiwa7::spheres_compact::Set;
  using Sv = cfik::Solver<Chain, Spheres, double>;
  const auto box_gap = [](const Eigen::Vector3d& p, const cfik::BoxObstacle<double>& b, double r) {
    const Eigen::Vector3d d = (b.X_BO.R.transpose() * (p - b.X_BO.p)).cwiseAbs() - b.half_extents_m;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0) - r;
  };
  cfik::Rng rng(5);
  int evading = 0, penetrating = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Sv::JointVector q;
    for (int i = 0; i < Chain::kDof; ++i) {
      const auto u = std::size_t(i);
      q[i] = rng.uniform(0.8 * Chain::kQMin[u], 0.8 * Chain::kQMax[u]);
    }
    const auto c = centres_of<IiwaD>(q);
    const int m = 2 + int(rng.uniform(0.0, 4.999));
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    cfik::Scene<double> scene;
    cfik::BoxObstacle<double> b;
    b.half_extents_m = Eigen::Vector3d(0.3, 0.3, 0.05);
    b.X_BO.R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
    b.X_BO.p = c.col(m) + dir * (Spheres::kRadius[std::size_t(m)] - rng.uniform(0.001, 0.03) + 0.05);
    ASSERT_EQ(scene.add_box(b), cfik::AddResult::ok);
    cfik::SphereObstacle<double> o;
    o.radius_m = 0.1;
    o.p_B = c.col(m) - dir * (Spheres::kRadius[std::size_t(m)] + 0.1 + rng.uniform(-0.02, 0.1));
    o.v_B = dir * rng.uniform(0.2, 1.5);
    ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
    Sv solver;
    Sv::JointVector q_cmd;
    const auto r = solver.track(target_of<IiwaD>(q), q, scene, 0.01, q_cmd);
    if (r.status != cfik::Status::evading) continue;
    ++evading;
    const auto c0 = independent_centres<IiwaD>(q), c1 = independent_centres<IiwaD>(q_cmd);
    for (int k = 0; k < Spheres::kSpheres; ++k) {
      const double rk = Spheres::kRadius[std::size_t(k)];
      const double g0 = box_gap(c0.col(k), b, rk);
      if (g0 >= 0.0) continue;
      ++penetrating;
      // Anywhere along the step (the centres move on a line between the two evaluations).
      for (int i = 1; i <= 64; ++i) {
        const double s = i / 64.0;
        EXPECT_GE(box_gap((1.0 - s) * c0.col(k) + s * c1.col(k), b, rk), g0 - 1e-9 - 2 * kFkAgree_m)
            << "trial " << trial << " sphere " << k << " at s = " << s;
      }
    }
  }
  // The cases really exercise the rule.
  EXPECT_GT(evading, 20);
  EXPECT_GT(penetrating, 20);
  RecordProperty("evading_steps", evading);
}

// The distance to a convex shape is convex along a line, so a step can go deeper between the
// samples an earlier check looked at (the middle and the end) and come back: a sphere sliding
// past a box's edge, and one passing a cylinder's side (from a review; both were "not worse").
TEST(TrackStatic, AnEvadingStepThatDipsDeeperMidStepIsWorseThanHolding) {
  using M1 = Eigen::Matrix<double, 3, 1>;
  const std::array<double, 1> r_box = {0.05}, r_cyl = {0.1};
  cfik::Scene<double> boxes;
  cfik::BoxObstacle<double> b;
  b.half_extents_m = Eigen::Vector3d(1, 1, 1);
  ASSERT_EQ(boxes.add_box(b), cfik::AddResult::ok);
  // Gap -0.15 at the start and the middle, -0.146 at the end, -0.151333 at s = 1/3.
  const M1 p0_box(0.9, 0.896, 0.0), p1_box(0.896, 0.904, 0.0);
  EXPECT_TRUE((cfik::swept_contact_worse_than_hold<double, 1>(p0_box, p1_box, r_box, boxes, 0.01, 0.0, -1)));
  // Straight out of the box: never deeper, not worse.
  EXPECT_FALSE((cfik::swept_contact_worse_than_hold<double, 1>(p0_box, M1(0.91, 0.896, 0.0), r_box, boxes, 0.01, 0.0, -1)));
  cfik::Scene<double> cylinders;
  cfik::CylinderObstacle<double> c;
  c.radius_m = 0.1;
  c.half_length_m = 1.0;
  ASSERT_EQ(cylinders.add_cylinder(c), cfik::AddResult::ok);
  // Gap -0.0099836 at the start and the middle, -0.01 at y = 0 (s = 1/4), -0.00985 at the end.
  const M1 p0_cyl(0.19, -0.0025, 0.0), p1_cyl(0.19, 0.0075, 0.0);
  EXPECT_TRUE((cfik::swept_contact_worse_than_hold<double, 1>(p0_cyl, p1_cyl, r_cyl, cylinders, 0.01, 0.0, -1)));
  EXPECT_FALSE((cfik::swept_contact_worse_than_hold<double, 1>(p0_cyl, M1(0.2, -0.0025, 0.0), r_cyl, cylinders, 0.01, 0.0, -1)));
}

// A psi that is not a number must count as a collision, never as clear: every caller reads
// clear as !(psi > 0), which NaN passes. Here a denormal dt (which the solver's input check
// refuses, so the constraints are called directly) turns the sphere velocities into 0 * inf.
TEST(TrackStatic, APsiThatOverflowsCountsAsACollision) {
  using Chain = cfik::model::iiwa7::Chain;
  using Spheres = cfik::model::iiwa7::spheres_compact::Set;
  struct OneSphere {
    cfik::SphereObstacle<double> o;
    int sphere_count() const { return 1; }
    int box_count() const { return 0; }
    int cylinder_count() const { return 0; }
    const cfik::SphereObstacle<double>& sphere(int) const { return o; }
    const cfik::BoxObstacle<double>& box(int) const { static cfik::BoxObstacle<double> b; return b; }
    const cfik::CylinderObstacle<double>& cylinder(int) const { static cfik::CylinderObstacle<double> c; return c; }
  };
  Eigen::Matrix<double, 7, 1> q;
  q << 0.0, 0.6, 0.0, -1.2, 0.0, 0.9, 0.0;
  const auto c = centres_of<IiwaD>(q);
  OneSphere scene;
  scene.o.radius_m = 0.1;
  scene.o.p_B = c.col(6) + Eigen::Vector3d(0.3, 0, 0);
  cfik::ConstraintConfig<double> cfg;
  cfg.dt_s = std::numeric_limits<double>::denorm_min();
  Eigen::Matrix<double, 7, 1> grad;
  const auto ev = cfik::constraint_gradient<Chain, Spheres>(q, q, scene, cfg, grad);
  EXPECT_GE(ev.in_region, 1);
  EXPECT_TRUE(ev.psi_max > 0.0) << ev.psi_max;
}

// The neighbour region counts margin_m like psi does: with a region (nr_factor r_m) smaller than
// the margin, a sphere 3.5 cm from an obstacle, inside a 5 cm margin, is still a constraint.
TEST(TrackStatic, TheNeighbourRegionCountsTheMargin) {
  using Chain = cfik::model::iiwa7::Chain;
  using Spheres = cfik::model::iiwa7::spheres_compact::Set;
  using Sv = cfik::Solver<Chain, Spheres, double>;
  Sv::JointVector q;
  for (int i = 0; i < Chain::kDof; ++i) q[i] = 0.5 * (Chain::kQMin[std::size_t(i)] + Chain::kQMax[std::size_t(i)]);
  const auto c = centres_of<IiwaD>(q);
  cfik::Scene<double> scene;
  cfik::SphereObstacle<double> o;
  o.radius_m = 0.05;
  o.p_B = c.col(6) + Eigen::Vector3d(0, 0, Spheres::kRadius[6] + o.radius_m + 0.035);
  ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  for (const double nr : {5.0, 0.5}) {
    cfik::SolverParams<double> p;
    p.margin_m = 0.05;
    p.nr_factor = nr;
    // nr_factor 0.5: a region of 0.5 r_m = 2.75 cm, smaller than the margin.
    Sv solver(p);
    Sv::JointVector q_out;
    const auto r = solver.solve(target_of<IiwaD>(q), q, scene, q_out);
    EXPECT_GE(r.pairs_in_region, 1) << "nr_factor " << nr;
    // Independent: the distance at the answer against the margin. Either the solver moved the
    // sphere out of the margin, or it did not call the answer converged.
    const double gap = (independent_centres<IiwaD>(q_out).col(6) - o.p_B).norm() - Spheres::kRadius[6] - o.radius_m;
    if (r.status == cfik::Status::converged) {
      EXPECT_GE(gap, p.margin_m - 1e-9 - kFkAgree_m) << "nr_factor " << nr;
    } else {
      EXPECT_EQ(r.status, cfik::Status::off_target) << "nr_factor " << nr;
    }
  }
}

}  // namespace
