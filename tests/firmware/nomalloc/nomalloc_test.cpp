// No heap: thousands of Solver::solve and Solver::track calls on full scenes allocate nothing.
// Every global operator new/delete overload and (plain glibc builds) the malloc family are
// hooked by alloc_hooks.cpp; Eigen's runtime guard (EIGEN_RUNTIME_NO_MALLOC, a compile
// definition of this target) is switched off while counting, and eigen_assert is redirected
// below so a trip of the guard is counted in release builds too (where eigen_assert would
// otherwise compile to nothing). Positive controls prove each hook sees an allocation.
// Single-threaded by design (the counters and Eigen's guard are process-wide).
//
// AddressSanitizer builds (built by hand: the debug preset leaves this test out, CMakeLists.txt):
// ASan replaces malloc, so alloc_hooks.cpp does not; there this test relies on the operator new
// hooks and Eigen's guard, plus ASan's own allocator hook where the runtime provides it (the
// malloc control is skipped otherwise).
#include <cstdio>
namespace cfik_test {
inline unsigned long g_eigen_guard_trips = 0;
inline const char* g_eigen_first = nullptr;
inline void eigen_assert_failed(const char* what) noexcept {
  if (g_eigen_guard_trips++ == 0) g_eigen_first = what;
}
}  // namespace cfik_test
#define eigen_assert(x) ((x) ? static_cast<void>(0) : ::cfik_test::eigen_assert_failed(#x))

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "alloc_hooks.hpp"
#include "cfik/control/control_loop.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/human.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"
#include "cfik_hal/clock.hpp"
#include "cfik_hal/loopback/loopback_bus.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "EIGEN_RUNTIME_NO_MALLOC must be defined for every TU of this test (CMake compile definition)"
#endif

namespace {

/// While alive: the hooks count, Eigen's guard forbids heap use.
class Armed {
 public:
  Armed() noexcept {
    cfik_test::g_eigen_guard_trips = 0;
    cfik_test::g_eigen_first = nullptr;
    Eigen::internal::set_is_malloc_allowed(false);
    cfik_test::arm_counting();
  }
  /// Ends the counted region (idempotent).
  void stop() noexcept {
    if (!done_) {
      counts_ = cfik_test::disarm_counting();
      Eigen::internal::set_is_malloc_allowed(true);
      done_ = true;
    }
  }
  ~Armed() { stop(); }
  const cfik_test::AllocCounts& counts() {
    stop();
    return counts_;
  }

 private:
  bool done_ = false;
  cfik_test::AllocCounts counts_{};
};

#define EXPECT_NO_HEAP(armed)                                                                \
  do {                                                                                       \
    const auto c_ = (armed).counts();                                                        \
    EXPECT_EQ(c_.news, 0u) << "operator new calls";                                          \
    EXPECT_EQ(c_.mallocs, 0u) << "malloc-family calls";                                      \
    EXPECT_EQ(c_.frees, 0u) << "free / delete calls";                                        \
    EXPECT_EQ(cfik_test::g_eigen_guard_trips, 0u)                                            \
        << (cfik_test::g_eigen_first ? cfik_test::g_eigen_first : "eigen_assert failures"); \
  } while (0)

// A tiny deterministic generator (the test must not allocate, <random> engines do not either,
// but this keeps the scenes identical across standard libraries).
struct Lcg {
  std::uint64_t s;
  double u01() noexcept {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * u01(); }
};

// Release: thousands of calls (1,700 per human scene, 220 per full scene). Without NDEBUG (a
// sanitizer build, about 30x slower) and under qemu-user (CFIK_TEST_EMULATED, the ARM-Linux
// cross builds): a few dozen, so the binary stays under 20 s. Those few calls cover fewer paths
// (the full scenes' four calls may all hold), so only the release run requires moving calls.
#if defined(NDEBUG) && !defined(CFIK_TEST_EMULATED)
constexpr bool kFullCounts = true;
constexpr int kHumanSolves = 200, kHumanTracks = 1500, kFullSolves = 20, kFullTracks = 200;
constexpr int kFullRestarts = 1, kFullIterations = 10, kFullTrackIterations = 8;
constexpr int kHumanRestarts = 4, kHumanIterations = 40;
#else
constexpr bool kFullCounts = false;
constexpr int kHumanSolves = 2, kHumanTracks = 20, kFullSolves = 1, kFullTracks = 3;
constexpr int kFullRestarts = 0, kFullIterations = 3, kFullTrackIterations = 2;
constexpr int kHumanRestarts = 1, kHumanIterations = 15;
#endif

template <typename S>
cfik::Mat3<S> rot_z(double a) {
  cfik::Mat3<S> R;
  R << S(std::cos(a)), S(-std::sin(a)), S(0), S(std::sin(a)), S(std::cos(a)), S(0), S(0), S(0), S(1);
  return R;
}

/// Every capacity full: 128 moving spheres, 16 boxes, 16 cylinders on a ring around the arm's
/// base (0.7-1.8 m out: some inside the reach, most in the neighbour region). This ring alone
/// mostly gives collision-free calls (measured: Baxter none evading or holding); exercise()'s
/// `provoke` moves two of its spheres at the arm so that evading and hold run too.
template <typename S, class SceneT>
void fill_full(SceneT& scene, std::uint64_t seed) {
  Lcg g{seed};
  while (scene.sphere_count() < SceneT::kMaxSpheres) {
    cfik::SphereObstacle<S> o;
    const double a = g.uniform(-M_PI, M_PI), rho = g.uniform(0.7, 1.5);
    o.p_B = cfik::Vec3<S>(S(rho * std::cos(a)), S(rho * std::sin(a)), S(g.uniform(-0.6, 1.2)));
    o.radius_m = S(g.uniform(0.02, 0.08));
    o.v_B = cfik::Vec3<S>(S(g.uniform(-0.5, 0.5)), S(g.uniform(-0.5, 0.5)), S(g.uniform(-0.2, 0.2)));
    ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  }
  while (scene.box_count() < SceneT::kMaxBoxes) {
    cfik::BoxObstacle<S> b;
    b.X_BO.R = rot_z<S>(g.uniform(-3, 3));
    const double a = g.uniform(-M_PI, M_PI), rho = g.uniform(1.0, 1.8);
    b.X_BO.p = cfik::Vec3<S>(S(rho * std::cos(a)), S(rho * std::sin(a)), S(g.uniform(-0.5, 0.5)));
    b.half_extents_m = cfik::Vec3<S>(S(g.uniform(0.05, 0.3)), S(g.uniform(0.05, 0.3)), S(g.uniform(0.02, 0.2)));
    ASSERT_EQ(scene.add_box(b), cfik::AddResult::ok);
  }
  while (scene.cylinder_count() < SceneT::kMaxCylinders) {
    cfik::CylinderObstacle<S> c;
    c.X_BO.R = rot_z<S>(g.uniform(-3, 3));
    const double a = g.uniform(-M_PI, M_PI), rho = g.uniform(1.0, 1.8);
    c.X_BO.p = cfik::Vec3<S>(S(rho * std::cos(a)), S(rho * std::sin(a)), S(g.uniform(-0.5, 0.5)));
    c.radius_m = S(g.uniform(0.02, 0.15));
    c.half_length_m = S(g.uniform(0.05, 0.5));
    ASSERT_EQ(scene.add_cylinder(c), cfik::AddResult::ok);
  }
}

/// The detailed 38-sphere person at planar pose (x, y, theta), walking with velocity v.
template <typename S, class SceneT>
void place_human(SceneT& scene, double x, double y, double theta, const cfik::Vec3<S>& v, double floor_z) {
  namespace h = cfik::model::human::spheres_detailed;
  const double c = std::cos(theta), s = std::sin(theta);
  for (int i = 0; i < h::kSpheres; ++i) {
    const auto u = static_cast<std::size_t>(i);
    cfik::SphereObstacle<S> o;
    o.p_B = cfik::Vec3<S>(S(x + c * h::kCentre[u][0] - s * h::kCentre[u][1]),
                          S(y + s * h::kCentre[u][0] + c * h::kCentre[u][1]), S(floor_z + h::kCentre[u][2]));
    o.radius_m = S(h::kRadius[u]);
    o.v_B = v;
    if (i < scene.sphere_count()) {
      scene.set_sphere(i, o);
    } else {
      scene.add_sphere(o);
    }
  }
}

/// Runs n_solve solve() and n_track track() calls (plus invalid inputs) on `scene`, with
/// moving targets and, for `move_human`, the person walking past; all inside one armed region.
/// The budgets are small on purpose: the heap property does not depend on them, and a full
/// scene (about 3,700 sphere pairs per evaluation) makes every iteration expensive.
/// With `provoke` (the full scenes), track calls 20-29 of every 50 have sphere 0 of the scene
/// driving at the arm's last sphere from 0.3 m at 1 m/s (holding collides: evading), and calls
/// 40-44 have sphere 1 sitting on joint 1's axis at frame 1's height (0.12 m, overlapping the
/// spheres of links 0 and 1, which no joint moves off it: rotating about an axis through its
/// centre keeps every distance to it, so no step lowers the worst psi: hold); the spheres are
/// put back after each phase (in the reduced runs, whose three calls would never reach a phase,
/// calls 1 and 2 are phase 20 and 40). The release run then requires both statuses.
template <class Chain, class Set, typename S, class SceneT>
void exercise(SceneT& scene, int n_solve, int n_track, bool move_human, double floor_z, int restarts = 4,
              int iterations = 40, int track_iterations = 8, bool provoke = false) {
  using Solver = cfik::Solver<Chain, Set, S>;
  using Q = typename Solver::JointVector;
  cfik::SolverParams<S> p;
  p.max_restarts = restarts;
  p.max_iterations = iterations;
  p.track_iterations = track_iterations;
  p.solve_dt_s = S(0.01);
  Q q_mid, q, q_out;
  for (int j = 0; j < Chain::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    q_mid[j] = S(0.5 * (Chain::kQMin[u] + Chain::kQMax[u]));
  }
  // Targets: FK of configurations near the middle of the limits (reachable), computed before
  // arming so the counted region holds only solver calls and scene updates.
  constexpr int kTargets = 64;
  std::vector<cfik::Target<S>> targets(kTargets);
  Lcg g{42};
  for (auto& t : targets) {
    typename Chain::template Frames<S> f;
    Q qt;
    for (int j = 0; j < Chain::kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      qt[j] = S(g.uniform(Chain::kQMin[u], Chain::kQMax[u]));
    }
    Chain::link_frames(qt, f);
    t.X_BT.R = f.R_BE;
    t.X_BT.p = f.p_BE;
  }
  cfik::Target<S> bad = targets[0];
  bad.X_BT.p.x() = std::numeric_limits<S>::quiet_NaN();

  // The provoking spheres' originals and the hold sphere, set up before arming.
  const bool can_provoke = provoke && scene.sphere_count() >= 2;
  cfik::SphereObstacle<S> orig0{}, orig1{}, on_axis{};
  if (can_provoke) {
    orig0 = scene.sphere(0);
    orig1 = scene.sphere(1);
    typename Chain::template Frames<S> f0;
    Chain::link_frames(q_mid, f0);
    // Frame 0's z axis is joint 1's; frame 1's origin sits d1 up it (and a1 out).
    const cfik::Vec3<S> z0 = f0.R_BL[0].col(2);
    on_axis.p_B = f0.p_BL[0] + z0 * z0.dot(f0.p_BL[1] - f0.p_BL[0]);
    on_axis.radius_m = S(0.12);
  }
  Solver solver(p);
  int statuses[8] = {};
  Armed armed;
  q = q_mid;
  for (int k = 0; k < n_solve; ++k) {
    const auto r = solver.solve(targets[static_cast<std::size_t>(k % kTargets)], k % 2 ? q : q_mid, scene, q_out);
    ++statuses[static_cast<int>(r.status)];
    if (r.status == cfik::Status::converged) q = q_out;
  }
  solver.solve(bad, q_mid, scene, q_out);                 // invalid input paths
  solver.solve(targets[0], q_mid, q_out);                 // the scene-free overload
  q = q_mid;
  typename Solver::Previous prev;  // every other call is told the previous one: the warm start's path too
  for (int k = 0; k < n_track; ++k) {
    if (move_human) {
      place_human<S>(scene, 0.9, -1.5 + 0.002 * (k % 1500), M_PI / 2, cfik::Vec3<S>(S(0), S(1), S(0)), floor_z);
    }
    if (can_provoke) {
      // The reduced runs (three calls) visit one call of each phase: plain, evading, hold.
      const int phase = kFullCounts ? k % 50 : (k == 1 ? 20 : (k == 2 ? 40 : 0));
      if (phase >= 20 && phase < 30) {
        typename Chain::template Frames<S> f;
        Eigen::Matrix<S, 3, Set::kSpheres> c;
        Chain::link_frames(q, f);
        Set::centres(f, c);
        const cfik::Vec3<S> p_hand = c.col(Set::kSpheres - 1);
        const cfik::Vec3<S> dir(S(0.6), S(-0.48), S(0.64));  // unit
        cfik::SphereObstacle<S> o = orig0;
        o.p_B = p_hand + dir * S(0.3 + 0.01 * (phase - 20));
        o.v_B = -dir * S(1);
        o.radius_m = S(0.05);
        scene.set_sphere(0, o);
      } else if (phase == 30) {
        scene.set_sphere(0, orig0);
      } else if (phase >= 40 && phase < 45) {
        scene.set_sphere(1, on_axis);
      } else if (phase == 45) {
        scene.set_sphere(1, orig1);
      }
    }
    const auto& target = targets[static_cast<std::size_t>((k / 50) % kTargets)];
    const auto r = k % 2 ? solver.track(target, q, scene, S(0.002), prev, q_out) : solver.track(target, q, scene, S(0.002), q_out);
    ++statuses[static_cast<int>(r.status)];
    prev.q_now = q;
    prev.q_cmd = q_out;
    prev.status = r.status;
    q = q_out;
  }
  solver.track(targets[0], q, scene, S(-1), q_out);  // dt <= 0
  solver.track(bad, q, scene, S(0.002), q_out);
  solver.track(targets[0], q, S(0.002), q_out);      // the scene-free overload
  EXPECT_NO_HEAP(armed);
  if (can_provoke) {
    scene.set_sphere(0, orig0);
    scene.set_sphere(1, orig1);
  }
  // Calls that moved the arm must have been exercised, or "no heap" says little about them;
  // with `provoke`, evading and hold as well.
  if (kFullCounts) {
    EXPECT_GT(statuses[static_cast<int>(cfik::Status::converged)] + statuses[static_cast<int>(cfik::Status::off_target)], 0);
    if (provoke) {
      EXPECT_GT(statuses[static_cast<int>(cfik::Status::evading)], 0);
      EXPECT_GT(statuses[static_cast<int>(cfik::Status::hold)], 0);
    }
  }
  std::printf("[ info     ] %s/%s: statuses converged %d, off_target %d, evading %d, hold %d, invalid %d\n",
              Chain::kName, Set::kName, statuses[0], statuses[1], statuses[2], statuses[3], statuses[4]);
}

}  // namespace

TEST(NoMalloc, PositiveControlOperatorNewIsCounted) {
  Armed armed;
  std::vector<int> v;
  v.push_back(1);
  cfik_test::escape(v.data());
  EXPECT_GT(armed.counts().news, 0u) << "the operator new hook does not see allocations";
}

TEST(NoMalloc, PositiveControlMallocIsCounted) {
  if (!cfik_test::malloc_hook_active()) GTEST_SKIP() << "no malloc hook in this (sanitizer) build";
  Armed armed;
  void* p = std::malloc(64);
  cfik_test::escape(p);
  std::free(p);
  EXPECT_GT(armed.counts().mallocs, 0u) << "the malloc hook does not see allocations";
}

TEST(NoMalloc, PositiveControlEigenGuardTrips) {
  Armed armed;
  Eigen::MatrixXd m(16, 16);  // a dynamic-size matrix allocates
  m.setZero();
  cfik_test::escape(m.data());
  armed.stop();
  EXPECT_GT(cfik_test::g_eigen_guard_trips, 0u) << "Eigen's runtime no-malloc guard is not active";
  EXPECT_GT(armed.counts().news + armed.counts().mallocs, 0u);
}

TEST(NoMalloc, BaxterDenseFullScene) {
  using namespace cfik::model::baxter_right;
  static cfik::Scene<double> scene;  // ~20 kB: static, not on the test's stack
  scene.clear();
  fill_full<double>(scene, 1);
  {
    Armed armed;  // refused adds beyond capacity allocate nothing either
    cfik::SphereObstacle<double> o;
    o.radius_m = 0.1;
    EXPECT_EQ(scene.add_sphere(o), cfik::AddResult::capacity_exceeded);
    EXPECT_NO_HEAP(armed);
  }
  exercise<Chain, spheres_dense::Set, double>(scene, kFullSolves, kFullTracks, false, -0.93, kFullRestarts, kFullIterations, kFullTrackIterations, true);
}

TEST(NoMalloc, BaxterDenseHuman38) {
  using namespace cfik::model::baxter_right;
  static cfik::Scene<double> scene;
  scene.clear();
  place_human<double>(scene, 0.9, -1.5, M_PI / 2, cfik::Vec3<double>(0, 1, 0), -0.93);
  exercise<Chain, spheres_dense::Set, double>(scene, kHumanSolves, kHumanTracks, true, -0.93, kHumanRestarts, kHumanIterations);
}

TEST(NoMalloc, Iiwa7FullScene) {
  using namespace cfik::model::iiwa7;
  static cfik::Scene<double> scene;
  scene.clear();
  fill_full<double>(scene, 2);
  exercise<Chain, spheres_dense::Set, double>(scene, kFullSolves, kFullTracks, false, -0.9, kFullRestarts, kFullIterations, kFullTrackIterations, true);
}

TEST(NoMalloc, Iiwa7Human38) {
  using namespace cfik::model::iiwa7;
  static cfik::Scene<double> scene;
  scene.clear();
  place_human<double>(scene, 0.9, -1.5, M_PI / 2, cfik::Vec3<double>(0, 1, 0), 0.0);
  exercise<Chain, spheres_compact::Set, double>(scene, kHumanSolves, kHumanTracks, true, 0.0, kHumanRestarts, kHumanIterations);
}

// The control loop's cycle on the loopback bus: read, track with the walking person, write, the
// counters; including the hold paths (an injected drive fault, a NaN target). The loop, the bus
// and the targets are set up before arming.
TEST(NoMalloc, ControlLoopCyclesOnTheLoopbackBus) {
  using namespace cfik::model::iiwa7;
  using Loop = cfik::ControlLoop<Chain, spheres_compact::Set, double>;
  static cfik::Scene<double> scene;
  scene.clear();
  cfik::hal::LoopbackBus bus;
  cfik::hal::BusConfig bc;
  bc.joint_count = static_cast<std::size_t>(kDof);
  bc.cycle_period_us = 1000;
  Eigen::Matrix<double, kDof, 1> q0;
  for (int j = 0; j < kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    q0[j] = 0.5 * (kQMin[u] + kQMax[u]) + 0.3;
    bc.initial_position_rad[j] = q0[j];
  }
  ASSERT_EQ(bus.configure(bc), cfik::hal::Result::ok);
  ASSERT_EQ(bus.activate(), cfik::hal::Result::ok);
  cfik::hal::SimulatedClock stopwatch;
  cfik::ControlLoopConfig<double> cfg;
  cfg.period_us = 1000;
  Loop loop(bus, stopwatch, cfg);
  Frames<double> f;
  link_frames(q0, f);
  cfik::Target<double> target;
  target.X_BT.R = f.R_BE;
  target.X_BT.p = f.p_BE;
  cfik::Target<double> bad = target;
  bad.X_BT.p.y() = std::numeric_limits<double>::quiet_NaN();
  Armed armed;
  for (int k = 0; k < 600; ++k) {
    place_human<double>(scene, 0.9, -1.5 + 0.001 * k, M_PI / 2, cfik::Vec3<double>(0, 1, 0), 0.0);
    target.X_BT.p.x() = f.p_BE.x() + 0.05 * std::sin(0.01 * k);
    if (k == 200) (void)bus.inject_fault(2, cfik::hal::JointHealth::drive_fault, 0x1000);
    if (k == 220) (void)bus.clear_fault(2);
    (void)loop.cycle(static_cast<std::uint64_t>(k) * 1000u, k % 97 == 0 ? bad : target, scene);
  }
  EXPECT_NO_HEAP(armed);
  EXPECT_EQ(loop.counters().cycles, 600u);
  EXPECT_GE(loop.counters().bus_errors, 1u);
  EXPECT_GE(loop.counters().invalid_inputs, 1u);
}

TEST(NoMalloc, Iiwa7FloatFullScene) {
  using namespace cfik::model::iiwa7;
  static cfik::Scene<float> scene;
  scene.clear();
  fill_full<float>(scene, 2);
  exercise<Chain, spheres_compact::Set, float>(scene, kFullSolves, kFullTracks, false, 0.0, kFullRestarts, kFullIterations, kFullTrackIterations, true);
}
