// The CSP master against the simulated drives over the in-process memory bus: bring-up, the
// one-SYNC latency, and every fault of issue 5 (detection, which joint and what, safe hold
// within one cycle, quick stop where the standard says so, recovery through fault reset).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "alloc_counter.hpp"
#include "can_harness.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/pdo.hpp"

namespace cfik::test {
namespace {

using hal::JointHealth;
using hal::Result;
using drive_sim::FaultEvent;
using drive_sim::FaultKind;

FaultEvent fault(std::uint8_t node, FaultKind kind, bool on, std::uint32_t arg = 0) {
  FaultEvent e;
  e.node = node;
  e.kind = kind;
  e.on = on;
  e.arg = arg;
  return e;
}

// Brings the bus up and moves every joint a little so targets are live.
void bring_up(Harness& h) {
  ASSERT_TRUE(h.configure_and_activate());
  ASSERT_TRUE(h.run_until_ok(20)) << "drives never reached operation enabled";
  h.command_measured();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(h.step(), Result::ok);
}

// After a fault is detected in read(), the same cycle's write() must carry no new target. Checked
// on the wire: the RPDO the master sent this step for each joint (decoded by the harness from the
// frames the bus accepted, not taken from the master's diagnostics) repeats the target of the
// last RPDO before it. The check means something only if the loop asked for another target, so
// that is checked too (commands set by command_away_from_hold, or some other move).
void expect_all_holding(const Harness& h) {
  ASSERT_EQ(h.gate.sent_dropped, 0u);
  for (std::size_t j = 0; j < h.n; ++j) {
    ASSERT_EQ(h.wire_rpdos[j], 1) << "joint " << j << ": RPDOs sent this cycle";
    ASSERT_TRUE(h.wire_target_before[j].has_value()) << "joint " << j << ": no earlier RPDO to hold";
    EXPECT_EQ(*h.wire_target[j], *h.wire_target_before[j]) << "joint " << j << ": a new target went out";
    std::int32_t wanted = 0;
    ASSERT_EQ(co::radians_to_counts(h.options.joints[j].scaling, h.commands[j].position_rad, &wanted), co::UnitStatus::ok);
    EXPECT_NE(wanted, *h.wire_target_before[j]) << "joint " << j << ": the loop asked for the hold itself, so the check proves nothing";
    EXPECT_TRUE(h.master->diagnostics(j).holding) << "joint " << j;
  }
}

TEST(CspBringUp, NmtStartThenStateMachineToOperationEnabled) {
  Harness h;
  ASSERT_TRUE(h.configure_and_activate());
  // activate() sent one NMT start per node.
  hal::CanFrame f;
  int nmt = 0;
  while (h.bus.endpoint(2)->receive(&f) == hal::ReceiveStatus::frame) {
    if (f.id == co::cob::kNmt && f.len == 2 && f.data[0] == 0x01) ++nmt;
  }
  EXPECT_EQ(nmt, 3);
  int cycles = 0;
  while (h.step() != Result::ok) {
    ASSERT_LT(++cycles, 20);
    for (const auto& s : h.states) EXPECT_NE(s.health, JointHealth::drive_fault);
  }
  EXPECT_LE(cycles, 8) << "1, 2, 3, 4 need a few SYNCs";
  for (std::size_t j = 0; j < h.n; ++j) {
    EXPECT_EQ(h.sim->node(j).state, co::Cia402State::operation_enabled);
    EXPECT_EQ(h.sim->node(j).nmt, co::NmtState::operational);
    EXPECT_NEAR(h.states[j].position_rad, 0.1 * static_cast<double>(j + 1), 1e-4) << "mapping of joint " << j;
  }
}

TEST(CspBringUp, FollowsCommandsAndWritesRpdosBeforeSync) {
  Harness h;
  bring_up(h);
  for (std::size_t j = 0; j < h.n; ++j) h.commands[j].position_rad = h.states[j].position_rad + 0.01;
  const auto want = h.commands;
  ASSERT_EQ(h.step(), Result::ok);
  // Wire order of a cycle: the RPDOs, then the SYNC (then the drives' TPDOs).
  std::vector<std::uint32_t> ids;
  for (const auto& f : h.spied) ids.push_back(f.id);
  std::size_t sync_at = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == co::cob::kSync) sync_at = i;
  }
  for (std::size_t j = 0; j < h.n; ++j) {
    const std::uint32_t rpdo = co::rpdo_cob_id(1, h.options.joints[j].node_id);
    bool before = false;
    for (std::size_t i = 0; i < sync_at; ++i) before = before || ids[i] == rpdo;
    EXPECT_TRUE(before) << "RPDO of joint " << j << " before the SYNC";
  }
  ASSERT_EQ(h.step(), Result::ok);  // lag 0: the position is the target one cycle later
  for (std::size_t j = 0; j < h.n; ++j) EXPECT_NEAR(h.states[j].position_rad, want[j].position_rad, 1e-4);
}

// CiA 301 / CANopenNode: a synchronous RPDO received after SYNC n takes effect at SYNC n+1.
TEST(CspTiming, TargetSentAfterSyncNIsAppliedAtSyncNPlusOne) {
  Harness h;
  bring_up(h);
  hal::MemoryEndpoint* inj = h.bus.endpoint(2);
  const std::int32_t before = h.sim->node(0).demand_counts;
  const std::int32_t target = before + 123;
  hal::CanFrame sync, rpdo;
  ASSERT_EQ(co::encode_sync(&sync), co::CodecStatus::ok);
  ASSERT_EQ(co::encode_rpdo(1, h.options.joints[0].node_id, co::CspCommand{0x000F, target}, &rpdo), co::CodecStatus::ok);
  // SYNC n, then the RPDO: not applied yet.
  ASSERT_EQ(inj->send(sync), hal::SendStatus::ok);
  h.sim->poll(h.t_us += 1000);
  const std::uint64_t n_sync = h.sim->sync_count();
  ASSERT_EQ(inj->send(rpdo), hal::SendStatus::ok);
  h.sim->poll(h.t_us += 1000);
  EXPECT_EQ(h.sim->node(0).demand_counts, before) << "applied before SYNC n+1";
  EXPECT_EQ(h.sim->node(0).received_target, target);
  // SYNC n+1: applied.
  ASSERT_EQ(inj->send(sync), hal::SendStatus::ok);
  h.sim->poll(h.t_us += 1000);
  EXPECT_EQ(h.sim->sync_count(), n_sync + 1);
  EXPECT_EQ(h.sim->node(0).demand_counts, target);
}

TEST(CspTiming, MasterCommandOfCycleKIsReadBackInCycleKPlusOne) {
  Harness h;
  bring_up(h);
  h.commands[1].position_rad = h.states[1].position_rad - 0.05;
  const double want = h.commands[1].position_rad;
  const double old = h.states[1].position_rad;
  ASSERT_EQ(h.step(), Result::ok);
  EXPECT_NEAR(h.states[1].position_rad, old, 1e-4) << "read in cycle k sees the state before cycle k's target";
  ASSERT_EQ(h.step(), Result::ok);
  EXPECT_NEAR(h.states[1].position_rad, want, 1e-4);
}

TEST(CspFaults, TpdoTimeoutReportsJointQuickStopsItAndRecovers) {
  Harness h(3, /*hb*/ 0, /*tpdo timeout*/ 3);
  bring_up(h);
  h.sim->apply(fault(11, FaultKind::silent, true));
  EXPECT_EQ(h.step(), Result::ok) << "the TPDO answering the last SYNC was already on the bus";
  h.command_away_from_hold(0.01);  // the loop wants to move on
  ASSERT_EQ(h.step(), Result::retry);
  EXPECT_EQ(h.states[1].health, JointHealth::stale);
  EXPECT_EQ(h.states[0].health, JointHealth::ok);
  expect_all_holding(h);  // a stale joint already stops new targets for every joint
  h.step();
  h.command_away_from_hold(0.01);
  const Result r = h.step();
  EXPECT_EQ(r, Result::error);
  EXPECT_EQ(h.states[1].health, JointHealth::timeout);
  EXPECT_EQ(h.states[1].fault_code, 0x8250);
  expect_all_holding(h);
  ASSERT_TRUE(h.wire_controlword[0].has_value() && h.wire_controlword[1].has_value());
  EXPECT_EQ(*h.wire_controlword[1], co::cw::kQuickStopCmd) << "transition 11, on the wire";
  EXPECT_EQ(*h.wire_controlword[0], co::cw::kEnableOperationCmd) << "the others are only held";
  EXPECT_GE(h.master->counters().quick_stops_sent, 1u);
  // The drive comes back: quick stop active -> 12 -> 2 -> 3 -> 4.
  h.sim->apply(fault(11, FaultKind::silent, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(20));
  EXPECT_EQ(h.sim->node(1).state, co::Cia402State::operation_enabled);
}

// The same timeout, from a drive that still receives (its TPDOs are late, not its ears): the
// quick stop reaches it (transition 11), and the recovery walks it back from quick stop active
// (12 -> 2 -> 3 -> 4). TpdoTimeoutReportsJointQuickStopsItAndRecovers cannot show that part:
// a silent drive ignores RPDOs too, so it never leaves operation enabled.
TEST(CspFaults, TpdoTimeoutQuickStopsADriveThatStillListensAndItRecovers) {
  Harness h(3, /*hb*/ 0, /*tpdo timeout*/ 3);
  bring_up(h);
  h.sim->apply(fault(11, FaultKind::late_pdo, true, 10));
  bool timed_out = false;
  for (int k = 0; k < 8 && !timed_out; ++k) {
    h.step();
    timed_out = h.states[1].health == JointHealth::timeout;
  }
  ASSERT_TRUE(timed_out);
  h.step();  // the quick stop of the timed-out cycle's write arrives at the next SYNC
  EXPECT_GE(h.master->counters().quick_stops_sent, 1u);
  EXPECT_EQ(h.sim->node(1).state, co::Cia402State::quick_stop_active) << "transition 11 at the drive";
  EXPECT_EQ(h.sim->node(0).state, co::Cia402State::operation_enabled) << "the other drives are only held";
  h.sim->apply(fault(11, FaultKind::late_pdo, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(30));
  EXPECT_EQ(h.sim->node(1).state, co::Cia402State::operation_enabled);
}

TEST(CspFaults, HeartbeatTimeoutIsATimeoutWithTheHeartbeatCode) {
  Harness h(3, /*hb*/ 50000, /*tpdo timeout*/ 1000);
  bring_up(h);
  h.sim->apply(fault(12, FaultKind::silent, true));
  h.step();  // the TPDO answering the last SYNC was already on the bus
  Result r = Result::ok;
  for (int i = 0; i < 10 && h.states[2].health != JointHealth::timeout; ++i) {
    h.command_away_from_hold(0.01);
    r = h.step();
    EXPECT_NE(h.states[2].health, JointHealth::ok);
    expect_all_holding(h);
  }
  EXPECT_EQ(r, Result::error);
  EXPECT_EQ(h.states[2].health, JointHealth::timeout);
  EXPECT_EQ(h.states[2].fault_code, 0x8130);
  expect_all_holding(h);
  ASSERT_TRUE(h.wire_controlword[2].has_value());
  EXPECT_EQ(*h.wire_controlword[2], co::cw::kQuickStopCmd) << "on the wire";
  h.sim->apply(fault(12, FaultKind::silent, false));
  ASSERT_TRUE(h.run_until_ok(30));
}

TEST(CspFaults, EmcyDriveFaultHoldsResetsAndRecoversWhenCleared) {
  Harness h;
  bring_up(h);
  for (std::size_t j = 0; j < h.n; ++j) h.commands[j].position_rad = h.states[j].position_rad + 0.02;
  h.sim->apply(fault(10, FaultKind::drive_fault, true, 0x2310));
  ASSERT_EQ(h.step(), Result::error);
  EXPECT_EQ(h.states[0].health, JointHealth::drive_fault);
  EXPECT_EQ(h.states[0].fault_code, 0x2310);
  EXPECT_EQ(h.states[1].health, JointHealth::ok);
  expect_all_holding(h);
  const double held1 = h.sim_rad(1);
  int reset_edges = 0;  // fault reset is the rising edge of controlword bit 7 (CiA 402 transition 15)
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(h.step(), Result::error);
    expect_all_holding(h);  // the commands still ask for +0.02 rad
    EXPECT_EQ(h.states[0].health, JointHealth::drive_fault);
    EXPECT_NEAR(h.sim_rad(1), held1, 1e-4) << "no joint moves while one is in fault";
    ASSERT_TRUE(h.wire_controlword[0].has_value() && h.wire_controlword_before[0].has_value());
    if ((*h.wire_controlword[0] & co::cw::kFaultReset) != 0u && (*h.wire_controlword_before[0] & co::cw::kFaultReset) == 0u) {
      ++reset_edges;
    }
  }
  EXPECT_GE(reset_edges, 2) << "transition 15 is attempted, on the wire, more than once";
  EXPECT_GE(h.master->counters().fault_resets_sent, 2u);
  EXPECT_EQ(h.sim->node(0).state, co::Cia402State::fault) << "a reset does not clear a present fault";
  h.sim->apply(fault(10, FaultKind::drive_fault, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(20));
  EXPECT_EQ(h.states[0].fault_code, 0);
  EXPECT_EQ(h.sim->node(0).state, co::Cia402State::operation_enabled);
}

TEST(CspFaults, StatuswordNotOperationEnabledHoldsAndRecovers) {
  Harness h;
  bring_up(h);
  h.sim->apply(fault(11, FaultKind::wrong_statusword, true, co::encode_statusword(co::Cia402State::switched_on)));
  h.step();  // the TPDO answering the last SYNC was already on the bus
  h.command_away_from_hold(0.01);
  ASSERT_EQ(h.step(), Result::retry);
  EXPECT_EQ(h.states[1].health, JointHealth::not_enabled);
  expect_all_holding(h);
  // Enable operation is transition 4 from switched on. The same word keeps an enabled drive
  // enabled, so this checks that the master neither shuts the drive down nor disables it.
  ASSERT_TRUE(h.wire_controlword[1].has_value());
  EXPECT_EQ(*h.wire_controlword[1], co::cw::kEnableOperationCmd) << "on the wire";
  h.sim->apply(fault(11, FaultKind::wrong_statusword, false));
  ASSERT_TRUE(h.run_until_ok(10));
}

TEST(CspFaults, UndefinedStatuswordIsAProtocolErrorThenATimeout) {
  Harness h;
  bring_up(h);
  h.sim->apply(fault(12, FaultKind::wrong_statusword, true, 0x0001));
  h.step();  // the TPDO answering the last SYNC was already on the bus
  h.command_away_from_hold(0.01);
  ASSERT_EQ(h.step(), Result::retry);
  EXPECT_EQ(h.states[2].health, JointHealth::protocol_error);
  expect_all_holding(h);
  h.step();
  EXPECT_EQ(h.step(), Result::error);
  EXPECT_EQ(h.states[2].health, JointHealth::timeout) << "no valid TPDO for tpdo_timeout_cycles";
  h.sim->apply(fault(12, FaultKind::wrong_statusword, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(20));
}

TEST(CspFaults, LateTpdosAreStaleThenTimeoutAndRecover) {
  Harness h;
  bring_up(h);
  h.sim->apply(fault(10, FaultKind::late_pdo, true, 5));
  h.step();  // the TPDO answering the last SYNC was already on the bus
  EXPECT_EQ(h.step(), Result::retry);
  EXPECT_EQ(h.states[0].health, JointHealth::stale);
  h.step();
  EXPECT_EQ(h.step(), Result::error);
  EXPECT_EQ(h.states[0].health, JointHealth::timeout);
  h.sim->apply(fault(10, FaultKind::late_pdo, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(30));
}

TEST(CspFaults, BusOffIsABusErrorOnEveryJointAndClearsWithTraffic) {
  Harness h;
  bring_up(h);
  h.bus.inject_error_frame(hal::can_error::kBusOff);
  h.command_away_from_hold(0.01);
  ASSERT_EQ(h.step(), Result::error);
  for (const auto& s : h.states) {
    EXPECT_EQ(s.health, JointHealth::bus_error);
    EXPECT_EQ(s.fault_code, hal::can_error::kBusOff);
  }
  expect_all_holding(h);
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(5));
}

TEST(CspFaults, ErrorPassiveIsABusErrorButArbitrationLossIsNot) {
  Harness h;
  bring_up(h);
  h.bus.inject_error_frame(hal::can_error::kLostArbitration);
  EXPECT_EQ(h.step(), Result::ok);
  EXPECT_EQ(h.master->counters().error_frames, 1u);
  h.bus.inject_error_frame(hal::can_error::kController, hal::can_error::kCtrlTxPassive);
  EXPECT_EQ(h.step(), Result::error);
  EXPECT_EQ(h.states[0].health, JointHealth::bus_error);
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(5));
}

TEST(CspFaults, TransportFailureIsABusError) {
  Harness h;
  bring_up(h);
  h.bus.endpoint(0)->set_failed(true);
  EXPECT_EQ(h.step(), Result::error);
  EXPECT_EQ(h.states[0].health, JointHealth::bus_error);
  h.bus.endpoint(0)->set_failed(false);
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(10));
}

TEST(CspFaults, MalformedFramesAreProtocolErrorsAndNeverMoveAJoint) {
  Harness h;
  bring_up(h);
  const double q0 = h.states[0].position_rad;
  hal::CanFrame bad;
  bad.id = co::tpdo_cob_id(1, 10);
  bad.len = 4;  // a TPDO must be 6 bytes
  bad.data[0] = 0x27;
  ASSERT_EQ(h.bus.endpoint(2)->send(bad), hal::SendStatus::ok);
  h.command_away_from_hold(0.01);
  h.commands[0].position_rad = q0 + 0.5;  // the loop would like to move ...
  const std::uint64_t rpdos_before = h.sim->node(0).rpdos;
  EXPECT_EQ(h.step(), Result::retry);
  EXPECT_EQ(h.states[0].health, JointHealth::protocol_error);
  expect_all_holding(h);  // ... but nothing new is sent this cycle
  // h.states was read before this cycle's RPDO went out: the drive itself tells whether it moved.
  // It got this cycle's RPDO, with the target of q0, and stands at q0 after the SYNC (lag 0: it
  // would stand at q0 + 0.5 had that been sent).
  std::int32_t q0_counts = 0;
  ASSERT_EQ(co::radians_to_counts(h.options.joints[0].scaling, q0, &q0_counts), co::UnitStatus::ok);
  EXPECT_EQ(h.sim->node(0).rpdos, rpdos_before + 1);
  EXPECT_EQ(h.sim->node(0).received_target, q0_counts);
  EXPECT_EQ(h.sim->node(0).demand_counts, q0_counts);
  EXPECT_NEAR(h.sim_rad(0), q0, 1e-4);
  EXPECT_GE(h.master->counters().malformed_frames, 1u);
}

TEST(CspFaults, UnexpectedFramesForOurNodesAreProtocolErrorsOthersAreIgnored) {
  Harness h;
  bring_up(h);
  // Someone else commands our drive (an RPDO with our node's id).
  hal::CanFrame f;
  ASSERT_EQ(co::encode_rpdo(1, 11, co::CspCommand{0x000F, 0}, &f), co::CodecStatus::ok);
  ASSERT_EQ(h.bus.endpoint(2)->send(f), hal::SendStatus::ok);
  h.command_measured();
  h.t_us += Harness::kPeriodUs;
  EXPECT_EQ(h.master->read(h.t_us, h.states.data(), h.n), Result::retry);
  EXPECT_EQ(h.states[1].health, JointHealth::protocol_error);
  (void)h.master->write(h.t_us, h.commands.data(), h.n);
  h.sim->poll(h.t_us);
  // A TPDO of a node that is not ours: ignored, counted.
  ASSERT_EQ(co::encode_tpdo(1, 99, co::CspFeedback{0x0027, 5}, &f), co::CodecStatus::ok);
  ASSERT_EQ(h.bus.endpoint(2)->send(f), hal::SendStatus::ok);
  h.command_measured();
  EXPECT_EQ(h.step(), Result::ok);
  EXPECT_GE(h.master->counters().unexpected_frames, 2u);
}

TEST(CspFaults, GarbageFromTheDrivesNeverCrashesAndNeverMovesAJoint) {
  Harness h;
  bring_up(h);
  h.sim->apply(fault(0, FaultKind::garbage, true, 20));
  std::vector<double> held(h.n);
  for (std::size_t j = 0; j < h.n; ++j) held[j] = h.sim_rad(j);
  int protocol_errors = 0, held_cycles = 0;
  for (int i = 0; i < 200; ++i) {
    for (std::size_t j = 0; j < h.n; ++j) h.commands[j].position_rad = held[j] + 0.001 * i;  // wants to move
    const Result r = h.step();
    for (const auto& s : h.states) {
      if (s.health == JointHealth::protocol_error) ++protocol_errors;
      EXPECT_TRUE(std::isfinite(s.position_rad));
    }
    if (r != Result::ok) {
      ++held_cycles;
      expect_all_holding(h);
    }
  }
  EXPECT_GT(held_cycles, 0) << "the hold check above never ran";
  EXPECT_GT(protocol_errors, 0);
  EXPECT_GT(h.master->counters().malformed_frames, 0u);
  // Garbage every cycle: every cycle holds, so no joint moved.
  for (std::size_t j = 0; j < h.n; ++j) EXPECT_NEAR(h.sim_rad(j), held[j], 1e-3) << "joint " << j;
  h.sim->apply(fault(0, FaultKind::garbage, false));
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(10));
}

TEST(CspFaults, RandomFramesInjectedNeverChangeTheTargets) {
  // The loop keeps asking for motion (a ramp of 1 mrad = 10 counts per cycle), so a cycle that
  // holds and one that follows send different targets: every cycle whose read was not ok must
  // put the last target on the wire again, every ok one a new one.
  Harness h;
  bring_up(h);
  h.command_measured();
  h.step();
  std::vector<double> base(h.n);
  for (std::size_t j = 0; j < h.n; ++j) base[j] = h.commands[j].position_rad;
  int held = 0, followed = 0, cycle = 0;
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    hal::CanFrame f;
    f.id = rng() & 0x7FF;
    if (f.id == co::cob::kNmt || f.id == co::cob::kSync) continue;  // would address the drives
    if (co::classify_cob_id(f.id).kind == co::CobKind::rpdo) continue;
    f.len = static_cast<std::uint8_t>(rng() % 9);
    for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
    // A well-formed TPDO of our own node is not garbage; keep its statusword undefined.
    if (co::classify_cob_id(f.id).kind == co::CobKind::tpdo && f.len == 6) f.data[0] = 0x01, f.data[1] = 0;
    ASSERT_EQ(h.bus.endpoint(2)->send(f), hal::SendStatus::ok);
    if (i % 10 == 9) {
      ++cycle;
      for (std::size_t j = 0; j < h.n; ++j) h.commands[j].position_rad = base[j] + 0.001 * cycle;
      const Result r = h.step();
      // On the wire (the RPDOs the master put on the bus this cycle, decoded by the harness),
      // not the master's own diagnostics, which a bug could leave in step with a wrong frame.
      ASSERT_EQ(h.gate.sent_dropped, 0u);
      for (std::size_t j = 0; j < h.n; ++j) {
        ASSERT_EQ(h.wire_rpdos[j], 1) << "cycle " << cycle << " joint " << j << ": RPDOs sent";
        ASSERT_TRUE(h.wire_target_before[j].has_value()) << "joint " << j;
        const std::int32_t t = *h.wire_target[j], before = *h.wire_target_before[j];
        if (r != Result::ok) {
          EXPECT_EQ(t, before) << "cycle " << cycle << " joint " << j << ": read " << hal::to_string(r);
        } else {
          EXPECT_NE(t, before) << "cycle " << cycle << " joint " << j;
        }
      }
      if (r != Result::ok) ++held; else ++followed;
    }
  }
  // Both kinds of cycle happened, so both checks above were exercised.
  EXPECT_GT(held, 0);
  EXPECT_GT(followed, 0);
  RecordProperty("held_cycles", held);
  RecordProperty("followed_cycles", followed);
}

// The master's own step limit: a controller that commands a jump gets a ramp of at most
// max_target_step_rad per cycle (in counts: ceil(step * counts_per_rad) + 1), on a joint with
// either direction; a command inside the limit passes unchanged.
TEST(CspSafety, TargetJumpsAreLimitedPerCycle) {
  Harness h;
  for (std::size_t j = 0; j < h.n; ++j) h.options.joints[j].max_target_step_rad = 0.02;
  h.master = std::make_unique<co::CspMaster>(h.gate, h.options);
  // bring_up's first enabled cycles carry the default command 0 rad while the drives stand at
  // 0.1 j rad: those are limited too (counted); the test counts from after it.
  bring_up(h);
  const std::uint64_t limited_before = h.master->counters().targets_step_limited;
  const std::int32_t max_counts = 201;  // ceil(0.02 * 10000) + 1
  // Inside the limit: sent as asked.
  h.command_measured();
  h.commands[0].position_rad += 0.015;
  std::int32_t want = 0;
  ASSERT_EQ(co::radians_to_counts(h.options.joints[0].scaling, h.commands[0].position_rad, &want), co::UnitStatus::ok);
  ASSERT_EQ(h.step(), Result::ok);
  ASSERT_TRUE(h.wire_target[0].has_value() && h.wire_target[1].has_value());
  EXPECT_EQ(*h.wire_target[0], want) << "on the wire";
  EXPECT_EQ(h.master->counters().targets_step_limited, limited_before);

  // A jump of 1 rad on joints 0 (direction +1) and 1 (direction -1): ramps.
  const double goal0 = h.commands[0].position_rad + 1.0;
  const double goal1 = h.states[1].position_rad - 1.0;
  h.commands[0].position_rad = goal0;
  h.commands[1].position_rad = goal1;
  // Checked on the wire: the targets of the RPDOs the master sent, cycle to cycle.
  int limited_cycles = 0;
  ASSERT_EQ(h.gate.sent_dropped, 0u);
  for (int k = 0; k < 80; ++k) {
    ASSERT_EQ(h.step(), Result::ok);
    for (std::size_t j = 0; j < 2; ++j) ASSERT_EQ(h.wire_rpdos[j], 1) << "cycle " << k << " joint " << j;
    const std::int32_t d0 = *h.wire_target[0] - *h.wire_target_before[0];
    const std::int32_t d1 = *h.wire_target[1] - *h.wire_target_before[1];
    EXPECT_LE(std::abs(d0), max_counts) << "cycle " << k;
    EXPECT_LE(std::abs(d1), max_counts) << "cycle " << k;
    if (std::abs(d0) == max_counts) ++limited_cycles;
  }
  ASSERT_EQ(h.gate.sent_dropped, 0u);
  // 1 rad = 10,000 counts at 201 counts a cycle: 49 limited cycles (9,849 counts), then the
  // remaining 151 counts to the goal itself.
  EXPECT_EQ(limited_cycles, 49);
  EXPECT_NEAR(h.states[0].position_rad, goal0, 1e-4);
  EXPECT_NEAR(h.states[1].position_rad, goal1, 1e-4);
  EXPECT_EQ(h.master->counters().targets_step_limited - limited_before, 98u);
}

// A full tx queue (send() == would_block) for one drive's RPDO while the SYNC still goes out:
// the drive keeps its old target and reports normally, so the master must not treat the targets
// it could not send as the base of its step limit, or the first RPDO that gets through jumps by
// every blocked cycle's step at once.
TEST(CspSafety, AnRpdoThatCannotBeSentDoesNotMoveTheStepLimitBase) {
  Harness h;
  for (std::size_t j = 0; j < h.n; ++j) h.options.joints[j].max_target_step_rad = 0.02;
  h.master = std::make_unique<co::CspMaster>(h.gate, h.options);
  bring_up(h);
  const std::int32_t max_counts = 201;  // ceil(0.02 * 10000) + 1
  h.command_measured();
  h.commands[0].position_rad += 1.0;  // a jump: the master ramps it
  for (int k = 0; k < 3; ++k) ASSERT_EQ(h.step(), Result::ok);
  const std::int32_t received_before = h.sim->node(0).received_target;
  ASSERT_EQ(received_before, *h.wire_target[0]) << "the drive has the last target sent";
  h.gate.block_id = co::rpdo_cob_id(1, h.options.joints[0].node_id);
  h.gate.block_sends = true;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(h.step(), Result::ok) << "the drive still answers every SYNC";
  EXPECT_EQ(h.sim->node(0).received_target, received_before);  // the drive got nothing new
  EXPECT_GE(h.gate.blocked, 5u);
  h.gate.block_sends = false;
  ASSERT_EQ(h.step(), Result::ok);
  ASSERT_EQ(h.wire_rpdos[0], 1) << "an RPDO went out again";
  // The ramp is 3 of about 50 steps along and the loop still asks for the whole jump, so the
  // first RPDO after the blocked ones is exactly one full step from the last one that went out
  // (not 0: nothing sent; not more: the blocked cycles' steps added up).
  EXPECT_EQ(std::abs(h.sim->node(0).received_target - received_before), max_counts)
      << "the first RPDO after the blocked ones";
}

// A write whose RPDOs went out but whose SYNC could not: the drives have latched the new
// targets and apply them at the next SYNC that goes out. write() returns retry, so ControlLoop
// keeps its older command as the hold; if the master sent that one next, a drive whose RPDO then
// failed would apply the latched target while the others went back, and the arm would move one
// way and then the other. The master holds at the targets it last sent instead (the next read
// is stale, so no new target is taken), whatever the loop asks and whichever RPDO fails: every
// drive applies the new target, and the next good read reports it.
TEST(CspSafety, TargetsLatchedBeforeAFailedSyncAreHeldNotReversed) {
  Harness h;
  bring_up(h);
  h.command_measured();
  ASSERT_EQ(h.step(), Result::ok);
  std::vector<double> old_rad(h.n);
  std::vector<std::int32_t> old_counts(h.n), new_counts(h.n);
  for (std::size_t j = 0; j < h.n; ++j) {
    old_rad[j] = h.commands[j].position_rad;
    old_counts[j] = h.sim->node(j).demand_counts;
    h.commands[j].position_rad = old_rad[j] + 0.005;  // 50 counts: a new target
  }
  h.gate.block_id = co::cob::kSync;
  h.gate.block_sends = true;
  ASSERT_EQ(h.step(), Result::ok);
  ASSERT_GE(h.gate.blocked, 1u) << "the SYNC was refused";
  for (std::size_t j = 0; j < h.n; ++j) {
    ASSERT_EQ(h.wire_rpdos[j], 1) << "joint " << j;
    new_counts[j] = *h.wire_target[j];
    ASSERT_NE(new_counts[j], old_counts[j]) << "joint " << j;
    EXPECT_EQ(h.sim->node(j).received_target, new_counts[j]) << "joint " << j << ": latched";
    EXPECT_EQ(h.sim->node(j).demand_counts, old_counts[j]) << "joint " << j << ": not applied without a SYNC";
  }
  // The loop holds at its last accepted command (the old one); joint 0's RPDO cannot go out,
  // the SYNC can.
  for (std::size_t j = 0; j < h.n; ++j) h.commands[j].position_rad = old_rad[j];
  h.gate.block_id = co::rpdo_cob_id(1, h.options.joints[0].node_id);
  EXPECT_EQ(h.step(), Result::retry) << "no TPDO answered the refused SYNC";
  bool sync_out = false;
  for (const auto& f : h.gate.sent) sync_out = sync_out || f.id == co::cob::kSync;
  ASSERT_TRUE(sync_out);
  EXPECT_EQ(h.wire_rpdos[0], 0);
  for (std::size_t j = 1; j < h.n; ++j) {
    ASSERT_EQ(h.wire_rpdos[j], 1) << "joint " << j << ": an RPDO this cycle";
    EXPECT_EQ(*h.wire_target[j], new_counts[j]) << "joint " << j << ": the master's hold";
  }
  for (std::size_t j = 0; j < h.n; ++j) EXPECT_EQ(h.sim->node(j).demand_counts, new_counts[j]) << "joint " << j;
  // Back to normal: the first good read reports the new targets. ControlLoop takes its command
  // from that reading (a hold there is the reading itself); its last accepted command (the old
  // one) is sent only in a cycle whose read failed, which the master replaces by its own hold,
  // as above. So nothing goes back to the old targets.
  h.gate.block_sends = false;
  ASSERT_EQ(h.step(), Result::ok);
  for (std::size_t j = 0; j < h.n; ++j) {
    double q = 0.0;
    ASSERT_EQ(co::counts_to_radians(h.options.joints[j].scaling, new_counts[j], &q), co::UnitStatus::ok);
    EXPECT_NEAR(h.states[j].position_rad, q, 1e-6) << "joint " << j;
  }
}

// Every send blocked, the SYNC too: no TPDO comes back. The drives' own heartbeats go on, so
// only the missed TPDOs tell: stale, then timeout, exactly as when the drive goes quiet.
TEST(CspFaults, ASyncThatCannotBeSentCountsAsAMissedCycle) {
  Harness h(3, /*hb*/ 50000, /*tpdo timeout*/ 3);
  bring_up(h);
  h.command_measured();
  h.gate.block_sends = true;
  EXPECT_EQ(h.step(), Result::ok) << "the TPDOs answering the last SYNC sent were on the bus";
  EXPECT_EQ(h.step(), Result::retry);
  for (const auto& s : h.states) EXPECT_EQ(s.health, JointHealth::stale);
  h.step();
  EXPECT_EQ(h.step(), Result::error);
  for (const auto& s : h.states) EXPECT_EQ(s.health, JointHealth::timeout);
  h.gate.block_sends = false;
  h.command_measured();
  ASSERT_TRUE(h.run_until_ok(30));
}

// A lost TPDO: the next velocity is the motion since the last position over the time since it,
// not over one period (which would report twice the speed).
TEST(CspFaults, VelocityAfterAMissedTpdoSpansTheTimeSinceTheLastPosition) {
  Harness h(1, /*hb*/ 0, /*tpdo timeout*/ 5, /*lag_s*/ 0.2);
  bring_up(h);
  h.command_measured();
  h.commands[0].position_rad += 0.5;  // the lagged drive moves smoothly toward it
  for (int k = 0; k < 5; ++k) ASSERT_EQ(h.step(), Result::ok);
  h.gate.block_sends = true;  // this cycle's SYNC does not go out: no TPDO next cycle
  ASSERT_EQ(h.step(), Result::ok);  // its read still had the TPDO of the last SYNC sent
  const double q_before = h.states[0].position_rad;
  h.gate.block_sends = false;
  EXPECT_EQ(h.step(), Result::retry);  // stale
  EXPECT_EQ(h.states[0].health, JointHealth::stale);
  ASSERT_EQ(h.step(), Result::ok);
  const double q_after = h.states[0].position_rad;
  // Two periods lie between the two positions.
  const double expected = (q_after - q_before) / (2.0 * Harness::kPeriodUs * 1e-6);
  ASSERT_GT(std::abs(q_after - q_before), 1e-3);  // really moving
  EXPECT_NEAR(h.states[0].velocity_rad_s, expected, 1e-9 + 1e-6 * std::abs(expected));
}

// Before a drive's first TPDO its state and position are unknown: no RPDO for it (it would carry
// controlword 0x0000, disable voltage, and a target of 0 counts). The SYNC goes out.
TEST(CspBringUp, NoRpdoBeforeTheDrivesFirstTpdo) {
  Harness h;
  ASSERT_TRUE(h.configure_and_activate());
  h.spied.clear();
  hal::CanFrame f;
  while (h.bus.endpoint(2)->receive(&f) == hal::ReceiveStatus::frame) {
  }
  h.step();  // the first read saw no TPDO
  int syncs = 0, rpdos = 0;
  for (const auto& fr : h.spied) {
    if (fr.id == co::cob::kSync) ++syncs;
    if (co::classify_cob_id(fr.id).kind == co::CobKind::rpdo) ++rpdos;
  }
  EXPECT_EQ(syncs, 1);
  EXPECT_EQ(rpdos, 0);
  h.step();  // the TPDOs answering that SYNC have arrived: every drive gets its RPDO
  rpdos = 0;
  for (const auto& fr : h.spied) {
    if (co::classify_cob_id(fr.id).kind != co::CobKind::rpdo) continue;
    ++rpdos;
    co::CspCommand c;
    const co::CobId id = co::classify_cob_id(fr.id);
    ASSERT_EQ(co::decode_rpdo(fr, id.pdo, id.node, &c), co::CodecStatus::ok);
    const std::size_t j = static_cast<std::size_t>(id.node - 10);
    ASSERT_LT(j, h.n);
    EXPECT_EQ(c.target_position, static_cast<std::int32_t>(h.sim->node(j).position_counts)) << "joint " << j;
  }
  EXPECT_EQ(rpdos, static_cast<int>(h.n));
}

// The master restarts while the drives stay enabled, and one drive is not answering yet: the
// enabled ones must be held where they stand (their actual position), not at the new master's
// empty hold target (0 counts, a jump). Found by the fuzz target's per-node target check.
TEST(CspSafety, ADriveFoundEnabledIsHeldWhereItStandsWhileAnotherIsNotReady) {
  Harness h;
  bring_up(h);
  for (std::size_t j = 0; j < h.n; ++j) ASSERT_EQ(h.sim->node(j).state, co::Cia402State::operation_enabled);
  h.sim->apply(fault(12, FaultKind::silent, true));  // joint 2 says nothing from now on
  hal::CanFrame f;  // the old master's unread frames (the TPDOs of its last SYNC) go with it
  while (h.bus.endpoint(0)->receive(&f) == hal::ReceiveStatus::frame) {
  }
  h.master = std::make_unique<co::CspMaster>(h.gate, h.options);
  ASSERT_TRUE(h.configure_and_activate());
  h.command_measured();  // not used while holding; any command would do
  for (int k = 0; k < 4; ++k) {
    EXPECT_NE(h.step(), Result::ok);  // joint 2 never reports: not ready
    for (std::size_t j = 0; j < 2; ++j) {
      const auto& node = h.sim->node(j);
      EXPECT_EQ(node.state, co::Cia402State::operation_enabled) << "joint " << j;
      EXPECT_EQ(node.received_target, static_cast<std::int32_t>(node.position_counts)) << "cycle " << k << " joint " << j;
      EXPECT_NE(node.received_target, 0) << "cycle " << k << " joint " << j;
    }
  }
}

TEST(CspSafety, AStepLimitThatIsNotFiniteMakesTheOptionsInvalid) {
  Harness h;
  h.options.joints[1].max_target_step_rad = std::nan("");
  EXPECT_FALSE(co::valid_options(h.options, h.n));
  h.options.joints[1].max_target_step_rad = -0.1;
  EXPECT_FALSE(co::valid_options(h.options, h.n));
  h.options.joints[1].max_target_step_rad = 0.0;  // no limit
  EXPECT_TRUE(co::valid_options(h.options, h.n));
}

TEST(CspRealTime, ReadAndWriteDoNotAllocate) {
  Harness h;
  bring_up(h);
  h.command_measured();
  const std::size_t allocs = allocations_during([&] {
    for (int i = 0; i < 100; ++i) {
      (void)h.master->read(h.t_us += Harness::kPeriodUs, h.states.data(), h.n);
      (void)h.master->write(h.t_us, h.commands.data(), h.n);
    }
  });
  EXPECT_EQ(allocs, 0u);
  EXPECT_TRUE(counter_sees_allocations()) << "the count above proves nothing";
}

}  // namespace
}  // namespace cfik::test
