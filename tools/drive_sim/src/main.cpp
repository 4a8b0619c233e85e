// cfik_drive_sim: simulated CiA 402 CSP drives for any number of node ids on one SocketCAN
// interface (vcan0 in the VM). See docs/can-bus.md.
//
//   cfik_drive_sim [--iface vcan0] (--bus-config FILE | --nodes 1,2,3 | --nodes 1-7)
//                  [--initial-rad q1,q2,.. | --initial-counts c1,c2,..]
//                  [--heartbeat-ms 100] [--lag-ms 20] [--interpolation-period-us US] [--fault NODE:KIND[:ARG|:off]@SYNC]...
//                  [--schedule FILE] [--duration-s S] [--idle-exit-s S] [--seed N]
//
// Faults (KIND): silent (stop answering), drive_fault[:EMCY code] (transition 13 + EMCY),
// wrong_statusword[:value], late_pdo[:syncs], garbage[:frames per SYNC]; ":off" clears.
// Every argument is checked (cfik_drive_sim/cli.hpp, parse_command_line).
// Exit: 0 after --duration-s, --idle-exit-s without traffic, or SIGINT/SIGTERM; 2 bad
// arguments (the message names the argument); 3 the interface cannot be opened (the message
// says why, e.g. no AF_CAN).
#include <poll.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cfik_drive_sim/cli.hpp"
#include "cfik_drive_sim/drive_sim.hpp"
#include "cfik_hal/socketcan/socketcan_transport.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::uint64_t now_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

int usage(const std::string& why) {
  std::cerr << "cfik_drive_sim: " << why
            << "\nusage: cfik_drive_sim [--iface IF] (--bus-config FILE | --nodes LIST) [--initial-rad LIST | --initial-counts LIST]"
               " [--heartbeat-ms MS] [--lag-ms MS] [--interpolation-period-us US] [--fault NODE:KIND[:ARG|:off]@SYNC]..."
               " [--schedule FILE] [--duration-s S] [--idle-exit-s S] [--seed N]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ds = cfik::drive_sim;
  ds::CliConfig cfg;
  std::string err;
  if (!ds::parse_command_line(std::vector<std::string>(argv + 1, argv + argc), &cfg, &err)) return usage(err);

  cfik::hal::SocketCanTransport can;
  cfik::hal::SocketCanConfig cc;
  cc.interface = cfg.iface.c_str();
  cc.error_frames = false;
  const cfik::hal::OpenStatus os = can.open(cc);
  if (os != cfik::hal::OpenStatus::ok) {
    std::cerr << "cfik_drive_sim: cannot open " << cfg.iface << ": " << cfik::hal::describe(os) << "\n";
    return 3;
  }
  int rcvbuf = 1 << 20;  // vcan has no flow control (vcan-vm.md pitfall 14)
  (void)::setsockopt(can.native_handle(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  ds::DriveSim sim(can, cfg.nodes, cfg.options);
  for (const auto& f : cfg.faults) {
    if (!sim.schedule(f)) return usage("internal: fault refused by the simulator");  // parse_command_line checked it
  }
  const std::uint64_t t0 = now_us();
  sim.start(t0);
  std::fprintf(stderr, "cfik_drive_sim: %zu node(s) on %s ready\n", cfg.nodes.size(), cfg.iface.c_str());
  while (!g_stop) {
    pollfd p{can.native_handle(), POLLIN, 0};
    (void)::poll(&p, 1, 2);
    const std::uint64_t t = now_us();
    sim.poll(t);
    if (cfg.duration_s > 0 && static_cast<double>(t - t0) > cfg.duration_s * 1e6) break;
    const std::uint64_t last = sim.last_frame_us() ? sim.last_frame_us() : t0;
    if (cfg.idle_exit_s > 0 && sim.frames_received() > 0 && static_cast<double>(t - last) > cfg.idle_exit_s * 1e6) break;
  }
  std::fprintf(stderr, "cfik_drive_sim: done; %s", sim.summary().c_str());
  return 0;
}
