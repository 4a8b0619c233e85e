// The paper's Section 5.2 example on Baxter's right arm: three prioritised tasks (end-effector
// position, wrist y, elbow x) tracked at 100 Hz with a moving obstacle; the task-error Lyapunov
// function V = e^T e / 2 decreases to the tolerance with no predicted collision.
//
// Frame: the paper's numbers are read in the right arm's frame 0 (the S0 frame), the most
// plausible reading (../shared/facts/robots.md 1.7: in the torso frame the EE target lies inside
// the head's collision spheres). They are transformed here into the solver's base frame B (the
// torso) with X_B0 = baxter_right::kX_B0: points p_B = R_B0 p_0 + t_B0, velocities R_B0 v_0, and a
// frame-0 coordinate task u_0 . p_0 = s becomes (R_B0 u_0) . p_B = s + (R_B0 u_0) . t_B0.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "cfik/scene.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class Section52 : public ::testing::Test {};
using BaxterArms = ::testing::Types<BaxterD, BaxterF>;
TYPED_TEST_SUITE(Section52, BaxterArms);

// The example with `p` (its eps_pos_m set here), each step told the previous one as the control
// loop tells it (TrackPrevious); steps_out: the steps to convergence (0 if a check failed first).
template <class Arm>
void run_section52_into(cfik::SolverParams<typename Arm::S> p, int& steps_out) {
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  namespace br = cfik::model::baxter_right;
  const Eigen::Matrix4d X_B0 = from_row_major(br::kX_B0);
  const Eigen::Matrix3d R_B0 = X_B0.topLeftCorner<3, 3>();
  const Eigen::Vector3d t_B0 = X_B0.topRightCorner<3, 1>();

  cfik::Target<S> target;
  target.mode = cfik::TaskMode::position;
  target.X_BT.p = (R_B0 * Eigen::Vector3d(0.168867, -0.010499, 0.784523) + t_B0).cast<S>();
  const Eigen::Vector3d d_wrist = R_B0 * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d d_elbow = R_B0 * Eigen::Vector3d::UnitX();
  target.n_tasks = 2;
  target.tasks[0].point = br::points::k_wrist;
  target.tasks[0].direction_B = d_wrist.cast<S>();
  target.tasks[0].target_m = static_cast<S>(-0.14 + d_wrist.dot(t_B0));
  target.tasks[1].point = br::points::k_elbow;
  target.tasks[1].direction_B = d_elbow.cast<S>();
  target.tasks[1].target_m = static_cast<S>(0.078 + d_elbow.dot(t_B0));

  Eigen::Vector3d p_A = R_B0 * Eigen::Vector3d(0.35, -0.67, 0.7) + t_B0;
  const Eigen::Vector3d v_A = R_B0 * Eigen::Vector3d(0.0, 0.05, 0.0);
  const double r_A = 0.1;

  typename Sv::JointVector q;
  q << S(-0.18), S(-1.0), S(1.19), S(1.94), S(-0.67), S(1.03), S(0.50);
  p.eps_pos_m = static_cast<S>(tol<S>());
  Sv solver(p);
  const double dt = 0.01;
  // V from an independent evaluation: the plain DH products in double (independent_fk,
  // independent_link_frames) of the returned command, not the solver's generated FK. A named
  // point is fixed to a link frame (points::kLink, at points::kAt_L in it; the model's data).
  auto point_of = [&](const std::array<Eigen::Matrix4d, Chain::kDof + 1>& X_BL, int i) {
    const auto u = static_cast<std::size_t>(i);
    const Eigen::Matrix4d& X = X_BL[static_cast<std::size_t>(br::points::kLink[u])];
    const Eigen::Vector3d p_L(br::points::kAt_L[u][0], br::points::kAt_L[u][1], br::points::kAt_L[u][2]);
    return Eigen::Vector3d(X.topLeftCorner<3, 3>() * p_L + X.topRightCorner<3, 1>());
  };
  {
    // That correspondence, checked once against the generated points (the ones the solver's
    // point tasks use): a wrong link index or offset fails here.
    Eigen::Matrix<double, 7, 1> qd = q.template cast<double>();
    typename Chain::template Frames<double> f;
    Chain::link_frames(qd, f);
    const auto X_BL = independent_link_frames<Arm>(q);
    for (const int i : {br::points::k_wrist, br::points::k_elbow}) {
      Eigen::Vector3d p_gen;
      Chain::point(f, i, p_gen);
      ASSERT_LT((point_of(X_BL, i) - p_gen).norm(), 1e-9) << "point " << i;
    }
  }
  auto lyapunov = [&](const typename Sv::JointVector& qq) {
    const auto X_BL = independent_link_frames<Arm>(qq);
    const Eigen::Vector3d wrist = point_of(X_BL, br::points::k_wrist);
    const Eigen::Vector3d elbow = point_of(X_BL, br::points::k_elbow);
    const Eigen::Vector3d p_E = independent_fk<Arm>(qq).template topRightCorner<3, 1>();
    Eigen::Matrix<double, 5, 1> e;
    e.head<3>() = target.X_BT.p.template cast<double>() - p_E;
    e(3) = static_cast<double>(target.tasks[0].target_m) - d_wrist.dot(wrist);
    e(4) = static_cast<double>(target.tasks[1].target_m) - d_elbow.dot(elbow);
    return 0.5 * e.squaredNorm();
  };
  std::vector<double> V{lyapunov(q)};
  cfik::Status last = cfik::Status::hold;
  int steps = 0;
  typename Sv::Previous prev;  // none before the first step
  for (; steps < 800 && last != cfik::Status::converged; ++steps) {  // at most 8 s
    const auto scene = one_sphere_scene<S>(p_A, v_A, r_A);
    typename Sv::JointVector q_cmd;
    const auto r = solver.track(target, q, scene, static_cast<S>(dt), prev, q_cmd);
    // No predicted collision at any step (the solver's statuses) ...
    ASSERT_TRUE(r.status == cfik::Status::converged || r.status == cfik::Status::off_target)
        << "step " << steps << " " << cfik::to_string(r.status);
    // ... and by brute force with the independent FK: the step's closest approach over the whole
    // window tau (expect_step_over_tau: the worst gap >= -|v_A| dt), and no contact at its end.
    const double psi_hold = hold_psi<Arm>(q, scene, dt, static_cast<double>(p.margin_m));
    expect_step_over_tau<Arm>(r.status, q, q_cmd, dt, p_A, v_A, r_A, static_cast<double>(p.tau_s),
                              static_cast<double>(p.margin_m), psi_hold);
    p_A += v_A * dt;
    const auto c = independent_centres<Arm>(q_cmd);
    for (int k = 0; k < Spheres::kSpheres; ++k) {
      ASSERT_GT((c.col(k) - p_A).norm(), Spheres::kRadius[std::size_t(k)] + r_A - kFkAgree_m) << "step " << steps << " sphere " << k;
    }
    prev.q_now = q;
    prev.q_cmd = q_cmd;
    prev.status = r.status;
    q = q_cmd;
    last = r.status;
    V.push_back(lyapunov(q));
  }
  ASSERT_EQ(last, cfik::Status::converged) << "after " << steps << " steps, V = " << V.back();
  // Monotone up to a slack of 1e-9 per step (float: the rounding of the FK, ~1e-7 m errors).
  const double slack = sizeof(S) == 8 ? 1e-12 : 1e-9;
  for (std::size_t k = 1; k < V.size(); ++k) {
    EXPECT_LE(V[k], V[k - 1] + slack) << "step " << k;
  }
  // Every error <= tol on the solver's FK, so <= tol + slack on the independent one V uses
  // (kFkAgree_m; in float also the float FK's rounding, about 1e-7 m): V <= 5 (tol + slack)^2 / 2.
  const double v_slack = sizeof(S) == 8 ? kFkAgree_m : 1e-6;
  EXPECT_LE(V.back(), 2.5 * (tol<S>() + v_slack) * (tol<S>() + v_slack));
  EXPECT_GT(V.front(), 0.1);
  std::printf("Section 5.2 (%s, warm start %d, beta %.2f, %d + %d iterations): V %.3g -> %.3g in %d steps of %.0f ms\n",
              sizeof(S) == 8 ? "double" : "float", static_cast<int>(p.track_warm_start),
              static_cast<double>(p.track_warm_beta), p.track_iterations, p.track_fallback_iterations, V.front(),
              V.back(), steps, dt * 1e3);
  steps_out = steps;
}

template <class Arm>
int run_section52(cfik::SolverParams<typename Arm::S> p) {
  int steps = 0;
  run_section52_into<Arm>(p, steps);
  return steps;
}

TYPED_TEST(Section52, LyapunovFunctionDecreasesToTheTolerance) {
  const int steps = run_section52<TypeParam>(cfik::SolverParams<typename TypeParam::S>{});
  EXPECT_GT(steps, 0);
}

// The warm start's other settings (the default, always with beta 0.75, is the test above): each
// must converge with V monotone. Not beta 1 at 8 + 8 iterations: the undamped warm start carries
// the previous step's null-space motion on and stalls here (V 0.014 after 800 steps,
// docs/solver.md "Warm start").
TYPED_TEST(Section52, ConvergesWithTheWarmStartSettings) {
  using S = typename TypeParam::S;
  for (const auto policy : {cfik::WarmStart::off, cfik::WarmStart::after_miss}) {
    cfik::SolverParams<S> p;
    p.track_warm_start = policy;
    p.track_warm_beta = S(0.75);
    SCOPED_TRACE(::testing::Message() << "warm start " << static_cast<int>(policy));
    EXPECT_GT(run_section52<TypeParam>(p), 0);
  }
}

}  // namespace
