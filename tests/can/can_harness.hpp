// Test harness: the CSP master and the simulated drives on one in-process MemoryBus, stepped
// in lockstep with a simulated clock (no wall-clock timing anywhere). Endpoint 0 = master,
// 1 = drives, 2 = a spy / injector that sees all traffic and can send anything.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cfik_drive_sim/drive_sim.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/canopen/pdo.hpp"
#include "cfik_hal/canopen/units.hpp"
#include "cfik_hal/memory_bus/memory_bus.hpp"

namespace cfik::test {

namespace co = hal::canopen;

/// The master's transport: endpoint 0 of the memory bus, with a gate that makes sends return
/// would_block (a full tx queue: SocketCAN's ENOBUFS / EAGAIN) while `block_sends` is set: every
/// send, or only those of one COB-ID. It also keeps a copy of every frame the bus accepted from
/// the master (`sent`, cleared by Harness::step): what went on the wire from the master's side,
/// told apart from frames the drives or the injector send on the same ids. The copies go into
/// storage reserved up front (no allocation inside read()/write()); beyond it they are counted
/// in `sent_dropped`, which a test relying on `sent` must check is 0.
class GatedTransport final : public hal::CanTransport {
 public:
  static constexpr std::size_t kSentCapacity = 4096;
  explicit GatedTransport(hal::CanTransport& inner) : inner_(inner) { sent.reserve(kSentCapacity); }
  bool block_sends = false;
  std::uint32_t block_id = 0;  ///< when not 0: only frames with this COB-ID are refused
  std::uint64_t blocked = 0;   ///< sends refused so far
  std::vector<hal::CanFrame> sent;
  std::uint64_t sent_dropped = 0;
  hal::SendStatus send(const hal::CanFrame& frame) override {
    if (block_sends && (block_id == 0 || frame.id == block_id)) {
      ++blocked;
      return hal::SendStatus::would_block;
    }
    const hal::SendStatus s = inner_.send(frame);
    if (s == hal::SendStatus::ok) {
      if (sent.size() < sent.capacity()) {
        sent.push_back(frame);
      } else {
        ++sent_dropped;
      }
    }
    return s;
  }
  hal::ReceiveStatus receive(hal::CanFrame* out) override { return inner_.receive(out); }

 private:
  hal::CanTransport& inner_;
};

struct Harness {
  static constexpr std::uint32_t kPeriodUs = 10000;
  std::size_t n;
  hal::MemoryBus bus{3, 1024};
  GatedTransport gate{*bus.endpoint(0)};
  co::CspMasterOptions options{};
  std::unique_ptr<co::CspMaster> master;
  std::unique_ptr<drive_sim::DriveSim> sim;
  std::vector<hal::JointState> states;
  std::vector<hal::JointCommand> commands;
  std::uint64_t t_us = 0;
  hal::Result last_read = hal::Result::error;
  std::vector<hal::CanFrame> spied;  // frames the spy saw in the last step
  // Per joint, decoded from the RPDOs the master put on the bus (gate.sent), independently of
  // the master's diagnostics: how many in the last step, the target of the last one seen in any
  // step so far, and that target as it was before the last step.
  std::vector<int> wire_rpdos;
  std::vector<std::optional<std::int32_t>> wire_target, wire_target_before;
  /// The controlword of the last RPDO on the wire, and as it was before the last step.
  std::vector<std::optional<std::uint16_t>> wire_controlword, wire_controlword_before;

  explicit Harness(std::size_t joints = 3, std::uint32_t hb_timeout_us = 50000, std::uint32_t tpdo_timeout = 3,
                   double lag_s = 0.0)
      : n(joints), states(joints), commands(joints), wire_rpdos(joints, 0), wire_target(joints),
        wire_target_before(joints), wire_controlword(joints), wire_controlword_before(joints) {
    options.joint_count = n;
    options.heartbeat_timeout_us = hb_timeout_us;
    options.tpdo_timeout_cycles = tpdo_timeout;
    std::vector<drive_sim::NodeParams> nodes;
    for (std::size_t j = 0; j < n; ++j) {
      auto& c = options.joints[j];
      c.node_id = static_cast<std::uint8_t>(10 + j);
      c.scaling.counts_per_rad = 10000.0;
      c.scaling.direction = (j % 2 == 0) ? 1 : -1;
      c.scaling.zero_offset_counts = static_cast<std::int32_t>(1000 * j);
      c.min_position_rad = -3.0;
      c.max_position_rad = 3.0;
      drive_sim::NodeParams p;
      p.node = c.node_id;
      p.lag_s = lag_s;
      std::int32_t counts = 0;
      (void)co::radians_to_counts(c.scaling, 0.1 * static_cast<double>(j + 1), &counts);
      p.initial_counts = counts;
      nodes.push_back(p);
    }
    drive_sim::SimOptions so;
    so.heartbeat_period_us = 20000;
    so.nominal_sync_period_us = kPeriodUs;
    sim = std::make_unique<drive_sim::DriveSim>(*bus.endpoint(1), nodes, so);
    master = std::make_unique<co::CspMaster>(gate, options);
    sim->start(0);
  }

  bool configure_and_activate() {
    hal::BusConfig bc;
    bc.joint_count = n;
    bc.cycle_period_us = kPeriodUs;
    return master->configure(bc) == hal::Result::ok && master->activate() == hal::Result::ok;
  }

  /// One control cycle: read, (the caller's commands), write; then the drives run.
  hal::Result step() {
    t_us += kPeriodUs;
    bus.set_time_us(t_us);
    gate.sent.clear();
    last_read = master->read(t_us, states.data(), n);
    (void)master->write(t_us, commands.data(), n);
    decode_sent_rpdos();
    sim->poll(t_us);
    spied.clear();
    hal::CanFrame f;
    while (bus.endpoint(2)->receive(&f) == hal::ReceiveStatus::frame) spied.push_back(f);
    return last_read;
  }

  /// Steps until read() is ok (at most max cycles); false if it never is.
  bool run_until_ok(int max_cycles = 50) {
    for (int i = 0; i < max_cycles; ++i) {
      if (step() == hal::Result::ok) return true;
    }
    return false;
  }

  /// Fills wire_* from the frames the master sent this step (see GatedTransport::sent).
  void decode_sent_rpdos() {
    wire_target_before = wire_target;
    wire_controlword_before = wire_controlword;
    for (auto& c : wire_rpdos) c = 0;
    for (const hal::CanFrame& f : gate.sent) {
      const co::CobId id = co::classify_cob_id(f.id);
      if (f.extended || id.kind != co::CobKind::rpdo) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (options.joints[j].node_id != id.node || options.joints[j].rpdo != id.pdo) continue;
        co::CspCommand c;
        if (co::decode_rpdo(f, id.pdo, id.node, &c) != co::CodecStatus::ok) continue;
        ++wire_rpdos[j];
        wire_target[j] = c.target_position;
        wire_controlword[j] = c.controlword;
      }
    }
  }

  /// Commands every joint dq rad away from the target last sent on the wire, so that a cycle
  /// that follows the loop and one that holds put different targets on the bus.
  void command_away_from_hold(double dq) {
    for (std::size_t j = 0; j < n; ++j) {
      double q = 0.0;
      (void)co::counts_to_radians(options.joints[j].scaling, wire_target[j].value_or(0), &q);
      commands[j].position_rad = q + dq;
    }
  }

  /// Commands every joint to its measured position (a hold from the loop's side).
  void command_measured() {
    for (std::size_t j = 0; j < n; ++j) commands[j].position_rad = states[j].position_rad;
  }

  double sim_rad(std::size_t j) const {
    double q = 0;
    std::int32_t c = static_cast<std::int32_t>(sim->node(j).position_counts);
    (void)co::counts_to_radians(options.joints[j].scaling, c, &q);
    return q;
  }
};

}  // namespace cfik::test
