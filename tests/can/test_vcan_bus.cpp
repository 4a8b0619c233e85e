// vcan runs (label vcan): the CSP master over SocketCAN vcan0 against the cfik_drive_sim
// process for Baxter's right arm (7 nodes, tools/scenarios/can/baxter_right.yaml). Skips with a
// message when the kernel has no AF_CAN or vcan0 does not exist; really runs inside
// `tools/vcan-vm -- ctest --test-dir build/release -L vcan`. No wall-clock assertions: the
// emulated guest is 5-20x slower, so every wait is generous and counted in cycles.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cfik_bus_config/bus_config.hpp"
#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/socketcan/socketcan_transport.hpp"

extern char** environ;

namespace {

using namespace cfik;
namespace co = hal::canopen;

std::uint64_t now_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      int st = 0;
      ::waitpid(pid, &st, 0);
    }
  }
};

TEST(VcanBus, BaxterRightArmSevenDrivesFollowTheCspMaster) {
  hal::SocketCanTransport can;
  hal::SocketCanConfig cc;
  cc.interface = "vcan0";
  const hal::OpenStatus os = can.open(cc);
  if (os == hal::OpenStatus::no_can_support || os == hal::OpenStatus::no_such_interface ||
      os == hal::OpenStatus::interface_down) {
    GTEST_SKIP() << "no vcan0 here (" << hal::describe(os)
                 << "); run inside tools/vcan-vm -- ctest --test-dir build/release -L vcan";
  }
  ASSERT_EQ(os, hal::OpenStatus::ok) << hal::describe(os);
  int rcvbuf = 1 << 20;
  (void)::setsockopt(can.native_handle(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);

  std::string err;
  const auto bus = bus_config::load_bus_config(CFIK_SOURCE_DIR "/tools/scenarios/can/baxter_right.yaml", &err);
  ASSERT_TRUE(bus) << err;
  const std::size_t n = bus->joints.size();
  ASSERT_EQ(n, 7u);
  const std::vector<double> q0 = {-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50};  // scenario A start
  std::string q0s;
  for (double q : q0) q0s += (q0s.empty() ? "" : ",") + std::to_string(q);

  Child sim;
  std::string bin = CFIK_BINARY_DIR "/tools/cfik_drive_sim", cfg = bus->path;
  std::vector<std::string> args = {bin, "--bus-config", cfg, "--initial-rad", q0s, "--idle-exit-s", "30"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ASSERT_EQ(::posix_spawn(&sim.pid, bin.c_str(), nullptr, nullptr, argv.data(), environ), 0) << bin;

  // Wait for the drives' boot-up heartbeats (the process may take seconds to start in the VM).
  {
    std::set<std::uint32_t> booted;  // distinct nodes, not boot-up frames
    const std::uint64_t t0 = now_us();
    while (booted.size() < n && now_us() - t0 < 60000000u) {
      pollfd p{can.native_handle(), POLLIN, 0};
      (void)::poll(&p, 1, 100);
      hal::CanFrame f;
      while (can.receive(&f) == hal::ReceiveStatus::frame) {
        if (!f.err && f.id >= 0x701 && f.id <= 0x77F && f.len == 1 && f.data[0] == 0x00) booted.insert(f.id);
      }
    }
    ASSERT_EQ(booted.size(), n) << "the drive simulator did not boot all 7 nodes";
  }

  co::CspMaster master(can, bus->master_options());
  hal::BusConfig bc;
  bc.joint_count = n;
  bc.cycle_period_us = bus->cycle_period_us;
  ASSERT_EQ(master.configure(bc), hal::Result::ok);
  ASSERT_EQ(master.activate(), hal::Result::ok);

  std::vector<hal::JointState> st(n);
  std::vector<hal::JointCommand> cmd(n);
  std::ofstream csv(CFIK_BINARY_DIR "/tests/can/vcan_trace.csv");
  csv << "cycle,result";
  for (std::size_t j = 0; j < n; ++j) csv << ",q_cmd_" << j << ",q_" << j;
  csv << "\n";
  // The command swings 0.3 rad (0.63 rad/s at 50 Hz, inside every limit): a drive that does not
  // follow is 0.3 rad off and has not moved. Each reading is compared with the command of the
  // cycle before (the one-SYNC latency), once both cycles were ok.
  constexpr double kAmplitude = 0.3;
  int ok_cycles = 0, first_ok = -1, compared = 0;
  bool prev_ok = false;
  double max_err = 0.0;
  std::vector<double> prev_cmd(n), lo(n, 1e9), hi(n, -1e9);
  const int cycles = 300;
  std::uint64_t deadline = now_us();
  for (int k = 0; k < cycles; ++k) {
    deadline += bus->cycle_period_us;
    const hal::Result r = master.read(deadline, st.data(), n);
    if (r == hal::Result::ok) {
      if (first_ok < 0) first_ok = k;
      ++ok_cycles;
      const bool settled = prev_ok && k - first_ok > 10;
      compared += settled ? 1 : 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (settled) max_err = std::max(max_err, std::abs(st[j].position_rad - prev_cmd[j]));
        lo[j] = std::min(lo[j], st[j].position_rad);
        hi[j] = std::max(hi[j], st[j].position_rad);
        // A slow sinusoid around the start pose (it starts at the pose: no jump).
        const double phase = 2.0 * M_PI * (k - first_ok) / 150.0;
        cmd[j].position_rad = q0[j] + kAmplitude * (std::sin(phase + static_cast<double>(j)) - std::sin(static_cast<double>(j)));
      }
    } else {
      for (std::size_t j = 0; j < n; ++j) cmd[j].position_rad = st[j].position_rad;
    }
    prev_ok = r == hal::Result::ok;
    for (std::size_t j = 0; j < n; ++j) prev_cmd[j] = cmd[j].position_rad;
    (void)master.write(deadline, cmd.data(), n);
    csv << k << "," << hal::to_string(r);
    for (std::size_t j = 0; j < n; ++j) csv << "," << cmd[j].position_rad << "," << st[j].position_rad;
    csv << "\n";
    const std::uint64_t t = now_us();
    if (deadline > t) std::this_thread::sleep_for(std::chrono::microseconds(deadline - t));
    else deadline = t;  // the emulated guest runs late: do not try to catch up
  }
  EXPECT_GE(first_ok, 0) << "the drives never reached operation enabled";
  EXPECT_GT(ok_cycles, cycles / 2) << "too many hold cycles";
  RecordProperty("ok_cycles", ok_cycles);
  RecordProperty("max_err_urad", static_cast<int>(max_err * 1e6));
  EXPECT_GT(compared, cycles / 4);
  EXPECT_LT(max_err, 0.1) << "tracking error against the previous cycle's command (20 ms lag)";
  EXPECT_GE(master.counters().syncs_sent, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(master.counters().malformed_frames, 0u);
  for (std::size_t j = 0; j < n; ++j) {
    EXPECT_EQ(master.diagnostics(j).state, co::Cia402State::operation_enabled) << "joint " << j;
    EXPECT_GT(hi[j] - lo[j], kAmplitude) << "joint " << j << " did not follow the swing";
    EXPECT_NEAR(st[j].position_rad, prev_cmd[j], 0.1) << "joint " << j << " (mapping)";
  }
  (void)master.deactivate();
  (void)master.cleanup();
}

// Frames the kernel drops on a full receive queue reach rx_dropped (SO_RXQ_OVFL): a receiver
// with a small queue is flooded without reading, then drained; the next frame that gets through
// carries the kernel's count, and every frame sent is either received or counted as dropped.
TEST(VcanBus, KernelReceiveQueueOverflowIsCounted) {
  hal::SocketCanTransport rx, tx;
  hal::SocketCanConfig cc;
  cc.interface = "vcan0";
  cc.filters[0] = {0x7F0, 0x7F0};  // 0x7F0..0x7FF only: nothing else on the bus counts
  cc.filter_count = 1;
  cc.error_frames = false;
  const hal::OpenStatus os = rx.open(cc);
  if (os == hal::OpenStatus::no_can_support || os == hal::OpenStatus::no_such_interface ||
      os == hal::OpenStatus::interface_down) {
    GTEST_SKIP() << "no vcan0 here (" << hal::describe(os) << ")";
  }
  ASSERT_EQ(os, hal::OpenStatus::ok) << hal::describe(os);
  int small = 4096;  // the kernel doubles it and keeps a minimum: a few frames' worth
  ASSERT_EQ(::setsockopt(rx.native_handle(), SOL_SOCKET, SO_RCVBUF, &small, sizeof small), 0);
  hal::SocketCanConfig tc;
  tc.interface = "vcan0";
  tc.filters[0] = {0x000, 0x7FF};  // the sender listens to id 0 only: nothing
  tc.filter_count = 1;
  tc.error_frames = false;
  ASSERT_EQ(tx.open(tc), hal::OpenStatus::ok);

  auto send = [&](std::uint32_t id, std::uint32_t seq) {
    const std::uint8_t d[4] = {static_cast<std::uint8_t>(seq), static_cast<std::uint8_t>(seq >> 8), 0, 0};
    const hal::CanFrame f = hal::make_can_frame(id, d, 4);
    for (int tries = 0; tries < 100000; ++tries) {
      const hal::SendStatus st = tx.send(f);
      if (st == hal::SendStatus::ok) return true;
      if (st != hal::SendStatus::would_block) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    return false;
  };
  constexpr std::uint32_t kFlood = 3000;
  for (std::uint32_t i = 0; i < kFlood; ++i) ASSERT_TRUE(send(0x7F1, i)) << "frame " << i;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the kernel delivers (or drops) them
  auto drain = [&](std::uint32_t want_id) {
    std::uint32_t got = 0;
    bool seen = want_id == 0;
    const std::uint64_t t0 = now_us();
    while (now_us() - t0 < 10000000u) {
      hal::CanFrame f;
      const hal::ReceiveStatus r = rx.receive(&f);
      if (r == hal::ReceiveStatus::frame) {
        ++got;
        if (f.id == want_id) seen = true;
        continue;
      }
      if (seen) break;
      pollfd p{rx.native_handle(), POLLIN, 0};
      (void)::poll(&p, 1, 50);
    }
    return got;
  };
  const std::uint32_t flood_received = drain(0);
  ASSERT_TRUE(send(0x7F2, 0));  // a frame that gets through after the drops
  const std::uint32_t marker_received = drain(0x7F2);
  ASSERT_EQ(marker_received, 1u);
  const std::uint64_t dropped = rx.stats().rx_dropped;
  RecordProperty("received", static_cast<int>(flood_received));
  RecordProperty("dropped", static_cast<int>(dropped));
  EXPECT_GT(dropped, 0u) << "the flood did not overflow the queue: the test proves nothing";
  EXPECT_LT(flood_received, kFlood);
  EXPECT_EQ(flood_received + dropped, kFlood) << "received " << flood_received << ", dropped " << dropped;
}

}  // namespace
