// libFuzzer target: the CSP master's whole frame-decoding path (error frames, TPDO, heartbeat,
// EMCY, anything else) fed with arbitrary frames between control cycles. Built with clang++
// -fsanitize=fuzzer,address,undefined directly on the hal sources (tests/can/CMakeLists.txt).
// Invariants checked on every cycle (abort = a finding):
// - read() fills every state with a defined health and a finite position;
// - no RPDO goes to a node before a well-formed TPDO of that node has been seen;
// - every target the master sends a node is this cycle's command for it (clamped into the
//   joint's limits), the last target it sent that node (a hold), or a position that node
//   reported: garbage never invents a target, and a new one is never outside the limits;
// - on a cycle whose read() was not ok, no node gets this cycle's command: only a hold or a
//   reported position (the command moves every cycle, so a missing hold shows).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/canopen/pdo.hpp"
#include "cfik_hal/canopen/units.hpp"

namespace {

using namespace cfik::hal;
namespace co = cfik::hal::canopen;

constexpr std::size_t kJoints = 3;

class FuzzTransport final : public CanTransport {
 public:
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t frames_this_read = 0;
  // Per node (index = node id - 1): the positions its well-formed TPDOs reported, the last
  // target sent to it, and this cycle's command in counts (has_command false: not convertible).
  std::int32_t reported[kJoints][512] = {};
  std::size_t reported_n[kJoints] = {};
  bool sent_before[kJoints] = {};
  std::int32_t last_sent[kJoints] = {};
  std::int32_t commanded[kJoints] = {};
  bool has_command[kJoints] = {};
  bool read_ok = false;

  SendStatus send(const CanFrame& f) override {
    if (!valid_for_send(f)) std::abort();
    const co::CobId c = co::classify_cob_id(f.id);
    if (c.kind == co::CobKind::rpdo) {
      co::CspCommand cmd;
      if (co::decode_rpdo(f, c.pdo, c.node, &cmd) != co::CodecStatus::ok) std::abort();
      if (c.node < 1 || c.node > kJoints) std::abort();  // not one of ours
      const std::size_t j = c.node - 1u;
      if (reported_n[j] == 0) std::abort();  // before any TPDO of that node
      const std::int32_t t = cmd.target_position;
      bool known = sent_before[j] && t == last_sent[j];
      for (std::size_t i = 0; i < reported_n[j] && !known; ++i) known = reported[j][i] == t;
      if (!known && !(read_ok && has_command[j] && t == commanded[j])) std::abort();
      sent_before[j] = true;
      last_sent[j] = t;
    }
    return SendStatus::ok;
  }

  ReceiveStatus receive(CanFrame* out) override {
    if (size < 4 || frames_this_read >= 8) return ReceiveStatus::none;
    ++frames_this_read;
    CanFrame f;
    const std::uint8_t flags = data[0];
    f.err = (flags & 0x80) != 0;
    f.rtr = (flags & 0x40) != 0;
    f.extended = (flags & 0x20) != 0;
    f.len = static_cast<std::uint8_t>(flags & 0x0F);  // up to 15: receivers must not trust it
    f.id = static_cast<std::uint32_t>(data[1] | (data[2] << 8) | ((flags & 0x10) ? (data[3] << 16) : 0));
    data += 4;
    size -= 4;
    for (std::size_t i = 0; i < 8 && size > 0; ++i) {
      f.data[i] = data[0];
      ++data;
      --size;
    }
    if (f.len > 8) f.len = 8;  // a transport never hands out more than 8 bytes
    // Remember positions of well-formed TPDOs: the master may legitimately hold there.
    const co::CobId c = co::classify_cob_id(f.id);
    co::CspFeedback fb;
    if (c.kind == co::CobKind::tpdo && c.node >= 1 && c.node <= kJoints &&
        co::decode_tpdo(f, c.pdo, c.node, &fb) == co::CodecStatus::ok && reported_n[c.node - 1u] < 512) {
      reported[c.node - 1u][reported_n[c.node - 1u]++] = fb.position_actual;
    }
    *out = f;
    return ReceiveStatus::frame;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzTransport t;
  t.data = data;
  t.size = size;
  co::CspMasterOptions o;
  o.joint_count = kJoints;
  o.heartbeat_timeout_us = 30000;
  o.tpdo_timeout_cycles = 2;
  for (std::size_t j = 0; j < kJoints; ++j) {
    o.joints[j].node_id = static_cast<std::uint8_t>(1 + j);
    o.joints[j].scaling.counts_per_rad = 1000.0 * static_cast<double>(j + 1);
    o.joints[j].scaling.direction = j == 1 ? -1 : 1;
    o.joints[j].scaling.zero_offset_counts = j == 2 ? 2147480000 : 0;
    o.joints[j].min_position_rad = -3.0;
    o.joints[j].max_position_rad = 3.0;
  }
  co::CspMaster m(t, o);
  BusConfig bc;
  bc.joint_count = kJoints;
  bc.cycle_period_us = 10000;
  if (m.configure(bc) != Result::ok || m.activate() != Result::ok) std::abort();
  JointState st[kJoints];
  JointCommand cmd[kJoints];
  std::uint64_t now = 0;
  for (int cycle = 0; cycle < 64 && t.size >= 4; ++cycle) {
    t.frames_this_read = 0;
    now += 10000;
    t.read_ok = m.read(now, st, kJoints) == Result::ok;
    for (std::size_t j = 0; j < kJoints; ++j) {
      if (static_cast<unsigned>(st[j].health) > static_cast<unsigned>(JointHealth::bus_error)) std::abort();
      if (!std::isfinite(st[j].position_rad)) std::abort();
      // A command that moves every cycle and now and then leaves the +-3 rad limits (clamped).
      cmd[j].position_rad = 3.5 * std::sin(0.37 * static_cast<double>(cycle + 1) + static_cast<double>(j));
      const double q = cmd[j].position_rad < o.joints[j].min_position_rad
                           ? o.joints[j].min_position_rad
                           : (cmd[j].position_rad > o.joints[j].max_position_rad ? o.joints[j].max_position_rad
                                                                                 : cmd[j].position_rad);
      t.has_command[j] = co::radians_to_counts(o.joints[j].scaling, q, &t.commanded[j]) == co::UnitStatus::ok;
    }
    (void)m.write(now, cmd, kJoints);
  }
  return 0;
}
