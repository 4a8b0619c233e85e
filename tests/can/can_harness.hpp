// Test harness: the CSP master and the simulated drives on one in-process MemoryBus, stepped
// in lockstep with a simulated clock (no wall-clock timing anywhere). Endpoint 0 = master,
// 1 = drives, 2 = a spy / injector that sees all traffic and can send anything.
#pragma once

#include <cstdint>
#include <vector>

#include "cfik_drive_sim/drive_sim.hpp"
#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/memory_bus/memory_bus.hpp"

namespace cfik::test {

namespace co = hal::canopen;

/// The master's transport: endpoint 0 of the memory bus, with a gate that makes sends return
/// would_block (a full tx queue: SocketCAN's ENOBUFS / EAGAIN) while `block_sends` is set: every
/// send, or only those of one COB-ID.
class GatedTransport final : public hal::CanTransport {
 public:
  explicit GatedTransport(hal::CanTransport& inner) : inner_(inner) {}
  bool block_sends = false;
  std::uint32_t block_id = 0;  ///< when not 0: only frames with this COB-ID are refused
  std::uint64_t blocked = 0;   ///< sends refused so far
  hal::SendStatus send(const hal::CanFrame& frame) override {
    if (block_sends && (block_id == 0 || frame.id == block_id)) {
      ++blocked;
      return hal::SendStatus::would_block;
    }
    return inner_.send(frame);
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

  explicit Harness(std::size_t joints = 3, std::uint32_t hb_timeout_us = 50000, std::uint32_t tpdo_timeout = 3,
                   double lag_s = 0.0)
      : n(joints), states(joints), commands(joints) {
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
    last_read = master->read(t_us, states.data(), n);
    (void)master->write(t_us, commands.data(), n);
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
