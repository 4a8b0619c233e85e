// The simulated drive's fault specs (parse_fault_spec / parse_fault_line: strict numbers, the
// range of each argument, SYNC 0, nodes not on the bus) and fault behaviour over the memory
// bus: a scheduled fault at SYNC 1, the garbage bound, and an NMT reset that keeps a simulated
// drive fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cfik_drive_sim/drive_sim.hpp"
#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/nmt.hpp"
#include "cfik_hal/canopen/pdo.hpp"
#include "cfik_hal/memory_bus/memory_bus.hpp"

namespace {

using namespace cfik;
namespace ds = drive_sim;
namespace co = hal::canopen;

void expect_spec_refused(const std::string& spec, const std::string& needle,
                         const std::vector<std::uint8_t>* nodes = nullptr) {
  ds::FaultEvent e;
  e.at_sync = 777;
  std::string err;
  EXPECT_FALSE(ds::parse_fault_spec(spec, &e, &err, nodes)) << spec;
  EXPECT_NE(err.find(needle), std::string::npos) << spec << " -> '" << err << "'";
  EXPECT_EQ(e.at_sync, 777u) << "untouched on error: " << spec;
}

ds::FaultEvent spec(const std::string& s, const std::vector<std::uint8_t>* nodes = nullptr) {
  ds::FaultEvent e;
  std::string err;
  EXPECT_TRUE(ds::parse_fault_spec(s, &e, &err, nodes)) << s << " -> " << err;
  return e;
}

TEST(DriveSimFaultSpec, NumbersAreStrict) {
  expect_spec_refused("3:silent@0", "SYNC number 0");  // was accepted and never fired
  expect_spec_refused("3:silent@-1", "bad SYNC number '-1'");  // was at_sync 2^64-1
  expect_spec_refused("3:silent@+5", "bad SYNC number");
  expect_spec_refused("3:silent@05", "bad SYNC number");
  expect_spec_refused("3:silent@0x10", "bad SYNC number");
  expect_spec_refused("3:silent@18446744073709551616", "bad SYNC number");
  expect_spec_refused("010:silent@5", "bad node id '010'");  // was node 8 (octal)
  expect_spec_refused("-1:silent@5", "bad node id");
  expect_spec_refused("0x3:silent@5", "bad node id");
  expect_spec_refused("128:silent@5", "bad node id");
  expect_spec_refused("3:drive_fault:-1@5", "bad argument");
  expect_spec_refused("3:drive_fault:010@5", "bad argument");
  expect_spec_refused("3:drive_fault:0x@5", "bad argument");
  expect_spec_refused("3:drive_fault:0x10000000000000000@5", "bad argument");
  expect_spec_refused("3:silent @5", "no spaces");
  expect_spec_refused("3::silent@5", "empty field");
  expect_spec_refused("3:silent@5@6", "expected NODE:KIND");
  expect_spec_refused("3:bogus@5", "unknown fault 'bogus'");
  EXPECT_EQ(spec("3:silent@18446744073709551615").at_sync, UINT64_MAX);
  EXPECT_EQ(spec("3:silent@1").at_sync, 1u);
  EXPECT_EQ(spec("127:silent@10").node, 127);
  EXPECT_EQ(spec("0:silent@10").node, 0);
}

TEST(DriveSimFaultSpec, ArgumentsFitTheirKind) {
  expect_spec_refused("3:drive_fault:0x12345@5", "0x12345");  // was EMCY 0x2345
  expect_spec_refused("3:drive_fault:65536@5", "out of range 0x0001..0xFFFF");
  expect_spec_refused("3:drive_fault:0@5", "error reset");
  expect_spec_refused("3:wrong_statusword:0x10000@5", "out of range 0..0xFFFF");
  expect_spec_refused("3:garbage:4000000000@5", "garbage count");  // was 4e9 frames per SYNC
  expect_spec_refused("3:garbage:1001@5", "1..1000");
  expect_spec_refused("3:garbage:0@5", "1..1000");
  expect_spec_refused("3:late_pdo:0@5", "late_pdo delay");
  expect_spec_refused("3:late_pdo:1001@5", "late_pdo delay");
  expect_spec_refused("3:silent:5@5", "silent takes no argument");
  EXPECT_EQ(spec("3:drive_fault:0xFFFF@5").arg, 0xFFFFu);
  EXPECT_EQ(spec("3:drive_fault:0x2310@5").arg, 0x2310u);
  EXPECT_EQ(spec("3:drive_fault:8976@5").arg, 8976u);
  EXPECT_EQ(spec("3:drive_fault@5").arg, 0x2310u);
  EXPECT_EQ(spec("3:wrong_statusword:0@5").arg, 0u);
  EXPECT_EQ(spec("3:garbage:1000@5").arg, 1000u);
  EXPECT_EQ(spec("3:late_pdo:1000@5").arg, 1000u);
  const ds::FaultEvent off = spec("3:garbage:off@9");
  EXPECT_FALSE(off.on);
  EXPECT_EQ(off.kind, ds::FaultKind::garbage);
}

TEST(DriveSimFaultSpec, NodesMustBeOnTheBus) {
  const std::vector<std::uint8_t> nodes = {1, 2, 3};
  expect_spec_refused("9:silent@5", "node 9 is not on the bus (nodes 1,2,3", &nodes);  // was no effect
  EXPECT_EQ(spec("3:silent@5", &nodes).node, 3);
  EXPECT_EQ(spec("0:silent@5", &nodes).node, 0);
  ds::FaultEvent e;
  std::string err;
  EXPECT_FALSE(ds::parse_fault_line("5 9 silent on", &e, &err, &nodes));
  EXPECT_NE(err.find("node 9 is not on the bus"), std::string::npos) << err;
}

TEST(DriveSimFaultSpec, ScheduleLines) {
  ds::FaultEvent e;
  std::string err;
  EXPECT_TRUE(ds::parse_fault_line("200 3 drive_fault on 0x1000", &e, &err)) << err;
  EXPECT_EQ(e.arg, 0x1000u);
  EXPECT_TRUE(ds::parse_fault_line("300 3 drive_fault off", &e, &err)) << err;
  EXPECT_FALSE(e.on);
  const char* bad[][2] = {
      {"0 3 silent on", "SYNC number 0"},
      {"-1 3 silent on", "bad SYNC number"},
      {"5 010 silent on", "bad node id '010'"},  // was node 8
      {"5 3 silent maybe", "expected on|off"},
      {"5 3 silent", "expected on|off"},
      {"5 3 drive_fault off 0x1000", "'off' takes no argument"},
      {"5 3 drive_fault on 0x12345", "0x12345"},
      {"5 3 garbage on 4000000000", "garbage count"},
      {"5 3 silent on 1 2", "trailing text"},
  };
  for (const auto& b : bad) {
    EXPECT_FALSE(ds::parse_fault_line(b[0], &e, &err)) << b[0];
    EXPECT_NE(err.find(b[1]), std::string::npos) << b[0] << " -> '" << err << "'";
  }
}

// One drive (node 3) over the memory bus; endpoint 0 plays the master.
struct Rig {
  hal::MemoryBus bus{2, 4096};
  ds::DriveSim sim;
  std::uint64_t t = 0;
  std::vector<hal::CanFrame> got;  // frames the drive sent in the last step

  Rig() : sim(*bus.endpoint(1), {node_params()}, ds::SimOptions{}) { sim.start(0); }
  static ds::NodeParams node_params() {
    ds::NodeParams p;
    p.node = 3;
    p.lag_s = 0.0;
    return p;
  }
  void master_send(const hal::CanFrame& f) { ASSERT_EQ(bus.endpoint(0)->send(f), hal::SendStatus::ok); }
  void nmt(co::NmtCommand c) {
    hal::CanFrame f;
    ASSERT_EQ(co::encode_nmt(c, 3, &f), co::CodecStatus::ok);
    master_send(f);
    step_no_sync();
  }
  void step_no_sync() {
    t += 10000;
    sim.poll(t);
    drain();
  }
  // An RPDO with controlword cw, then SYNC.
  void cycle(std::uint16_t cw) {
    hal::CanFrame f;
    co::CspCommand c;
    c.controlword = cw;
    ASSERT_EQ(co::encode_rpdo(1, 3, c, &f), co::CodecStatus::ok);
    master_send(f);
    ASSERT_EQ(co::encode_sync(&f), co::CodecStatus::ok);
    master_send(f);
    t += 10000;
    sim.poll(t);
    drain();
  }
  void drain() {
    got.clear();
    hal::CanFrame f;
    while (bus.endpoint(0)->receive(&f) == hal::ReceiveStatus::frame) got.push_back(f);
  }
  int emcys_with(std::uint16_t code) const {
    int n = 0;
    for (const auto& f : got) {
      co::Emcy e;
      if (co::decode_emcy(f, &e) == co::CodecStatus::ok && e.error_code == code) ++n;
    }
    return n;
  }
  void enable() {
    nmt(co::NmtCommand::start);
    for (std::uint16_t cw : {0x06, 0x06, 0x07, 0x0F, 0x0F}) cycle(cw);  // the first SYNC: transition 1
  }
  co::Cia402State state() const { return sim.node(0).state; }
  /// The states the drive's TPDOs in the last step reported, in order: what a master sees, as
  /// against state(), the simulator's own.
  std::vector<co::Cia402State> tpdo_states() const {
    std::vector<co::Cia402State> states;
    for (const auto& f : got) {
      co::CspFeedback fb;
      if (co::decode_tpdo(f, 1, 3, &fb) == co::CodecStatus::ok) states.push_back(co::decode_statusword(fb.statusword));
    }
    return states;
  }
  /// The state of the last of them (unknown without one).
  co::Cia402State wire_state() const {
    const auto states = tpdo_states();
    return states.empty() ? co::Cia402State::unknown : states.back();
  }
};

bool in_fault(co::Cia402State s) {
  return s == co::Cia402State::fault || s == co::Cia402State::fault_reaction_active;
}

TEST(DriveSimFaults, NmtResetKeepsAnActiveDriveFault) {
  Rig r;
  r.enable();
  ASSERT_EQ(r.state(), co::Cia402State::operation_enabled);
  ds::FaultEvent f;
  f.node = 3;
  f.kind = ds::FaultKind::drive_fault;
  f.arg = 0x2310;
  ASSERT_TRUE(r.sim.apply(f));
  r.step_no_sync();
  for (co::NmtCommand reset : {co::NmtCommand::reset_node, co::NmtCommand::reset_communication}) {
    r.nmt(reset);
    EXPECT_TRUE(in_fault(r.state())) << "a reset must not clear a simulated fault that is still on: "
                                     << co::to_string(r.state());
    EXPECT_EQ(r.emcys_with(0x2310), 1) << "the drive reports its fault again after the boot-up";
    // The master's whole recovery: NMT start, fault reset (bit 7 edge), the ladder.
    r.nmt(co::NmtCommand::start);
    for (std::uint16_t cw : {0x00, 0x80, 0x00, 0x06, 0x07, 0x0F, 0x0F}) r.cycle(cw);
    EXPECT_TRUE(in_fault(r.state())) << "re-enabled with the fault present: " << co::to_string(r.state());
    EXPECT_TRUE(in_fault(r.wire_state())) << "its TPDO says " << co::to_string(r.wire_state());
  }
  // Switched off: the next fault reset succeeds and the drive enables again.
  f.on = false;
  ASSERT_TRUE(r.sim.apply(f));
  for (std::uint16_t cw : {0x00, 0x80, 0x00, 0x06, 0x07, 0x0F, 0x0F}) r.cycle(cw);
  EXPECT_EQ(r.state(), co::Cia402State::operation_enabled);
  EXPECT_EQ(r.wire_state(), co::Cia402State::operation_enabled) << "in its TPDO";
  // A reset without a fault boots clean.
  r.nmt(co::NmtCommand::reset_node);
  EXPECT_FALSE(in_fault(r.state()));
  EXPECT_EQ(r.emcys_with(0x2310), 0);
}

TEST(DriveSimFaults, ScheduleRefusesWhatWouldNeverFireAndSyncOneIsTheFirst) {
  Rig r;
  ds::FaultEvent e;
  e.node = 3;
  e.kind = ds::FaultKind::wrong_statusword;
  e.arg = 0x1234;
  e.at_sync = 0;
  EXPECT_FALSE(r.sim.schedule(e)) << "SYNC 0 would never come";
  e.at_sync = 1;
  e.node = 9;
  EXPECT_FALSE(r.sim.schedule(e)) << "node 9 is not on this bus";
  e.node = 3;
  e.arg = 0x12345;
  EXPECT_FALSE(r.sim.schedule(e)) << "a statusword has 16 bits";
  e.arg = 0x1234;
  EXPECT_TRUE(r.sim.schedule(e));
  r.nmt(co::NmtCommand::start);
  r.cycle(0x06);  // SYNC 1: the fault applies before this SYNC's TPDO
  ASSERT_EQ(r.sim.sync_count(), 1u);
  bool seen = false;
  for (const auto& f : r.got) {
    if (f.id == co::tpdo_cob_id(1, 3) && f.len == co::kCspPdoLength) seen = f.data[0] == 0x34 && f.data[1] == 0x12;
  }
  EXPECT_TRUE(seen) << "the fault scheduled at SYNC 1 shapes the first TPDO";
}

TEST(DriveSimFaults, GarbageIsBoundedPerSync) {
  Rig r;
  ds::FaultEvent e;
  e.node = 0;
  e.kind = ds::FaultKind::garbage;
  e.arg = 4000000000u;
  EXPECT_FALSE(r.sim.apply(e)) << "4e9 frames per SYNC";
  EXPECT_EQ(r.sim.node(0).garbage_per_sync, 0u);
  e.arg = ds::kMaxGarbagePerSync;
  EXPECT_TRUE(r.sim.apply(e));
  EXPECT_EQ(r.sim.node(0).garbage_per_sync, 1000u);
  // On the bus: per SYNC, the drive's one good TPDO and at most 1000 garbage frames. Draws that
  // would address the drives (NMT, SYNC and RPDO ids: about a quarter of the random 11-bit ids,
  // a quarter of the draws) are dropped, so about 94% go out; 800 is far below that.
  r.enable();
  for (int k = 0; k < 3; ++k) {
    r.cycle(0x0F);
    const auto states = r.tpdo_states();
    EXPECT_EQ(std::count(states.begin(), states.end(), co::Cia402State::operation_enabled), 1) << "SYNC " << k;
    EXPECT_LE(r.got.size(), 1001u) << "SYNC " << k;
    EXPECT_GT(r.got.size(), 801u) << "SYNC " << k << ": the garbage flows";
  }
  e.kind = ds::FaultKind::drive_fault;
  e.arg = 0x12345;
  EXPECT_FALSE(r.sim.apply(e)) << "an EMCY code has 16 bits";
  EXPECT_FALSE(r.sim.node(0).fault_active);
}

}  // namespace
