// Solver::track told the previous call (TrackPrevious, SolverParams::track_warm_start):
// - when the warm start does not apply (off, a hold / invalid_input / converged-after-a-miss
//   previous, a non-finite previous, an arm that did not carry out the previous command) the
//   call is bit-identical to one without the previous;
// - when it applies, the first iterate is the previous step's motion, checked against that
//   motion computed here (q_now + beta (q_cmd' - q_now') clamped into the velocity box);
// - with an obstacle driving at the arm, every safety property of track still holds
//   (brute-force sphere geometry, as Track.ObstacleDrivingStraightAtTheArm);
// - bad warm-start parameters are invalid_input.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cfik/scene.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class WarmStart : public ::testing::Test {};
using WarmArms = ::testing::Types<BaxterD, BaxterF, IiwaD, IiwaF>;
TYPED_TEST_SUITE(WarmStart, WarmArms);

template <class R>
bool same_call(const R& a, const R& b) {
  return a.status == b.status && a.iterations == b.iterations;
}

// One sphere 0.25 - 0.1 t_s m from the tip sphere of q (the current configuration, so it stays
// near the moving arm), moving towards it at 0.1 m/s: close enough for the avoidance rows, far
// enough that most steps move.
template <class Arm, class Q>
cfik::Scene<typename Arm::S> drifting_sphere(const Q& q, double t_s) {
  const Eigen::Vector3d tip = centres_of<Arm>(q).col(Arm::Spheres::kSpheres - 1);
  const Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  return one_sphere_scene<typename Arm::S>(tip + dir * (0.25 - 0.1 * t_s), -dir * 0.1, 0.05);
}

TYPED_TEST(WarmStart, WhenItDoesNotApplyTheCallIsUnchanged) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  using Q = typename Sv::JointVector;
  cfik::SolverParams<S> off;
  off.track_warm_start = cfik::WarmStart::off;
  cfik::SolverParams<S> always = off;
  always.track_warm_start = cfik::WarmStart::always;
  cfik::SolverParams<S> after_miss = off;
  after_miss.track_warm_start = cfik::WarmStart::after_miss;
  Sv cold(off), off_with_prev(off), warm(always), warm_miss(after_miss);
  cfik::Rng rng(21);
  const S dt = S(0.01);
  int applied = 0, steps = 0;
  for (int run = 0; run < 4; ++run) {
    Q q = random_q<Arm>(rng, 0.25);
    const auto target = target_of<Arm>(random_q<Arm>(rng, 0.25));  // far: many steps miss
    typename Sv::Previous prev;  // status invalid_input: the first step has none
    for (int step = 0; step < 40; ++step, ++steps) {
      const auto scene = drifting_sphere<Arm>(q, step * 0.01);
      Q q_ref, q_cmd;
      const auto ref = cold.track(target, q, scene, dt, q_ref);
      const auto expect_unchanged = [&](Sv& solver, const typename Sv::Previous& p, const char* what) {
        const auto r = solver.track(target, q, scene, dt, p, q_cmd);
        EXPECT_TRUE(same_call(r, ref) && q_cmd == q_ref) << what << ", run " << run << " step " << step;
      };
      expect_unchanged(off_with_prev, prev, "warm start off");
      typename Sv::Previous p = prev;
      p.status = cfik::Status::hold;
      expect_unchanged(warm, p, "after a hold");
      p.status = cfik::Status::invalid_input;
      expect_unchanged(warm, p, "after invalid_input");
      p = prev;
      p.status = cfik::Status::converged;
      expect_unchanged(warm_miss, p, "after_miss, previous converged");
      p = prev;
      p.q_cmd[2] = std::numeric_limits<S>::quiet_NaN();
      expect_unchanged(warm, p, "NaN in the previous command");
      p = prev;
      p.q_now[0] = std::numeric_limits<S>::infinity();
      expect_unchanged(warm, p, "Inf in the previous q_now");
      // The arm is more than half a step cap away from the previous command on one joint.
      p = prev;
      p.q_cmd[1] = q[1] + S(0.6) * static_cast<S>(Arm::Chain::kVMax[1]) * dt;
      expect_unchanged(warm, p, "previous command not carried out");
      // A qualifying previous: the warm start may change the call (counted; not vacuous).
      const auto rw = warm.track(target, q, scene, dt, prev, q_cmd);
      applied += !(same_call(rw, ref) && q_cmd == q_ref);
      prev.q_now = q;
      prev.q_cmd = ref.status == cfik::Status::hold ? q : q_ref;
      prev.status = ref.status;
      q = prev.q_cmd;
    }
  }
  EXPECT_GT(applied, steps / 4) << "a qualifying previous changed too few calls";
}

TYPED_TEST(WarmStart, TheFirstIterateIsThePreviousMotion) {
  // One iteration, no obstacle, a far target: the cold call takes a Newton step q_a -> q_b;
  // from q_b, told that step, the warm call's one iteration is q_b + beta (q_b - q_a) (it
  // keeps closing the distance, so it beats holding). beta 0.5 keeps it inside the box.
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  using Q = typename Sv::JointVector;
  cfik::SolverParams<S> p;
  p.track_iterations = 1;
  p.track_fallback_iterations = 0;
  Sv cold(p);
  for (const double beta : {0.5, 1.0}) {
    cfik::SolverParams<S> pw = p;
    pw.track_warm_start = cfik::WarmStart::always;
    pw.track_warm_beta = static_cast<S>(beta);
    Sv warm(pw);
    cfik::Rng rng(5);
    const cfik::Scene<S> empty;
    const S dt = S(0.01);
    int checked = 0;
    for (int t = 0; t < 10; ++t) {
      const Q q_a = random_q<Arm>(rng, 0.25);
      const auto target = target_of<Arm>(random_q<Arm>(rng, 0.25));
      Q q_b, q_cmd;
      const auto r1 = cold.track(target, q_a, empty, dt, q_b);
      ASSERT_EQ(r1.status, cfik::Status::off_target);
      typename Sv::Previous prev;
      prev.q_now = q_a;
      prev.q_cmd = q_b;
      prev.status = r1.status;
      const auto r2 = warm.track(target, q_b, empty, dt, prev, q_cmd);
      ASSERT_EQ(r2.status, cfik::Status::off_target);
      EXPECT_EQ(r2.iterations, 1);
      Q expected;
      bool clamped = false;
      for (int i = 0; i < Chain::kDof; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double cap = Chain::kVMax[k] * static_cast<double>(dt);
        const double lo = std::max(Chain::kQMin[k], static_cast<double>(q_b[i]) - cap);
        const double hi = std::min(Chain::kQMax[k], static_cast<double>(q_b[i]) + cap);
        const double want = static_cast<double>(q_b[i]) + beta * (static_cast<double>(q_b[i]) - static_cast<double>(q_a[i]));
        clamped = clamped || want < lo || want > hi;
        expected[i] = static_cast<S>(std::clamp(want, lo, hi));
      }
      if (q_cmd == q_b) continue;  // the warm iterate lost to holding: allowed, not checked
      const double tol_rad = sizeof(S) == 8 ? 1e-12 : 1e-5;
      for (int i = 0; i < Chain::kDof; ++i) {
        EXPECT_NEAR(static_cast<double>(q_cmd[i]), static_cast<double>(expected[i]), tol_rad)
            << "beta " << beta << " case " << t << " joint " << i << (clamped ? " (clamped)" : "");
      }
      ++checked;
    }
    EXPECT_GE(checked, 8) << "beta " << beta;
  }
}

TYPED_TEST(WarmStart, ObstacleDrivingAtTheArmStaysSafe) {
  // Track.ObstacleDrivingStraightAtTheArm's checks with the most aggressive warm start
  // (always, beta 1) fed the solver's own previous call: converged / off_target leave no
  // overlap at the end of the step, evading lowers the worst psi against holding, hold
  // returns q_now, every command is inside the limits and within vmax dt, and no call runs
  // more than both budgets.
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  using Q = typename Sv::JointVector;
  cfik::SolverParams<S> p;
  p.margin_m = S(0.05);
  p.track_warm_start = cfik::WarmStart::always;
  p.track_warm_beta = S(1);
  Sv solver(p);
  cfik::SolverParams<S> pc = p;
  pc.track_warm_start = cfik::WarmStart::off;
  Sv cold(pc);
  cfik::Rng rng(12);
  const double dt = 0.01, r_A = 0.08, speed = 0.3;
  int differs = 0, predicted = 0;  // predicted: steps where holding comes within the margin over tau
  int evading = 0;
  for (int run = 0; run < 6; ++run) {
    Q q = random_q<Arm>(rng, 0.2);
    const auto target = target_of<Arm>(random_q<Arm>(rng, 0.2));  // moving: the warm start applies
    const int m = Spheres::kSpheres - 2;
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    Eigen::Vector3d p_A = centres_of<Arm>(q).col(m) + dir * 0.9;
    const Eigen::Vector3d v_A = -dir * speed;
    typename Sv::Previous prev;
    for (int step = 0; step < static_cast<int>(0.9 / speed / dt); ++step) {
      const auto scene = one_sphere_scene<S>(p_A, v_A, r_A);
      Q q_cmd, q_cold;
      const auto r = solver.track(target, q, scene, static_cast<S>(dt), prev, q_cmd);
      const auto rc = cold.track(target, q, scene, static_cast<S>(dt), q_cold);
      differs += !(same_call(r, rc) && q_cmd == q_cold);
      ASSERT_NE(r.status, cfik::Status::invalid_input);
      ASSERT_LE(r.iterations, p.track_iterations + p.track_fallback_iterations);
      expect_step_ok<Q, Chain>(q, q_cmd, dt);
      const Eigen::Vector3d p_A_next = p_A + v_A * dt;
      const double psi_hold = hold_psi<Arm>(q, scene, dt, static_cast<double>(p.margin_m));
      const double psi_cmd = step_psi<Arm>(q, q_cmd, scene, dt, static_cast<double>(p.margin_m));
      ASSERT_NO_FATAL_FAILURE(
          expect_single_sphere_step<Arm>(r, q, q_cmd, independent_centres<Arm>(q_cmd), p_A_next, r_A, psi_hold, psi_cmd))
          << "run " << run << " step " << step;
      // The same step judged without psi: the exact closest approach over tau (independent FK).
      evading += expect_step_over_tau<Arm>(r.status, q, q_cmd, dt, p_A, v_A, r_A, static_cast<double>(p.tau_s),
                                           static_cast<double>(p.margin_m), psi_hold);
      predicted += worst_gap_over_tau<Arm>(q, q, dt, p_A, v_A, r_A, static_cast<double>(p.tau_s),
                                           static_cast<double>(p.margin_m)) < 0;
      prev.q_now = q;
      prev.q_cmd = q_cmd;
      prev.status = r.status;
      q = q_cmd;
      p_A = p_A_next;
    }
  }
  EXPECT_GT(differs, 0) << "the warm start never changed a call: the checks saw only cold calls";
  EXPECT_GT(predicted, 0) << "no step where holding collides: the evading checks saw nothing";
  EXPECT_GT(evading, 0) << "no evading step: its checks saw nothing";  // 15 to 175 (2026-12-24)
}

TYPED_TEST(WarmStart, BadParametersAreInvalidInput) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Sv = cfik::Solver<typename Arm::Chain, typename Arm::Spheres, S>;
  const auto q = mid_q<Arm>();
  const auto target = target_of<Arm>(q);
  const cfik::Scene<S> empty;
  typename Sv::Previous prev;
  prev.q_now = q;
  prev.q_cmd = q;
  prev.status = cfik::Status::off_target;
  const S bad_betas[] = {S(0), S(-0.5), S(1.5), std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()};
  for (const S beta : bad_betas) {
    cfik::SolverParams<S> p;
    p.track_warm_start = cfik::WarmStart::always;
    p.track_warm_beta = beta;
    Sv solver(p);
    typename Sv::JointVector q_cmd;
    EXPECT_EQ(solver.track(target, q, empty, S(0.01), prev, q_cmd).status, cfik::Status::invalid_input) << beta;
    EXPECT_EQ(q_cmd, q);
  }
  cfik::SolverParams<S> p;
  p.track_warm_start = static_cast<cfik::WarmStart>(7);
  Sv solver(p);
  typename Sv::JointVector q_cmd;
  EXPECT_EQ(solver.track(target, q, empty, S(0.01), prev, q_cmd).status, cfik::Status::invalid_input);
  // The warm start's own beta is checked even while it is off: a config error shows at once.
  p.track_warm_start = cfik::WarmStart::off;
  p.track_warm_beta = S(2);
  solver.set_params(p);
  EXPECT_EQ(solver.track(target, q, S(0.01), q_cmd).status, cfik::Status::invalid_input);
}

}  // namespace
