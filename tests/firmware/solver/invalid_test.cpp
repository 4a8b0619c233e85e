// Every invalid input of solve and track: its status (invalid_input) and safe outputs (the input
// configuration clamped into the limits, non-finite entries replaced by the middle of the range).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cfik/scene.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

/// A scene type the solver accepts (it only needs the accessors), able to hold invalid entries
/// that cfik::Scene refuses.
template <typename S>
struct RawScene {
  std::array<cfik::SphereObstacle<S>, 2> spheres{};
  std::array<cfik::BoxObstacle<S>, 1> boxes{};
  std::array<cfik::CylinderObstacle<S>, 1> cylinders{};
  int ns = 0, nb = 0, nc = 0;
  int sphere_count() const { return ns; }
  int box_count() const { return nb; }
  int cylinder_count() const { return nc; }
  const cfik::SphereObstacle<S>& sphere(int i) const { return spheres[std::size_t(i)]; }
  const cfik::BoxObstacle<S>& box(int i) const { return boxes[std::size_t(i)]; }
  const cfik::CylinderObstacle<S>& cylinder(int i) const { return cylinders[std::size_t(i)]; }
};

template <class Arm>
class Invalid : public ::testing::Test {};
using Arms = ::testing::Types<BaxterD, BaxterF, IiwaD, IiwaF>;
TYPED_TEST_SUITE(Invalid, Arms);

template <class Arm>
struct Fixture {
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Sv = cfik::Solver<Chain, typename Arm::Spheres, S>;
  using Q = typename Sv::JointVector;
  Sv solver;
  Q q;
  cfik::Target<S> target;
  Fixture() {
    cfik::Rng rng(1);
    q = random_q<Arm>(rng, 0.1);
    target = target_of<Arm>(random_q<Arm>(rng, 0.1));
  }
  // Both entry points, with and without a scene: invalid_input and q_out == expected;
  // near_joint >= 0: that joint within near_tol (rad) of expected instead of equal.
  template <class SceneT>
  void expect_invalid(const cfik::Target<S>& t, const Q& q_in, const SceneT* scene, S dt, const Q& expected,
                      bool solve_too = true, int near_joint = -1, double near_tol = 0.0) {
    auto expect_out = [&](const Q& out) {
      for (int i = 0; i < Chain::kDof; ++i) {
        if (i == near_joint) {
          EXPECT_NEAR(static_cast<double>(out[i]), static_cast<double>(expected[i]), near_tol) << "joint " << i;
        } else {
          EXPECT_EQ(out[i], expected[i]) << "joint " << i;
        }
      }
      EXPECT_TRUE(inside_limits(out, Chain::kQMin, Chain::kQMax));
    };
    Q out;
    if (solve_too) {
      out.setConstant(S(7));
      const auto r = scene ? solver.solve(t, q_in, *scene, out) : solver.solve(t, q_in, out);
      EXPECT_EQ(r.status, cfik::Status::invalid_input);
      expect_out(out);
    }
    out.setConstant(S(7));
    const auto r2 = scene ? solver.track(t, q_in, *scene, dt, out) : solver.track(t, q_in, dt, out);
    EXPECT_EQ(r2.status, cfik::Status::invalid_input);
    expect_out(out);
  }
};

TYPED_TEST(Invalid, NonFiniteTarget) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  for (const S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()}) {
    auto t = f.target;
    t.X_BT.p.y() = bad;
    f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
    t = f.target;
    t.X_BT.R(1, 2) = bad;
    f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  }
}

// Positions beyond the scene's bound (1e4 m) are bad input, as they are for obstacles; a target
// at the bound is still a (far) target: the arm moves toward it.
TYPED_TEST(Invalid, TargetBeyondThePositionBound) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  const S beyond = S(1.5e4);
  for (int axis = 0; axis < 3; ++axis) {
    for (const S sign : {S(1), S(-1)}) {
      auto t = f.target;
      t.X_BT.p[axis] = sign * beyond;
      f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
    }
  }
  auto t = f.target;
  t.n_tasks = 1;
  t.tasks[0].point = 0;
  t.tasks[0].direction_B = cfik::Vec3<S>::UnitY();
  t.tasks[0].target_m = -beyond;
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t.tasks[0].target_m = S(0);
  t.tasks[0].direction_B = cfik::Vec3<S>(S(0), S(3e38), S(0));  // finite in float and double; its norm is not in float
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);

  // At the bound: accepted, and the arm moves toward it.
  t = f.target;
  t.X_BT.p = cfik::Vec3<S>(S(1e4), S(0), S(0));
  typename Fixture<TypeParam>::Q out;
  const auto r = f.solver.track(t, f.q, S(0.01), out);
  EXPECT_EQ(r.status, cfik::Status::off_target);
  EXPECT_GT((out - f.q).cwiseAbs().maxCoeff(), S(1e-4));
}

TYPED_TEST(Invalid, RotationNotOrthonormal) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  auto t = f.target;
  t.X_BT.R *= S(1.001);  // scaled
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t = f.target;
  t.X_BT.R.col(0) *= S(-1);  // a reflection (det -1)
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t = f.target;
  t.X_BT.R(0, 1) += S(1e-4);  // beyond the 1e-6 tolerance
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
}

TYPED_TEST(Invalid, BadPointTasks) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  auto t = f.target;
  t.n_tasks = cfik::kMaxPointTasks + 1;
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t.n_tasks = -1;
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t.n_tasks = 1;
  t.tasks[0].point = TypeParam::Chain::kPoints;  // no such point
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t.tasks[0].point = 0;
  t.tasks[0].direction_B.setZero();
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  t.tasks[0].direction_B = cfik::Vec3<S>::UnitY();
  t.tasks[0].target_m = std::numeric_limits<S>::quiet_NaN();
  f.expect_invalid(t, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
}

TYPED_TEST(Invalid, ConfigurationOutsideTheLimitsOrNotFinite) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  using Chain = typename TypeParam::Chain;
  constexpr S kInf = std::numeric_limits<S>::infinity();
  // A joint beyond its upper limit: clamped to the largest S not above the double limit (float
  // rounding of the limit itself must not put it outside); every other joint exactly as given.
  auto q = f.q;
  q[2] = static_cast<S>(Chain::kQMax[2] + 1e-3);
  auto expected = f.q;
  S hi2 = static_cast<S>(Chain::kQMax[2]);
  while (static_cast<double>(hi2) > Chain::kQMax[2]) hi2 = std::nextafter(hi2, -kInf);
  expected[2] = hi2;
  ASSERT_LE(static_cast<double>(expected[2]), Chain::kQMax[2]);
  ASSERT_GT(static_cast<double>(std::nextafter(expected[2], kInf)), Chain::kQMax[2]);
  f.expect_invalid(f.target, q, static_cast<const RawScene<S>*>(nullptr), S(0.01), expected);
  // A NaN joint: the middle of its range, computed here in double and rounded once to S. The
  // solver forms it from the limits in S, so allow 1 ulp of S on that joint; every other joint
  // exactly as given.
  q = f.q;
  q[0] = std::numeric_limits<S>::quiet_NaN();
  expected = f.q;
  const double mid0 = 0.5 * (Chain::kQMin[0] + Chain::kQMax[0]);
  expected[0] = static_cast<S>(mid0);
  const S ulp0 = std::nextafter(static_cast<S>(std::abs(mid0)), kInf) - static_cast<S>(std::abs(mid0));
  f.expect_invalid(f.target, q, static_cast<const RawScene<S>*>(nullptr), S(0.01), expected, true, 0,
                   static_cast<double>(ulp0));
  // Within the tolerance (limit_tolerance: 1e-9 rad, or 2 ulps in float) beyond a limit the
  // configuration is accepted, by both entry points, and what they return is inside the limits.
  q = f.q;
  {
    const double lo = Chain::kQMin[3], band = cfik::solver_detail::limit_tolerance<S>(lo);
    S v = static_cast<S>(lo - 0.9 * band);
    while (std::abs(static_cast<double>(v) - lo) > band) v = std::nextafter(v, static_cast<S>(lo));
    q[3] = v;
    ASSERT_LT(static_cast<double>(q[3]), lo) << "not beyond the limit: the case tests nothing";
  }
  typename Fixture<TypeParam>::Q out;
  EXPECT_NE(f.solver.track(f.target, q, S(0.01), out).status, cfik::Status::invalid_input);
  EXPECT_TRUE(inside_limits(out, Chain::kQMin, Chain::kQMax)) << "track";
  EXPECT_NE(f.solver.solve(f.target, q, out).status, cfik::Status::invalid_input);
  EXPECT_TRUE(inside_limits(out, Chain::kQMin, Chain::kQMax)) << "solve";
}

TYPED_TEST(Invalid, BadControlPeriod) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  // Below 1 us, 1 / dt overflows the velocities (then psi is NaN): refused as well.
  for (const S dt : {S(0), S(-0.01), std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(), S(1e-7),
                     std::numeric_limits<S>::denorm_min()}) {
    f.expect_invalid(f.target, f.q, static_cast<const RawScene<S>*>(nullptr), dt, f.q, false);
  }
}

TYPED_TEST(Invalid, BadSceneEntries) {
  Fixture<TypeParam> f;
  using S = typename TypeParam::S;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  RawScene<S> ok;
  ok.ns = 1;
  ok.spheres[0].p_B = cfik::Vec3<S>(S(2), S(2), S(2));
  ok.spheres[0].radius_m = S(0.1);
  {
    typename Fixture<TypeParam>::Q out;
    EXPECT_NE(f.solver.track(f.target, f.q, ok, S(0.01), out).status, cfik::Status::invalid_input);
  }
  auto s = ok;
  s.spheres[0].p_B.x() = nan;
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.spheres[0].v_B.z() = std::numeric_limits<S>::infinity();
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.spheres[0].radius_m = S(0);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.spheres[0].radius_m = S(-0.1);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.nb = 1;
  s.boxes[0].X_BO.p = cfik::Vec3<S>(S(2), S(0), S(0));
  s.boxes[0].half_extents_m = cfik::Vec3<S>(S(0.1), S(0), S(0.1));  // zero extent
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s.boxes[0].half_extents_m = cfik::Vec3<S>(S(0.1), S(0.1), S(0.1));
  s.boxes[0].X_BO.R(0, 0) = S(2);  // not a rotation
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.nc = 1;
  s.cylinders[0].X_BO.p = cfik::Vec3<S>(S(2), S(0), S(0));
  s.cylinders[0].radius_m = S(0.1);
  s.cylinders[0].half_length_m = nan;
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  // Finite but beyond the scene's bounds (positions 1e4 m, sizes 1e3 m, speeds 1e3 m/s), where
  // psi would overflow to -inf or NaN and read as clear: refused, as cfik::Scene refuses them.
  s = ok;
  s.spheres[0].v_B.x() = S(1e30);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  EXPECT_FALSE(cfik::is_valid(s.spheres[0]));
  s = ok;
  s.spheres[0].v_B.x() = S(1001);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.spheres[0].p_B.y() = S(-2e4);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  EXPECT_FALSE(cfik::is_valid(s.spheres[0]));
  s = ok;
  s.spheres[0].radius_m = S(2e3);
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  s = ok;
  s.nb = 1;
  s.boxes[0].X_BO.p = cfik::Vec3<S>(S(2), S(0), S(0));
  s.boxes[0].half_extents_m = cfik::Vec3<S>(S(0.1), S(2e3), S(0.1));
  f.expect_invalid(f.target, f.q, &s, S(0.01), f.q);
  EXPECT_FALSE(cfik::is_valid(s.boxes[0]));
  // At the bounds themselves: accepted.
  s = ok;
  s.spheres[0].v_B.x() = S(1e3);
  s.spheres[0].p_B.y() = S(1e4);
  EXPECT_TRUE(cfik::is_valid(s.spheres[0]));
  {
    typename Fixture<TypeParam>::Q out;
    EXPECT_NE(f.solver.track(f.target, f.q, s, S(0.01), out).status, cfik::Status::invalid_input);
  }
}

TYPED_TEST(Invalid, BadParameters) {
  using S = typename TypeParam::S;
  Fixture<TypeParam> f;
  const auto expect_rejected = [&f](const cfik::SolverParams<S>& p) {
    f.solver.set_params(p);
    f.expect_invalid(f.target, f.q, static_cast<const RawScene<S>*>(nullptr), S(0.01), f.q);
  };
  cfik::SolverParams<S> p;
  p.tau_s = S(0);
  expect_rejected(p);
  p = cfik::SolverParams<S>{};
  p.damping = S(0);
  expect_rejected(p);
  p = cfik::SolverParams<S>{};
  p.max_iterations = 0;
  expect_rejected(p);
  // track's budgets and its task-step fraction, (0, 1].
  const S nan = std::numeric_limits<S>::quiet_NaN();
  for (const S fraction : {S(0), S(-0.25), S(1.5), nan}) {
    p = cfik::SolverParams<S>{};
    p.track_task_fraction = fraction;
    expect_rejected(p);
  }
  p = cfik::SolverParams<S>{};
  p.track_fallback_iterations = -1;
  expect_rejected(p);
  p = cfik::SolverParams<S>{};
  p.track_iterations = 0;
  expect_rejected(p);
  // Budgets beyond 10,000: max_restarts = INT_MAX overflowed the attempt counter (solve never
  // ended) and huge track budgets overflowed SolveResult::iterations.
  constexpr int kIntMax = std::numeric_limits<int>::max();
  for (int cfik::SolverParams<S>::*budget : {&cfik::SolverParams<S>::max_restarts, &cfik::SolverParams<S>::max_iterations,
                                            &cfik::SolverParams<S>::track_iterations,
                                            &cfik::SolverParams<S>::track_fallback_iterations}) {
    for (const int n : {10001, kIntMax}) {
      p = cfik::SolverParams<S>{};
      p.*budget = n;
      expect_rejected(p);
    }
  }
  // solve's dt: 0 (a static check) or at least 1 us; a denormal one overflowed 1 / dt.
  for (const S dt : {std::numeric_limits<S>::denorm_min(), S(1e-7), S(-1)}) {
    p = cfik::SolverParams<S>{};
    p.solve_dt_s = dt;
    expect_rejected(p);
  }
}

}  // namespace
