// libFuzzer target: the CSP master's whole frame-decoding path (error frames, TPDO, heartbeat,
// EMCY, anything else) fed with arbitrary frames between control cycles. Built with clang++
// -fsanitize=fuzzer,address,undefined directly on the hal sources (tests/can/CMakeLists.txt).
// Invariants checked on every cycle (abort = a finding):
// - read() fills every state with a defined health and a finite position;
// - every target the master sends is the commanded position or a position the drive reported
//   (garbage never invents a target), and never outside the joint limits' counts when new.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/canopen/pdo.hpp"

namespace {

using namespace cfik::hal;
namespace co = cfik::hal::canopen;

constexpr std::size_t kJoints = 3;

class FuzzTransport final : public CanTransport {
 public:
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t frames_this_read = 0;
  std::int32_t reported[512] = {};
  std::size_t reported_n = 0;
  std::int32_t commanded = 0;

  SendStatus send(const CanFrame& f) override {
    if (!valid_for_send(f)) std::abort();
    const co::CobId c = co::classify_cob_id(f.id);
    if (c.kind == co::CobKind::rpdo) {
      co::CspCommand cmd;
      if (co::decode_rpdo(f, c.pdo, c.node, &cmd) != co::CodecStatus::ok) std::abort();
      bool known = cmd.target_position == commanded || cmd.target_position == 0;
      for (std::size_t i = 0; i < reported_n && !known; ++i) known = reported[i] == cmd.target_position;
      if (!known) std::abort();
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
    if (c.kind == co::CobKind::tpdo && co::decode_tpdo(f, c.pdo, c.node, &fb) == co::CodecStatus::ok &&
        reported_n < 512) {
      reported[reported_n++] = fb.position_actual;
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
    (void)m.read(now, st, kJoints);
    for (std::size_t j = 0; j < kJoints; ++j) {
      if (static_cast<unsigned>(st[j].health) > static_cast<unsigned>(JointHealth::bus_error)) std::abort();
      if (!std::isfinite(st[j].position_rad)) std::abort();
      cmd[j].position_rad = 0.0;
    }
    t.commanded = 2147480000;  // joint 2 at 0 rad (its zero offset); joints 0 and 1 at 0 rad = 0 counts
    (void)m.write(now, cmd, kJoints);
  }
  return 0;
}
