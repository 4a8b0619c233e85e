// cfik::ControlLoop and cfik::run_fixed_rate (docs/control-loop.md): a reachable target on a
// LoopbackBus, bus faults, invalid targets, measurements just or far beyond a limit or
// non-finite, writes the bus refuses, an inactive bus, overruns, absolute deadlines, and
// avoidance on / off against a sphere in the path.
//
// Expected values come from the HAL's documented behaviour (the loopback's one-cycle delay and
// fault semantics, SimulatedClock) and from the generated FK / sphere centres evaluated at the
// bus's true joint positions (the final pose of the convergence tests from the independent DH
// FK of tests/firmware/solver), never from the loop's own report of what it achieved.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cfik/control/control_loop.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"
#include "cfik_hal/clock.hpp"
#include "cfik_hal/joint_bus.hpp"
#include "cfik_hal/loopback/loopback_bus.hpp"
#include "../solver/solver_testing.hpp"  // cfik_test::independent_fk

namespace {

namespace iw = cfik::model::iiwa7;
namespace hal = cfik::hal;
using Chain = iw::Chain;
using Spheres = iw::spheres_compact::Set;
using Loop = cfik::ControlLoop<Chain, Spheres, double>;
using Q = Loop::JointVector;
using Report = Loop::CycleReport;
using EmptyScene = cfik::Scene<double, 1, 1, 1>;
using SmallScene = cfik::Scene<double, 4, 1, 1>;
using V3 = Eigen::Vector3d;

constexpr int kDof = Chain::kDof;
constexpr std::size_t kDofU = static_cast<std::size_t>(kDof);
constexpr std::uint32_t kPeriodUs = 10000;                   // 100 Hz
constexpr double kDt_s = static_cast<double>(kPeriodUs) * 1e-6;  // the loop's dt, as it computes it
constexpr double kStepTol_rad = 1e-12;                       // rounding on |q_cmd - q_meas| <= v dt

std::uint64_t at_us(int k) { return static_cast<std::uint64_t>(k) * kPeriodUs; }

/// Runs cycles k .. k + n - 1 of `loop` (k advances) and returns a copy of the last report.
template <class SceneT>
Report run_cycles(Loop& loop, int& k, int n, const cfik::Target<double>& target, const SceneT& scene) {
  Report last{};
  for (const int end = k + n; k < end; ++k) last = loop.cycle(at_us(k), target, scene);
  return last;
}

cfik::ControlLoopConfig<double> loop_config(bool avoidance = true) {
  cfik::ControlLoopConfig<double> c;
  c.period_us = kPeriodUs;
  c.avoidance = avoidance;
  return c;
}

/// A bent iiwa pose well inside every limit.
Q start_q() {
  Q q;
  q << 0.2, 0.5, 0.1, -1.2, 0.3, 0.8, 0.0;
  return q;
}
/// A configuration "a bit away" from start_q: every joint moves, some by 0.3 rad.
Q goal_q() {
  Q dq;
  dq << 0.3, -0.2, 0.25, 0.3, -0.2, 0.25, 0.3;
  return start_q() + dq;
}

/// X_BE of q by the generated FK.
Eigen::Matrix4d fk(const Q& q) {
  Eigen::Matrix4d X_BE;
  iw::ee_pose(q, X_BE);
  return X_BE;
}
/// X_BE of q by plain DH products of the model's constants (tests/firmware/solver): the ground
/// truth of the final pose checks, independent of the generated FK the solver runs on.
Eigen::Matrix4d independent_fk(const Q& q) { return cfik_test::independent_fk<cfik_test::IiwaD>(q); }

cfik::Target<double> target_of(const Q& q) {
  const Eigen::Matrix4d X_BT = fk(q);
  cfik::Target<double> t;
  t.X_BT.R = X_BT.topLeftCorner<3, 3>();
  t.X_BT.p = X_BT.topRightCorner<3, 1>();
  return t;
}

double pos_err_m(const Eigen::Matrix4d& X_BT, const Eigen::Matrix4d& X_BE) {
  return (X_BT.topRightCorner<3, 1>() - X_BE.topRightCorner<3, 1>()).norm();
}
double rot_err_rad(const Eigen::Matrix4d& X_BT, const Eigen::Matrix4d& X_BE) {
  const Eigen::Matrix3d R_TE = X_BT.topLeftCorner<3, 3>() * X_BE.topLeftCorner<3, 3>().transpose();
  return std::abs(Eigen::AngleAxisd(R_TE).angle());
}

iw::spheres_compact::Centres<double> centres_of(const Q& q) {
  Chain::Frames<double> f;
  Chain::link_frames(q, f);
  iw::spheres_compact::Centres<double> p_BS;
  Spheres::centres(f, p_BS);
  return p_BS;
}

/// Smallest surface distance (m) between the arm's compact spheres at q and a sphere obstacle;
/// negative when they overlap. Brute force over every sphere.
double clearance_m(const Q& q, const V3& p_BO, double r_O_m) {
  const auto p_BS = centres_of(q);
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < Spheres::kSpheres; ++k) {
    d = std::min(d, (p_BS.col(k) - p_BO).norm() - Spheres::kRadius[static_cast<std::size_t>(k)] - r_O_m);
  }
  return d;
}

bool inside_limits(const Q& q) {
  for (int j = 0; j < kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (!(q[j] >= Chain::kQMin[u] && q[j] <= Chain::kQMax[u])) return false;
  }
  return true;
}

/// Every joint of the command within v_max * dt (+ extra_rad) of the position the bus reported
/// (the test's own record of it, not the loop's report).
bool within_velocity_limits(const Q& q_cmd, const Q& q_read, double extra_rad = 0.0) {
  for (int j = 0; j < kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (!(std::abs(q_cmd[j] - q_read[j]) <= Chain::kVMax[u] * kDt_s + extra_rad + kStepTol_rad)) return false;
  }
  return true;
}

hal::BusConfig bus_config(const Q& q_start) {
  hal::BusConfig c;
  c.joint_count = kDofU;
  c.cycle_period_us = kPeriodUs;
  for (int j = 0; j < kDof; ++j) c.initial_position_rad[j] = q_start[j];
  return c;
}

/// A loop on a LoopbackBus (no lag: the command of cycle k is the state of cycle k+1) with a
/// SimulatedClock stopwatch that never moves (so no cycle overruns). The loop's constructor does
/// not touch the bus, so the bus is started afterwards with start().
struct Rig {
  explicit Rig(const cfik::ControlLoopConfig<double>& cfg = loop_config()) : loop(bus, stopwatch, cfg) {}
  void start(const Q& q_start) {
    ASSERT_EQ(bus.configure(bus_config(q_start)), hal::Result::ok);
    ASSERT_EQ(bus.activate(), hal::Result::ok);
  }
  /// The bus's true joint positions (without any injected offset): the ground truth.
  Q actual() const {
    Q q;
    for (int j = 0; j < kDof; ++j) q[j] = bus.actual_position_rad(static_cast<std::size_t>(j));
    return q;
  }
  hal::LoopbackBus bus;
  hal::SimulatedClock stopwatch;
  Loop loop;
};

// ---------------------------------------------------------------------------------------------
// 1. A reachable target.

TEST(ControlLoop, ConvergesOnALoopbackBusWithinPositionAndVelocityLimits) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  const Eigen::Matrix4d X_BT = fk(goal_q());
  const auto target = target_of(goal_q());
  // The target is really away from where the arm starts.
  ASSERT_GT(pos_err_m(X_BT, fk(start_q())), 0.05);
  EmptyScene scene;
  constexpr int kCycles = 400;
  int first_converged = -1;
  Q q_prev_cmd = start_q();
  Q q_bus_prev = rig.actual();
  for (int k = 0; k < kCycles; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    ASSERT_EQ(rep.bus, hal::Result::ok) << "cycle " << k;
    ASSERT_TRUE(rep.status == cfik::Status::converged || rep.status == cfik::Status::off_target)
        << "cycle " << k << ": " << cfik::to_string(rep.status);
    // The loopback returns in cycle k what was written in cycle k-1: the loop wrote its command.
    EXPECT_EQ(rep.q_measured, q_prev_cmd) << "cycle " << k;
    ASSERT_TRUE(inside_limits(rep.q_command)) << "cycle " << k << ": " << rep.q_command.transpose();
    // Ground truth: the bus's own joint positions, cycle to cycle, inside the limits and within
    // v_max dt (the report's command is checked above; this is what the joints did).
    const Q q_bus = rig.actual();
    ASSERT_TRUE(inside_limits(q_bus)) << "cycle " << k << ": " << q_bus.transpose();
    ASSERT_TRUE(within_velocity_limits(q_bus, q_bus_prev)) << "cycle " << k << ": " << (q_bus - q_bus_prev).transpose();
    ASSERT_TRUE(within_velocity_limits(rep.q_command, rep.q_measured))
        << "cycle " << k << ": " << (rep.q_command - rep.q_measured).transpose();
    EXPECT_EQ(rep.faulty_joint, -1);
    if (rep.status == cfik::Status::converged && first_converged < 0) first_converged = k;
    // Once there the target does not move, so the arm stays there.
    if (first_converged >= 0) {
      EXPECT_EQ(rep.status, cfik::Status::converged) << "cycle " << k;
    }
    q_prev_cmd = rep.q_command;
    q_bus_prev = q_bus;
  }
  ASSERT_GE(first_converged, 0) << "never converged in " << kCycles << " cycles";
  // The bus really moved the arm (the loopback applies each command), so the joint checks above
  // were checks of motion, not of an arm standing still.
  EXPECT_GT((rig.actual() - start_q()).cwiseAbs().maxCoeff(), 0.1);
  RecordProperty("first_converged_cycle", first_converged);

  // Ground truth: the pose at the bus's true joint positions, by the independent FK (the target
  // X_BT is the generated FK's pose of goal_q, as the loop was told). The solver converges at
  // 1e-6 per axis and 1e-6 rad.
  const Eigen::Matrix4d X_BE = independent_fk(rig.actual());
  EXPECT_LT(pos_err_m(X_BT, X_BE), 1e-5);
  EXPECT_LT(rot_err_rad(X_BT, X_BE), 1e-5);
  EXPECT_TRUE(inside_limits(rig.actual()));

  const auto& c = rig.loop.counters();
  EXPECT_EQ(c.cycles, static_cast<std::uint64_t>(kCycles));
  EXPECT_EQ(c.holds, 0u);
  EXPECT_EQ(c.bus_errors, 0u);
  EXPECT_EQ(c.bus_retries, 0u);
  EXPECT_EQ(c.invalid_inputs, 0u);
  EXPECT_EQ(c.overruns, 0u);
  EXPECT_EQ(rig.bus.cycles(), static_cast<std::uint64_t>(kCycles));  // one read per cycle
}

// ---------------------------------------------------------------------------------------------
// 2. Bus faults: hold the last command, name the joint, resume after clearing.

TEST(ControlLoop, BusFaultHoldsTheLastCommandNamesTheJointAndResumesAfterClearing) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  const Eigen::Matrix4d X_BT = fk(goal_q());
  const auto target = target_of(goal_q());
  EmptyScene scene;
  int k = 0;
  // Moving toward the target (not there yet after 10 cycles).
  const Report before = run_cycles(rig.loop, k, 10, target, scene);
  ASSERT_EQ(before.status, cfik::Status::off_target);
  const Q q_last_cmd = before.q_command;
  // The LoopbackBus holds a faulted joint where it stands now: at what cycle 9 read, i.e. the
  // command of cycle 8. The other joints go on to the command of cycle 9.
  constexpr int kFaultJoint = 3;
  const double q_fault_joint_rad = before.q_measured[kFaultJoint];
  ASSERT_EQ(rig.bus.inject_fault(kFaultJoint, hal::JointHealth::drive_fault, 0x2310), hal::Result::ok);

  // drive_fault has severity error: read() returns error, every cycle holds.
  const auto c0 = rig.loop.counters();
  constexpr int kFaulted = 10;
  Q q_actual_first{};
  for (int i = 0; i < kFaulted; ++i, ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::error) << "faulted cycle " << i;
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_EQ(rep.faulty_joint, kFaultJoint);
    EXPECT_EQ(rep.health, hal::JointHealth::drive_fault);
    // No new target: exactly the last command again.
    EXPECT_EQ(rep.q_command, q_last_cmd) << "faulted cycle " << i;
    EXPECT_EQ(rep.q_measured[kFaultJoint], q_fault_joint_rad);
    // The arm does not move while faulted: the healthy joints reached the last command in the
    // first faulted cycle and stay there, the faulted one never moves.
    const Q q_actual = rig.actual();
    if (i == 0) {
      q_actual_first = q_actual;
      for (int j = 0; j < kDof; ++j) {
        EXPECT_EQ(q_actual[j], j == kFaultJoint ? q_fault_joint_rad : q_last_cmd[j]) << "joint " << j;
      }
    } else {
      EXPECT_EQ(q_actual, q_actual_first) << "faulted cycle " << i;
    }
  }
  auto c1 = rig.loop.counters();
  EXPECT_EQ(c1.bus_errors - c0.bus_errors, static_cast<std::uint64_t>(kFaulted));
  EXPECT_EQ(c1.holds - c0.holds, static_cast<std::uint64_t>(kFaulted));
  EXPECT_EQ(c1.bus_retries, c0.bus_retries);
  EXPECT_EQ(c1.invalid_inputs, 0u);

  // A transient health code (stale -> retry) on another joint: hold too, counted as a retry.
  ASSERT_EQ(rig.bus.clear_fault(kFaultJoint), hal::Result::ok);
  ASSERT_EQ(rig.bus.inject_fault(5, hal::JointHealth::stale), hal::Result::ok);
  for (int i = 0; i < 3; ++i, ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::retry);
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_EQ(rep.faulty_joint, 5);
    EXPECT_EQ(rep.health, hal::JointHealth::stale);
    EXPECT_EQ(rep.q_command, q_last_cmd);
  }
  const auto c2 = rig.loop.counters();
  EXPECT_EQ(c2.bus_retries - c1.bus_retries, 3u);
  EXPECT_EQ(c2.bus_errors, c1.bus_errors);
  EXPECT_EQ(c2.holds - c1.holds, 3u);

  // Two joints faulted at once: the report names the first (lowest index), with its health.
  ASSERT_EQ(rig.bus.inject_fault(6, hal::JointHealth::timeout), hal::Result::ok);
  {
    const Report& rep = rig.loop.cycle(at_us(k++), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::error);  // the worse of retry (joint 5) and error (joint 6)
    EXPECT_EQ(rep.faulty_joint, 5);
    EXPECT_EQ(rep.health, hal::JointHealth::stale);
    EXPECT_EQ(rep.q_command, q_last_cmd);
  }
  ASSERT_EQ(rig.bus.clear_fault(6), hal::Result::ok);
  const auto c3 = rig.loop.counters();
  EXPECT_EQ(c3.bus_errors - c2.bus_errors, 1u);

  // Cleared: tracking resumes from where the joints stand and converges.
  ASSERT_EQ(rig.bus.clear_fault(5), hal::Result::ok);
  bool converged = false;
  for (int i = 0; i < 400; ++i, ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    // The loopback moves at read(): after the cycle, its true position is what it reported
    // (no offset injected).
    const Q q_read = rig.actual();
    ASSERT_EQ(rep.bus, hal::Result::ok);
    ASSERT_EQ(rep.faulty_joint, -1);
    ASSERT_TRUE(rep.status == cfik::Status::converged || rep.status == cfik::Status::off_target)
        << cfik::to_string(rep.status);
    ASSERT_TRUE(inside_limits(rep.q_command));
    ASSERT_TRUE(within_velocity_limits(rep.q_command, q_read)) << "resumed cycle " << i;
    converged = rep.status == cfik::Status::converged;
  }
  EXPECT_TRUE(converged);
  const Eigen::Matrix4d X_BE = independent_fk(rig.actual());  // ground truth, as in Converges...()
  EXPECT_LT(pos_err_m(X_BT, X_BE), 1e-5);
  EXPECT_LT(rot_err_rad(X_BT, X_BE), 1e-5);
  EXPECT_EQ(rig.loop.counters().holds, c3.holds);
  EXPECT_EQ(rig.loop.counters().cycles, static_cast<std::uint64_t>(k));
}

// Before any accepted command there is no position to hold: nothing is written (the drives keep
// their own position), and the report shows the measured position as its command.
TEST(ControlLoop, BusFaultBeforeTheFirstCommandWritesNothing) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  ASSERT_EQ(rig.bus.inject_fault(0, hal::JointHealth::timeout), hal::Result::ok);
  EmptyScene scene;
  const Report& rep = rig.loop.cycle(0, target_of(goal_q()), scene);
  EXPECT_EQ(rep.bus, hal::Result::error);
  EXPECT_EQ(rep.status, cfik::Status::hold);
  EXPECT_EQ(rep.faulty_joint, 0);
  EXPECT_EQ(rep.q_command, start_q());
  EXPECT_FALSE(rep.sent);
  EXPECT_EQ(rig.bus.writes(), 0u) << "the bus was written to";
  EXPECT_EQ(rig.actual(), start_q());
  EXPECT_EQ(rig.loop.counters().bus_errors, 1u);
  EXPECT_EQ(rig.loop.counters().holds, 1u);
}

// ---------------------------------------------------------------------------------------------
// 3. Invalid targets: invalid_input, the arm stays where it is.

void expect_invalid_target_holds(const cfik::Target<double>& bad, const char* what) {
  SCOPED_TRACE(what);
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  const auto good = target_of(goal_q());
  EmptyScene scene;
  int k = 0;
  // An invalid target in the very first cycle: the measured (= start) position is commanded.
  {
    const Report& rep = rig.loop.cycle(at_us(k++), bad, scene);
    EXPECT_EQ(rep.status, cfik::Status::invalid_input);
    EXPECT_EQ(rep.bus, hal::Result::ok);
    EXPECT_EQ(rep.q_command, start_q());
  }
  // Moving, then invalid targets: the command is the measured position, which is the last
  // command (one-cycle delay), so the arm stops dead and stays.
  Report moving{};
  for (int i = 0; i < 10; ++i) moving = rig.loop.cycle(at_us(k++), good, scene);
  ASSERT_EQ(moving.status, cfik::Status::off_target);
  ASSERT_NE(moving.q_command, moving.q_measured);  // it really was moving
  const Q q_stop = moving.q_command;
  const auto c0 = rig.loop.counters();
  constexpr int kBad = 5;
  for (int i = 0; i < kBad; ++i) {
    const Report& rep = rig.loop.cycle(at_us(k++), bad, scene);
    EXPECT_EQ(rep.status, cfik::Status::invalid_input) << "cycle " << i;
    EXPECT_EQ(rep.bus, hal::Result::ok);
    EXPECT_EQ(rep.q_measured, q_stop);
    EXPECT_EQ(rep.q_command, rep.q_measured);
    EXPECT_EQ(rig.actual(), q_stop);
  }
  const auto c1 = rig.loop.counters();
  EXPECT_EQ(c1.invalid_inputs - c0.invalid_inputs, static_cast<std::uint64_t>(kBad));
  EXPECT_EQ(c1.holds - c0.holds, static_cast<std::uint64_t>(kBad));
  EXPECT_EQ(c1.bus_errors + c1.bus_retries, 0u);
  // After the last invalid cycle the bus reads its command: still the stop position.
  rig.loop.cycle(at_us(k++), good, scene);
  EXPECT_EQ(rig.loop.last_report().q_measured, q_stop);
  EXPECT_EQ(rig.loop.last_report().status, cfik::Status::off_target);
}

TEST(ControlLoop, NanTargetPositionHolds) {
  auto t = target_of(goal_q());
  t.X_BT.p.y() = std::numeric_limits<double>::quiet_NaN();
  expect_invalid_target_holds(t, "NaN p_BT");
}

TEST(ControlLoop, NanTargetRotationHolds) {
  auto t = target_of(goal_q());
  t.X_BT.R(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_invalid_target_holds(t, "NaN R_BT");
}

TEST(ControlLoop, NonOrthonormalTargetRotationHolds) {
  // Target::X_BT holds a rotation matrix (no quaternion); scaled by 1.001 it is off by 2e-3 in
  // R^T R - I, far beyond the 1e-6 the solver accepts.
  auto t = target_of(goal_q());
  t.X_BT.R *= 1.001;
  expect_invalid_target_holds(t, "scaled R_BT");
}

TEST(ControlLoop, BadPointTaskHolds) {
  auto t = target_of(goal_q());
  t.n_tasks = 1;
  t.tasks[0].point = iw::points::kCount;  // one past the model's named points
  expect_invalid_target_holds(t, "point task index out of range");
}

// ---------------------------------------------------------------------------------------------
// 3b. The solver's own hold, and an inactive bus.

TEST(ControlLoop, SolverHoldCommandsTheMeasuredPositionAndCountsAHold) {
  // A sphere heading at iiwa7's base sphere B (fixed to link 0): no joint motion lowers the
  // predicted collision, so the only answer is to stand still.
  Q q;
  q << 0.2, 0.5, 0.1, -1.2, 0.3, 0.8, 0.0;
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(q));
  auto target = target_of(q);
  target.X_BT.p.x() += 0.2;  // the arm would like to move
  SmallScene scene;
  cfik::SphereObstacle<double> o;
  o.p_B = V3(-0.8, 0.0, 0.08);  // level with the base sphere, behind the arm
  o.v_B = V3(0.5, 0.0, 0.0);
  o.radius_m = 0.1;
  ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  const Report& rep = rig.loop.cycle(0, target, scene);
  EXPECT_EQ(rep.bus, hal::Result::ok);
  EXPECT_EQ(rep.status, cfik::Status::hold);
  EXPECT_EQ(rep.q_command, q);
  EXPECT_EQ(rig.loop.counters().holds, 1u);
  EXPECT_EQ(rig.loop.counters().invalid_inputs, 0u);
  EXPECT_EQ(rig.loop.counters().bus_errors + rig.loop.counters().bus_retries, 0u);
}

TEST(ControlLoop, InactiveBusIsNotCommandedButTheReportSaysWhatWouldHaveBeenSent) {
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  ASSERT_EQ(rig.bus.deactivate(), hal::Result::ok);
  EmptyScene scene;
  const auto target = target_of(goal_q());
  for (int k = 0; k < 5; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::ok);  // an inactive bus may be read
    EXPECT_EQ(rep.status, cfik::Status::off_target);
    EXPECT_NE(rep.q_command, rep.q_measured);  // it would move ...
    EXPECT_EQ(rep.q_measured, start_q());      // ... but nothing was sent
    EXPECT_FALSE(rep.sent);
    EXPECT_EQ(rig.actual(), start_q());
  }
  // An inactive bus refuses write() before its backend, so a loop that tried would not show in
  // the bus's write count but in write_errors (checked at the end).
  // Active again, and the first cycle is a fault: none of the commands above was sent, so there
  // is nothing to hold and nothing is written (the drives keep their own position).
  ASSERT_EQ(rig.bus.activate(), hal::Result::ok);
  ASSERT_EQ(rig.bus.inject_fault(6, hal::JointHealth::stale), hal::Result::ok);
  for (int k = 5; k < 8; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::retry);
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_FALSE(rep.sent);
    EXPECT_EQ(rep.q_command, start_q());  // the report shows the measured position
    EXPECT_EQ(rig.actual(), start_q()) << "cycle " << k;
    EXPECT_EQ(rig.bus.writes(), 0u) << "cycle " << k << ": the bus was written to";
  }
  EXPECT_EQ(rig.loop.counters().write_errors, 0u);
}

// The loop and the bus disagree about the period (either way): every cycle is a bus error, no
// solver call, nothing is written (there is no accepted command to hold), the arm stays.
TEST(ControlLoop, ABusConfiguredForAnotherPeriodIsABusErrorAndTheArmStays) {
  for (const std::uint32_t bus_period_us : {kPeriodUs / 10, kPeriodUs * 2, kPeriodUs + 1}) {
    Rig rig;
    hal::BusConfig bc = bus_config(start_q());
    bc.cycle_period_us = bus_period_us;
    ASSERT_EQ(rig.bus.configure(bc), hal::Result::ok);
    ASSERT_EQ(rig.bus.activate(), hal::Result::ok);
    EmptyScene scene;
    constexpr int kCycles = 5;
    for (int k = 0; k < kCycles; ++k) {
      const Report& rep = rig.loop.cycle(at_us(k), target_of(goal_q()), scene);
      EXPECT_TRUE(rep.period_mismatch) << bus_period_us;
      EXPECT_EQ(rep.bus, hal::Result::error);
      EXPECT_EQ(rep.status, cfik::Status::hold);
      EXPECT_EQ(rep.solve.iterations, 0);  // the solver was not called
      EXPECT_FALSE(rep.sent);
      EXPECT_EQ(rig.actual(), start_q()) << "cycle " << k;
    }
    EXPECT_EQ(rig.loop.counters().bus_errors, static_cast<std::uint64_t>(kCycles));
    EXPECT_EQ(rig.loop.counters().holds, static_cast<std::uint64_t>(kCycles));
  }
  // The same rig with equal periods moves (the check above is not always on).
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  EmptyScene scene;
  const Report& rep = rig.loop.cycle(at_us(0), target_of(goal_q()), scene);
  EXPECT_FALSE(rep.period_mismatch);
  EXPECT_TRUE(rep.sent);
  EXPECT_NE(rep.q_command, start_q());
}

// ---------------------------------------------------------------------------------------------
// 4. A measurement just beyond a limit is clamped, not refused.

TEST(ControlLoop, MeasurementJustBeyondALimitIsClampedNotInvalid) {
  // Joint 1 stands exactly at its upper limit and reads 1e-6 rad beyond it; joint 3 stands at
  // its lower limit and reads 1e-6 below it (encoder quantisation). 1e-6 is far more than the
  // solver's 1e-9 tolerance on its input.
  Q q_start = start_q();
  q_start[1] = Chain::kQMax[1];
  q_start[3] = Chain::kQMin[3];
  constexpr double kBeyond_rad = 1e-6;
  {  // Without the loop's clamp the solver would refuse this measurement.
    Q q_read = q_start;
    q_read[1] += kBeyond_rad;
    q_read[3] -= kBeyond_rad;
    cfik::Solver<Chain, Spheres, double> solver;
    Q q_cmd;
    EXPECT_EQ(solver.track(target_of(start_q()), q_read, kDt_s, q_cmd).status, cfik::Status::invalid_input);
  }
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(q_start));
  ASSERT_EQ(rig.bus.set_position_offset(1, kBeyond_rad), hal::Result::ok);
  ASSERT_EQ(rig.bus.set_position_offset(3, -kBeyond_rad), hal::Result::ok);
  // A reachable target away from the limits: the arm has to move off them.
  const auto target = target_of(start_q());
  EmptyScene scene;
  bool converged = false;
  for (int k = 0; k < 400; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    // What the bus reported: its true position (the loopback moves at read()) plus the offsets.
    Q q_read = rig.actual();
    q_read[1] += kBeyond_rad;
    q_read[3] -= kBeyond_rad;
    ASSERT_EQ(rep.bus, hal::Result::ok);
    ASSERT_EQ(rep.refused_joint, -1);
    ASSERT_NE(rep.status, cfik::Status::invalid_input) << "cycle " << k;
    ASSERT_NE(rep.status, cfik::Status::hold) << "cycle " << k;
    if (k == 0) {
      // Clamped exactly onto the limits; the other joints as read.
      EXPECT_EQ(rep.q_measured[1], Chain::kQMax[1]);
      EXPECT_EQ(rep.q_measured[3], Chain::kQMin[3]);
      EXPECT_EQ(rep.q_measured[0], q_start[0]);
    }
    ASSERT_TRUE(inside_limits(rep.q_measured));
    ASSERT_TRUE(inside_limits(rep.q_command)) << "cycle " << k << ": " << rep.q_command.transpose();
    // Within v_max dt of the clamped value, so within v_max dt + the clamp of the reading.
    ASSERT_TRUE(within_velocity_limits(rep.q_command, q_read, kBeyond_rad)) << "cycle " << k;
    converged = rep.status == cfik::Status::converged;
  }
  EXPECT_TRUE(converged);
  EXPECT_EQ(rig.loop.counters().invalid_inputs, 0u);
  EXPECT_EQ(rig.loop.counters().holds, 0u);
}

// At 1 kHz v_max dt is 1.71 mrad for iiwa A1, close to the default limit tolerance (1 mrad).
// A reading 0.9 mrad past the limit is clamped for the solver, whose command is within v_max dt
// of the clamped value: up to 2.6 mrad (1.5 v_max dt) from the reading before the loop bounded
// it again. Every command, tracking or holding (a NaN target), must be within v_max dt of the
// reading itself and inside the limits. With a wider tolerance and a reading beyond the limit by
// more than v_max dt, the command is the reading moved v_max dt back towards the limit.
TEST(ControlLoop, CommandsStayWithinVmaxDtOfAReadingBeyondALimit) {
  constexpr std::uint32_t kFastUs = 1000;
  const double dt = static_cast<double>(kFastUs) * 1e-6;
  const double vd0 = Chain::kVMax[0] * dt;
  auto run = [&](double beyond_rad, double tolerance_rad, bool nan_target, int cycles) {
    cfik::ControlLoopConfig<double> cfg = loop_config();
    cfg.period_us = kFastUs;
    cfg.limit_tolerance_rad = tolerance_rad;
    Rig rig(cfg);
    Q q_start = start_q();
    q_start[0] = Chain::kQMax[0];
    hal::BusConfig bc = bus_config(q_start);
    bc.cycle_period_us = kFastUs;
    ASSERT_EQ(rig.bus.configure(bc), hal::Result::ok);
    ASSERT_EQ(rig.bus.activate(), hal::Result::ok);
    ASSERT_EQ(rig.bus.set_position_offset(0, beyond_rad), hal::Result::ok);
    auto target = target_of(start_q());  // joint 0 wants to leave its upper limit
    if (nan_target) target.X_BT.p.x() = std::numeric_limits<double>::quiet_NaN();
    EmptyScene scene;
    for (int k = 0; k < cycles; ++k) {
      const Report& rep = rig.loop.cycle(static_cast<std::uint64_t>(k) * kFastUs, target, scene);
      // What the bus reported: its true position (the loopback moves at read()) plus the offset.
      Q q_read = rig.actual();
      q_read[0] += beyond_rad;
      ASSERT_EQ(rep.bus, hal::Result::ok) << "cycle " << k;
      ASSERT_TRUE(rep.sent) << "cycle " << k;
      if (nan_target) {
        ASSERT_EQ(rep.status, cfik::Status::invalid_input) << "cycle " << k;
      }
      for (int j = 0; j < kDof; ++j) {
        const auto u = static_cast<std::size_t>(j);
        EXPECT_LE(std::abs(rep.q_command[j] - q_read[j]), Chain::kVMax[u] * dt + kStepTol_rad)
            << "cycle " << k << " joint " << j;
      }
      if (beyond_rad <= vd0) {
        EXPECT_TRUE(inside_limits(rep.q_command)) << "cycle " << k << ": " << rep.q_command.transpose();
      } else {
        EXPECT_DOUBLE_EQ(rep.q_command[0], q_read[0] - vd0) << "back towards the limit by v_max dt";
      }
    }
  };
  run(0.9e-3, 1e-3, false, 50);
  run(0.9e-3, 1e-3, true, 5);
  run(3e-3, 5e-3, false, 1);
}

TEST(ControlLoop, MeasurementFarBeyondALimitIsRefusedAndTheArmHolds) {
  // Joint 1 stands 0.05 rad inside its upper limit; then its reading gains 0.2 rad (an encoder
  // offset fault): 0.15 rad beyond the limit, far more than limit_tolerance_rad. Clamping it
  // would put the solver's velocity box 0.15 rad from the real joint, and the command with it.
  const double tol = cfik::ControlLoopConfig<double>{}.limit_tolerance_rad;
  ASSERT_GT(tol, 0.0);
  ASSERT_LT(tol, 0.15);
  Q q0 = start_q();
  q0[1] = Chain::kQMax[1] - 0.05;
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(q0));
  const auto target = target_of(goal_q());
  EmptyScene scene;
  int k = 0;
  const Report good = run_cycles(rig.loop, k, 3, target, scene);
  ASSERT_EQ(good.status, cfik::Status::off_target);
  ASSERT_TRUE(good.sent);
  ASSERT_EQ(rig.bus.set_position_offset(1, 0.2), hal::Result::ok);
  ASSERT_GT(rig.actual()[1] + 0.2, Chain::kQMax[1] + tol);
  const auto c0 = rig.loop.counters();
  for (int i = 0; i < 5; ++i, ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::error) << "cycle " << k;
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_EQ(rep.refused_joint, 1);
    EXPECT_EQ(rep.faulty_joint, -1);  // the drive itself reports ok
    EXPECT_EQ(rep.q_command, good.q_command);  // the last accepted command again
    EXPECT_TRUE(rep.sent);
    // The loopback carries out a command one cycle later: the arm stands at the last good one.
    EXPECT_EQ(rig.actual(), good.q_command) << "cycle " << k;
  }
  EXPECT_EQ(rig.loop.counters().bus_errors - c0.bus_errors, 5u);
  EXPECT_EQ(rig.loop.counters().holds - c0.holds, 5u);

  // Half the tolerance beyond the limit: clamped and tracked, the command within v_max dt + the
  // clamp of the reading.
  const double offset = Chain::kQMax[1] + 0.5 * tol - rig.actual()[1];
  ASSERT_EQ(rig.bus.set_position_offset(1, offset), hal::Result::ok);
  {
    const Report& rep = rig.loop.cycle(at_us(k++), target, scene);
    Q q_read = rig.actual();  // the loopback moves at read(): what it reported, less the offset
    q_read[1] += offset;
    EXPECT_EQ(rep.bus, hal::Result::ok);
    EXPECT_EQ(rep.refused_joint, -1);
    EXPECT_EQ(rep.q_measured[1], Chain::kQMax[1]);
    EXPECT_EQ(rep.status, cfik::Status::off_target);
    EXPECT_TRUE(within_velocity_limits(rep.q_command, q_read, 0.5 * tol));
  }
}

TEST(ControlLoop, ArmStartingFarBeyondALimitIsNeverCommanded) {
  // Even with a NaN target (which alone would be invalid_input): the refused reading comes first.
  Q q0 = start_q();
  q0[1] = Chain::kQMax[1] + 0.2;
  Rig rig;
  ASSERT_NO_FATAL_FAILURE(rig.start(q0));
  EmptyScene scene;
  auto bad = target_of(goal_q());
  bad.X_BT.p.x() = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 4; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), k % 2 == 0 ? target_of(goal_q()) : bad, scene);
    EXPECT_EQ(rep.bus, hal::Result::error);
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_EQ(rep.refused_joint, 1);
    EXPECT_FALSE(rep.sent);
    EXPECT_EQ(rig.actual(), q0) << "cycle " << k;
  }
  EXPECT_EQ(rig.loop.counters().invalid_inputs, 0u);
  // A NaN tolerance refuses every reading outside the limits, however close.
  cfik::ControlLoopConfig<double> cfg = loop_config();
  cfg.limit_tolerance_rad = std::numeric_limits<double>::quiet_NaN();
  Q q1 = start_q();
  q1[1] = Chain::kQMax[1];
  Rig rig2(cfg);
  ASSERT_NO_FATAL_FAILURE(rig2.start(q1));
  ASSERT_EQ(rig2.bus.set_position_offset(1, 1e-9), hal::Result::ok);
  EXPECT_EQ(rig2.loop.cycle(0, target_of(goal_q()), scene).refused_joint, 1);
}

// ---------------------------------------------------------------------------------------------
// 5. A non-finite measurement is a bus fault.

/// A bus whose joints stand still at their initial positions (commands are recorded, not
/// followed) and that reports a NaN position for one joint with healthy status.
class NanPositionBus final : public hal::JointBus {
 public:
  int nan_joint = -1;  ///< -1: every position finite
  hal::Result write_result = hal::Result::ok;  ///< what on_write answers (error: nothing taken)
  bool follow = false;  ///< an accepted command becomes the position (else they stand still)
  int writes = 0;
  hal::JointCommand written[hal::kMaxJoints]{};

 protected:
  hal::Result on_configure(const hal::BusConfig& config) override {
    n_ = config.joint_count;
    for (std::size_t i = 0; i < n_; ++i) position_rad_[i] = config.initial_position_rad[i];
    return hal::Result::ok;
  }
  hal::Result on_activate() override { return hal::Result::ok; }
  hal::Result on_read(std::uint64_t /*now_us*/, hal::JointState* states) override {
    for (std::size_t i = 0; i < n_; ++i) {
      states[i] = hal::JointState{};
      states[i].position_rad = static_cast<int>(i) == nan_joint ? std::numeric_limits<double>::quiet_NaN()
                                                                : position_rad_[i];
    }
    return hal::Result::ok;
  }
  hal::Result on_write(std::uint64_t /*now_us*/, const hal::JointCommand* commands) override {
    if (write_result != hal::Result::ok) return write_result;
    for (std::size_t i = 0; i < n_; ++i) written[i] = commands[i];
    if (follow) {
      for (std::size_t i = 0; i < n_; ++i) position_rad_[i] = commands[i].position_rad;
    }
    ++writes;
    return hal::Result::ok;
  }
  hal::Result on_deactivate() override { return hal::Result::ok; }
  hal::Result on_cleanup() override { return hal::Result::ok; }

 private:
  std::size_t n_ = 0;
  double position_rad_[hal::kMaxJoints] = {};
};

TEST(ControlLoop, NanMeasuredPositionIsABusErrorWithAFiniteCommand) {
  constexpr int kNanJoint = 2;
  hal::SimulatedClock stopwatch;
  EmptyScene scene;
  const auto target = target_of(goal_q());
  auto check_written = [](const NanPositionBus& bus, const Q& q_cmd) {
    for (int j = 0; j < kDof; ++j) EXPECT_EQ(bus.written[j].position_rad, q_cmd[j]) << "joint " << j;
  };

  {  // NaN from the first cycle: nothing commanded yet.
    NanPositionBus bus;
    ASSERT_EQ(bus.configure(bus_config(start_q())), hal::Result::ok);
    ASSERT_EQ(bus.activate(), hal::Result::ok);
    bus.nan_joint = kNanJoint;
    Loop loop(bus, stopwatch, loop_config());
    const Report& rep = loop.cycle(0, target, scene);
    EXPECT_EQ(rep.bus, hal::Result::error);
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_TRUE(rep.q_command.allFinite()) << rep.q_command.transpose();
    EXPECT_TRUE(inside_limits(rep.q_command)) << rep.q_command.transpose();
    // The finite joints are held where they were measured.
    for (int j = 0; j < kDof; ++j) {
      if (j != kNanJoint) {
        EXPECT_EQ(rep.q_command[j], start_q()[j]) << "joint " << j;
      }
    }
    // Nothing was commanded yet, so there is no trusted position to hold: the loop writes
    // nothing (joint 2's placeholder would otherwise send the drive to it).
    EXPECT_EQ(bus.writes, 0);
    EXPECT_EQ(loop.counters().bus_errors, 1u);
    EXPECT_EQ(loop.counters().holds, 1u);
  }
  {  // NaN after good cycles: the last command again.
    NanPositionBus bus;
    ASSERT_EQ(bus.configure(bus_config(start_q())), hal::Result::ok);
    ASSERT_EQ(bus.activate(), hal::Result::ok);
    Loop loop(bus, stopwatch, loop_config());
    int k0 = 0;
    const Report good = run_cycles(loop, k0, 3, target, scene);
    ASSERT_EQ(good.status, cfik::Status::off_target);
    bus.nan_joint = kNanJoint;
    for (int k = 3; k < 6; ++k) {
      const Report& rep = loop.cycle(at_us(k), target, scene);
      EXPECT_EQ(rep.bus, hal::Result::error);
      EXPECT_EQ(rep.status, cfik::Status::hold);
      EXPECT_EQ(rep.q_command, good.q_command);
      EXPECT_TRUE(inside_limits(rep.q_command));
      check_written(bus, rep.q_command);
    }
    EXPECT_EQ(bus.writes, 6);
    EXPECT_EQ(loop.counters().bus_errors, 3u);
    EXPECT_EQ(loop.counters().holds, 3u);
  }
}

TEST(ControlLoop, AWriteTheBusRefusesIsAHoldAndTheLastAcceptedCommandStaysTheHoldPosition) {
  hal::SimulatedClock stopwatch;
  EmptyScene scene;
  const auto target = target_of(goal_q());
  NanPositionBus bus;
  bus.follow = true;
  ASSERT_EQ(bus.configure(bus_config(start_q())), hal::Result::ok);
  ASSERT_EQ(bus.activate(), hal::Result::ok);
  Loop loop(bus, stopwatch, loop_config());
  int k = 0;
  const Report good = run_cycles(loop, k, 3, target, scene);
  ASSERT_EQ(good.status, cfik::Status::off_target);
  ASSERT_TRUE(good.sent);
  ASSERT_EQ(bus.writes, 3);
  bus.write_result = hal::Result::error;  // e.g. a tx failure
  for (; k < 5; ++k) {
    const Report& rep = loop.cycle(at_us(k), target, scene);
    EXPECT_EQ(rep.bus, hal::Result::ok);
    EXPECT_EQ(rep.solve.status, cfik::Status::off_target);  // the solver had a step ...
    EXPECT_EQ(rep.write, hal::Result::error);                // ... the bus did not take it
    EXPECT_FALSE(rep.sent);
    EXPECT_EQ(rep.status, cfik::Status::hold);
    EXPECT_NE(rep.q_command, good.q_command);
  }
  EXPECT_EQ(loop.counters().write_errors, 2u);
  EXPECT_EQ(loop.counters().holds, 2u);
  EXPECT_EQ(bus.writes, 3);
  // Writes work again but a reading fails: the hold position is the last command the bus took.
  bus.write_result = hal::Result::ok;
  bus.nan_joint = 2;
  const Report& rep = loop.cycle(at_us(k++), target, scene);
  EXPECT_EQ(rep.bus, hal::Result::error);
  EXPECT_EQ(rep.refused_joint, 2);
  EXPECT_EQ(rep.q_command, good.q_command);
  EXPECT_TRUE(rep.sent);
  for (int j = 0; j < kDof; ++j) EXPECT_EQ(bus.written[j].position_rad, good.q_command[j]) << "joint " << j;
  // The refused command was not carried out, so the next call is not warm-started from it.
  bus.nan_joint = -1;
  EXPECT_EQ(loop.cycle(at_us(k++), target, scene).previous.status, cfik::Status::invalid_input);
  // A NaN target whose hold the bus refuses is still an invalid input (the refused write turns
  // the status into hold, which the counter used to see instead).
  const std::uint64_t invalid_before = loop.counters().invalid_inputs;
  bus.write_result = hal::Result::error;
  auto nan_target = target;
  nan_target.X_BT.p.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(loop.cycle(at_us(k++), nan_target, scene).status, cfik::Status::hold);
  EXPECT_EQ(loop.counters().invalid_inputs, invalid_before + 1);
}

// ---------------------------------------------------------------------------------------------
// 6. Overruns, measured with the stopwatch.

/// A stopwatch whose every now_us() call is step_us later than the previous one: a cycle (two
/// calls) then takes exactly step_us.
class SteppingClock final : public hal::Clock {
 public:
  explicit SteppingClock(std::uint64_t step_us) : step_us_(step_us) {}
  std::uint64_t now_us() noexcept override { return now_us_ += step_us_; }
  void sleep_until_us(std::uint64_t deadline_us) noexcept override {
    if (deadline_us > now_us_) now_us_ = deadline_us;
  }

 private:
  std::uint64_t step_us_;
  std::uint64_t now_us_ = 0;
};

std::uint64_t overruns_with(hal::Clock& stopwatch, int cycles, std::uint32_t* step_us = nullptr,
                            bool* last_overrun = nullptr) {
  hal::LoopbackBus bus;
  EXPECT_EQ(bus.configure(bus_config(start_q())), hal::Result::ok);
  EXPECT_EQ(bus.activate(), hal::Result::ok);
  Loop loop(bus, stopwatch, loop_config());
  EmptyScene scene;
  const auto target = target_of(goal_q());
  for (int k = 0; k < cycles; ++k) loop.cycle(at_us(k), target, scene);
  if (step_us != nullptr) *step_us = loop.last_report().step_us;
  if (last_overrun != nullptr) *last_overrun = loop.last_report().overrun;
  EXPECT_EQ(loop.counters().cycles, static_cast<std::uint64_t>(cycles));
  return loop.counters().overruns;
}

TEST(ControlLoop, OverrunsCountCyclesLongerThanThePeriod) {
  std::uint32_t step_us = 0;
  bool overrun = false;
  {
    SteppingClock slow(kPeriodUs + 1);
    EXPECT_EQ(overruns_with(slow, 5, &step_us, &overrun), 5u);
    EXPECT_EQ(step_us, kPeriodUs + 1);
    EXPECT_TRUE(overrun);
  }
  {  // Exactly one period is not longer than the period.
    SteppingClock exact(kPeriodUs);
    EXPECT_EQ(overruns_with(exact, 5, &step_us, &overrun), 0u);
    EXPECT_EQ(step_us, kPeriodUs);
    EXPECT_FALSE(overrun);
  }
  {  // A cycle longer than 2^32 us (71 min): the report saturates, the overrun still counts.
    SteppingClock stalled(std::uint64_t{1} << 33);
    EXPECT_EQ(overruns_with(stalled, 2, &step_us, &overrun), 2u);
    EXPECT_EQ(step_us, std::numeric_limits<std::uint32_t>::max());
    EXPECT_TRUE(overrun);
  }
  {  // Simulated time does not move by itself: every cycle takes 0 us.
    hal::SimulatedClock frozen;
    frozen.advance_us(123456);
    EXPECT_EQ(overruns_with(frozen, 5, &step_us), 0u);
    EXPECT_EQ(step_us, 0u);
  }
}

// ---------------------------------------------------------------------------------------------
// 7. The fixed-rate runner: absolute deadlines.

TEST(RunFixedRate, RunsAtAbsoluteDeadlinesAndALateCycleDoesNotShiftLaterOnes) {
  constexpr std::uint64_t kT0_us = 1234567;
  constexpr std::uint64_t kP = kPeriodUs;
  const auto target = target_of(goal_q());
  EmptyScene scene;

  {  // On time: every cycle starts at t0 + k P.
    hal::SimulatedClock clock;
    clock.advance_us(kT0_us);
    Rig rig;
    ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
    std::vector<std::uint64_t> deadline_us, start_us;
    int reports = 0;
    const auto timing = cfik::run_fixed_rate(
        clock, rig.loop, scene, 50,
        [&](std::uint64_t now_us, cfik::Target<double>& t, EmptyScene&) {
          deadline_us.push_back(now_us);
          start_us.push_back(clock.now_us());
          t = target;
          // Every fifth cycle a NaN target: the report then says invalid_input, which shows
          // that the cycle ran on the provider's target (a default Target is valid).
          if (deadline_us.size() % 5 == 0) t.X_BT.p.z() = std::numeric_limits<double>::quiet_NaN();
        },
        [&](const Report& rep) {
          ++reports;
          const bool nan_cycle = reports % 5 == 0;
          EXPECT_EQ(rep.status == cfik::Status::invalid_input, nan_cycle) << "cycle " << reports;
        });
    EXPECT_EQ(timing.cycles, 50u);
    EXPECT_EQ(timing.late_cycles, 0u);
    EXPECT_EQ(timing.max_lateness_us, 0u);
    EXPECT_EQ(timing.sum_lateness_us, 0u);
    EXPECT_EQ(reports, 50);
    EXPECT_EQ(rig.loop.counters().cycles, 50u);
    ASSERT_EQ(deadline_us.size(), 50u);
    for (std::size_t k = 0; k < deadline_us.size(); ++k) {
      EXPECT_EQ(deadline_us[k], kT0_us + k * kP) << "cycle " << k;
      EXPECT_EQ(start_us[k], kT0_us + k * kP) << "cycle " << k;
    }
    EXPECT_EQ(clock.now_us(), kT0_us + 49 * kP);
  }

  {  // Cycle 10's work takes 2.5 periods (the after callback moves the clock once).
    hal::SimulatedClock clock;
    clock.advance_us(kT0_us);
    Rig rig;
    ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
    std::vector<std::uint64_t> deadline_us, start_us;
    int reports = 0;
    const auto timing = cfik::run_fixed_rate(
        clock, rig.loop, scene, 20,
        [&](std::uint64_t now_us, cfik::Target<double>& t, EmptyScene&) {
          deadline_us.push_back(now_us);
          start_us.push_back(clock.now_us());
          t = target;
        },
        [&](const Report&) {
          if (reports++ == 10) clock.advance_us(5 * kP / 2);
        });
    // By hand: cycle 10 starts at t0 + 10P and ends at t0 + 12.5P. Cycle 11 (deadline t0 + 11P)
    // starts at once, 1.5P = 15000 us late (> one period: a late cycle); cycle 12 (deadline
    // t0 + 12P) also at once, 0.5P = 5000 us late (not > one period); cycle 13 waits for its
    // own deadline t0 + 13P, not for t0 + 12.5P + P.
    EXPECT_EQ(timing.cycles, 20u);
    EXPECT_EQ(timing.late_cycles, 1u);
    EXPECT_EQ(timing.max_lateness_us, 15000u);
    EXPECT_EQ(timing.sum_lateness_us, 20000u);
    ASSERT_EQ(deadline_us.size(), 20u);
    for (std::size_t k = 0; k < deadline_us.size(); ++k) {
      EXPECT_EQ(deadline_us[k], kT0_us + k * kP) << "cycle " << k;
      const std::uint64_t expected_start = (k == 11 || k == 12) ? kT0_us + 10 * kP + 5 * kP / 2 : kT0_us + k * kP;
      EXPECT_EQ(start_us[k], expected_start) << "cycle " << k;
    }
    EXPECT_EQ(clock.now_us(), kT0_us + 19 * kP);
    // The loop's stopwatch is a different clock: the late cycles are not overruns of its work.
    EXPECT_EQ(rig.loop.counters().overruns, 0u);
  }
}

// ---------------------------------------------------------------------------------------------
// 8. Avoidance on / off against a sphere right in the path.

struct Trajectory {
  std::vector<Q> q_actual;  ///< the bus's true joints after each cycle's read
  std::vector<cfik::Status> status;
};

template <class SceneT>
Trajectory run_to(Rig& rig, const Q& q_start, const cfik::Target<double>& target, const SceneT& scene, int cycles) {
  Trajectory tr;
  rig.start(q_start);
  for (int k = 0; k < cycles; ++k) {
    const Report& rep = rig.loop.cycle(at_us(k), target, scene);
    tr.q_actual.push_back(rig.actual());
    tr.status.push_back(rep.status);
  }
  // The last command, as the arm will stand after one more cycle.
  tr.q_actual.push_back(rig.loop.last_report().q_command);
  return tr;
}

TEST(ControlLoop, AvoidanceOffIgnoresTheSceneAvoidanceOnNeverOverlaps) {
  // Swing the arm sideways (joint 1 by 1.2 rad) in a reaching posture.
  Q q_start;
  q_start << 0.0, 0.6, 0.0, -1.2, 0.0, 0.9, 0.0;
  Q q_goal = q_start;
  q_goal[0] += 1.2;
  const auto target = target_of(q_goal);
  constexpr int kCycles = 300;

  // Reference: the path with nothing in the way.
  Trajectory free_path;
  {
    Rig rig(loop_config(true));
    EmptyScene empty;
    free_path = run_to(rig, q_start, target, empty, kCycles);
  }
  ASSERT_EQ(free_path.status.back(), cfik::Status::converged);

  // The obstacle: a static sphere where the tool sphere (T, the last one) passes halfway.
  const int kTool = Spheres::kSpheres - 1;
  const V3 p_BT_start = centres_of(q_start).col(kTool);
  const V3 p_BT_end = centres_of(free_path.q_actual.back()).col(kTool);
  V3 p_BO = p_BT_start;
  double best = -1.0;
  for (const Q& q : free_path.q_actual) {
    const V3 p = centres_of(q).col(kTool);
    const double m = std::min((p - p_BT_start).norm(), (p - p_BT_end).norm());
    if (m > best) {
      best = m;
      p_BO = p;
    }
  }
  constexpr double kRadius_O_m = 0.06;
  SmallScene scene;
  cfik::SphereObstacle<double> o;
  o.p_B = p_BO;
  o.radius_m = kRadius_O_m;
  ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  // The arm starts clear of it, by a real gap.
  const double start_clearance_m = clearance_m(q_start, p_BO, kRadius_O_m);
  ASSERT_GT(start_clearance_m, 0.05);

  {  // Avoidance off: exactly the free path, straight through the obstacle.
    Rig rig(loop_config(false));
    const Trajectory tr = run_to(rig, q_start, target, scene, kCycles);
    ASSERT_EQ(tr.q_actual.size(), free_path.q_actual.size());
    for (std::size_t k = 0; k < tr.q_actual.size(); ++k) {
      ASSERT_LE((tr.q_actual[k] - free_path.q_actual[k]).cwiseAbs().maxCoeff(), 1e-12) << "cycle " << k;
    }
    EXPECT_EQ(tr.status, free_path.status);
    double min_clearance_m = std::numeric_limits<double>::infinity();
    for (const Q& q : tr.q_actual) min_clearance_m = std::min(min_clearance_m, clearance_m(q, p_BO, kRadius_O_m));
    EXPECT_LT(min_clearance_m, 0.0) << "the obstacle is not in the path: the test proves nothing";
  }

  {  // Avoidance on: never overlaps, and still reaches the target.
    Rig rig(loop_config(true));
    const Trajectory tr = run_to(rig, q_start, target, scene, kCycles);
    double min_clearance_m = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < tr.q_actual.size(); ++k) {
      const double d = clearance_m(tr.q_actual[k], p_BO, kRadius_O_m);
      min_clearance_m = std::min(min_clearance_m, d);
      ASSERT_GT(d, 0.0) << "cycle " << k;
      ASSERT_TRUE(inside_limits(tr.q_actual[k]));
    }
    for (const cfik::Status s : tr.status) ASSERT_NE(s, cfik::Status::invalid_input);
    // Not by standing still: the arm gets around the obstacle to the target (the tool sphere
    // ends where the free path's does; measured 2026-12-24: within 1e-4 m, 0.76 m from its start,
    // with 0.3 mm of least clearance on the way).
    const V3 p_BT_last = centres_of(tr.q_actual.back()).col(kTool);
    ASSERT_GT((p_BT_end - p_BT_start).norm(), 0.5);
    EXPECT_LT((p_BT_last - p_BT_end).norm(), 0.01) << "the arm stopped short of the target";
    RecordProperty("min_clearance_um", static_cast<int>(min_clearance_m * 1e6));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The warm start's input: the loop tells each track call what its previous call did.

TEST(ControlLoop, EachTrackCallIsToldThePreviousCallAndABusFaultClearsIt) {
  cfik::ControlLoopConfig<double> cfg = loop_config();
  cfg.solver.track_warm_start = cfik::WarmStart::always;
  Rig rig(cfg);
  ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
  const auto target = target_of(goal_q());
  EmptyScene scene;
  int k = 0;
  Report prev = rig.loop.cycle(at_us(k++), target, scene);
  EXPECT_EQ(prev.previous.status, cfik::Status::invalid_input) << "the first call has no previous";
  for (int i = 0; i < 5; ++i) {
    const Report rep = rig.loop.cycle(at_us(k++), target, scene);
    EXPECT_EQ(rep.previous.q_now, prev.q_measured) << "cycle " << k;
    EXPECT_EQ(rep.previous.q_cmd, prev.q_command) << "cycle " << k;
    EXPECT_EQ(rep.previous.status, prev.status) << "cycle " << k;
    // The previous command was carried out (loopback, no lag): the call was given a usable one.
    EXPECT_EQ(rep.q_measured, prev.q_command) << "cycle " << k;
    prev = rep;
  }
  ASSERT_EQ(rig.bus.inject_fault(2, hal::JointHealth::drive_fault, 0x2310), hal::Result::ok);
  EXPECT_EQ(rig.loop.cycle(at_us(k++), target, scene).status, cfik::Status::hold);
  ASSERT_EQ(rig.bus.clear_fault(2), hal::Result::ok);
  const Report after = rig.loop.cycle(at_us(k++), target, scene);
  EXPECT_EQ(after.previous.status, cfik::Status::invalid_input) << "no solver call in the faulted cycle";
}

TEST(ControlLoop, WarmStartedLoopConvergesWithinPositionAndVelocityLimits) {
  // The same task as ConvergesOnALoopbackBus..., with the warm start in both policies and the
  // damped share: every command inside the limits and within vmax dt of its measurement, and
  // the bus's true pose ends on the target (FK of the bus's own positions).
  const Eigen::Matrix4d X_BT = fk(goal_q());
  const auto target = target_of(goal_q());
  for (const auto policy : {cfik::WarmStart::always, cfik::WarmStart::after_miss}) {
    for (const double beta : {0.75, 1.0}) {
      cfik::ControlLoopConfig<double> cfg = loop_config();
      cfg.solver.track_warm_start = policy;
      cfg.solver.track_warm_beta = beta;
      Rig rig(cfg);
      ASSERT_NO_FATAL_FAILURE(rig.start(start_q()));
      EmptyScene scene;
      bool converged = false;
      for (int k = 0; k < 400 && !converged; ++k) {
        const Report& rep = rig.loop.cycle(at_us(k), target, scene);
        const Q q_read = rig.actual();  // what it reported: the loopback moves at read(), no offset
        ASSERT_TRUE(rep.status == cfik::Status::converged || rep.status == cfik::Status::off_target)
            << cfik::to_string(rep.status);
        ASSERT_TRUE(inside_limits(rep.q_command));
        ASSERT_TRUE(within_velocity_limits(rep.q_command, q_read)) << "cycle " << k;
        converged = rep.status == cfik::Status::converged;
      }
      // One more cycle so that the bus carries out the converged command.
      rig.loop.cycle(at_us(400), target, scene);
      EXPECT_TRUE(converged) << "beta " << beta;
      const Eigen::Matrix4d X_BE = independent_fk(rig.actual());  // ground truth, as in Converges...()
      EXPECT_LT(pos_err_m(X_BT, X_BE), 1e-5) << "beta " << beta;
      EXPECT_LT(rot_err_rad(X_BT, X_BE), 1e-5) << "beta " << beta;
    }
  }
}
