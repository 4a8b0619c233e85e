// cfik_drive_sim: simulated CiA 402 CSP drives for any number of node ids on one SocketCAN
// interface (vcan0 in the VM). See docs/can-bus.md.
//
//   cfik_drive_sim [--iface vcan0] (--bus-config FILE | --nodes 1,2,3 | --nodes 1-7)
//                  [--initial-rad q1,q2,..] [--initial-counts c1,c2,..]
//                  [--heartbeat-ms 100] [--lag-ms 20] [--interpolation-period-us US] [--fault NODE:KIND[:ARG|:off]@SYNC]...
//                  [--schedule FILE] [--duration-s S] [--idle-exit-s S] [--seed N]
//
// Faults (KIND): silent (stop answering), drive_fault[:EMCY code] (transition 13 + EMCY),
// wrong_statusword[:value], late_pdo[:syncs], garbage[:frames per SYNC]; ":off" clears.
// Exit: 0 after --duration-s, --idle-exit-s without traffic, or SIGINT/SIGTERM; 2 bad
// arguments; 3 the interface cannot be opened (the message says why, e.g. no AF_CAN).
#include <poll.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cfik_bus_config/bus_config.hpp"
#include "cfik_drive_sim/drive_sim.hpp"
#include "cfik_hal/canopen/units.hpp"
#include "cfik_hal/socketcan/socketcan_transport.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::uint64_t now_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

bool split_numbers(const std::string& s, std::vector<double>* out) {
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ',');) {
    try {
      std::size_t pos = 0;
      out->push_back(std::stod(p, &pos));
      if (pos != p.size()) return false;
    } catch (...) {
      return false;
    }
  }
  return !out->empty();
}

bool parse_nodes(const std::string& s, std::vector<int>* out) {
  const auto dash = s.find('-');
  try {
    if (dash != std::string::npos) {
      const int a = std::stoi(s.substr(0, dash)), b = std::stoi(s.substr(dash + 1));
      for (int i = a; i <= b; ++i) out->push_back(i);
    } else {
      std::vector<double> v;
      if (!split_numbers(s, &v)) return false;
      for (double d : v) out->push_back(static_cast<int>(d));
    }
  } catch (...) {
    return false;
  }
  for (int n : *out) {
    if (n < 1 || n > 127) return false;
  }
  return !out->empty();
}

int usage(const std::string& why) {
  std::cerr << "cfik_drive_sim: " << why
            << "\nusage: cfik_drive_sim [--iface IF] (--bus-config FILE | --nodes LIST) [--initial-rad LIST]"
               " [--initial-counts LIST] [--heartbeat-ms MS] [--lag-ms MS] [--interpolation-period-us US] [--fault NODE:KIND[:ARG|:off]@SYNC]..."
               " [--schedule FILE] [--duration-s S] [--idle-exit-s S] [--seed N]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ds = cfik::drive_sim;
  std::string iface, bus_path, schedule_path;
  std::vector<int> nodes;
  std::vector<double> initial_rad, initial_counts;
  double heartbeat_ms = -1, lag_ms = -1, duration_s = 0, idle_exit_s = 0, interp_us = -1;
  std::uint64_t seed = 1;
  std::vector<ds::FaultEvent> faults;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    std::string v;
    try {
      if (a == "--iface" && val(&v)) iface = v;
      else if (a == "--bus-config" && val(&v)) bus_path = v;
      else if (a == "--nodes" && val(&v)) {
        if (!parse_nodes(v, &nodes)) return usage("bad --nodes '" + v + "'");
      } else if (a == "--initial-rad" && val(&v)) {
        if (!split_numbers(v, &initial_rad)) return usage("bad --initial-rad");
      } else if (a == "--initial-counts" && val(&v)) {
        if (!split_numbers(v, &initial_counts)) return usage("bad --initial-counts");
      } else if (a == "--heartbeat-ms" && val(&v)) heartbeat_ms = std::stod(v);
      else if (a == "--lag-ms" && val(&v)) lag_ms = std::stod(v);
      else if (a == "--interpolation-period-us" && val(&v)) interp_us = std::stod(v);
      else if (a == "--duration-s" && val(&v)) duration_s = std::stod(v);
      else if (a == "--idle-exit-s" && val(&v)) idle_exit_s = std::stod(v);
      else if (a == "--seed" && val(&v)) seed = std::stoull(v);
      else if (a == "--schedule" && val(&v)) schedule_path = v;
      else if (a == "--fault" && val(&v)) {
        ds::FaultEvent e;
        std::string err;
        if (!ds::parse_fault_spec(v, &e, &err)) return usage(err);
        faults.push_back(e);
      } else {
        return usage("unknown or incomplete argument '" + a + "'");
      }
    } catch (...) {
      return usage("bad value for " + a);
    }
  }
  if (!schedule_path.empty()) {
    std::string err;
    if (!ds::load_fault_schedule(schedule_path, &faults, &err)) return usage(err);
  }

  std::vector<ds::NodeParams> params;
  ds::SimOptions opt;
  if (!bus_path.empty()) {
    std::string err;
    const auto bus = cfik::bus_config::load_bus_config(bus_path, &err);
    if (!bus) return usage(err);
    if (iface.empty()) iface = bus->interface;
    opt.heartbeat_period_us = bus->heartbeat_producer_ms * 1000u;
    opt.nominal_sync_period_us = bus->cycle_period_us;
    if (!initial_rad.empty() && initial_rad.size() != bus->joints.size()) {
      return usage("--initial-rad needs " + std::to_string(bus->joints.size()) + " values");
    }
    for (std::size_t j = 0; j < bus->joints.size(); ++j) {
      const auto& je = bus->joints[j];
      ds::NodeParams p;
      p.node = je.config.node_id;
      p.rpdo = je.config.rpdo;
      p.tpdo = je.config.tpdo;
      p.lag_s = bus->sim_lag_s;
      if (je.max_velocity_rad_s > 0) p.max_velocity_counts_s = je.max_velocity_rad_s * je.config.scaling.counts_per_rad;
      std::int32_t c = 0;
      const double q = initial_rad.empty() ? 0.0 : initial_rad[j];
      (void)cfik::hal::canopen::radians_to_counts(je.config.scaling, q, &c);
      p.initial_counts = c;
      params.push_back(p);
    }
  } else {
    if (nodes.empty()) return usage("give --bus-config or --nodes");
    if (!initial_rad.empty()) return usage("--initial-rad needs --bus-config (for the scaling)");
    for (int n : nodes) {
      ds::NodeParams p;
      p.node = static_cast<std::uint8_t>(n);
      params.push_back(p);
    }
  }
  if (!initial_counts.empty()) {
    if (initial_counts.size() != params.size()) return usage("--initial-counts needs one value per node");
    for (std::size_t i = 0; i < params.size(); ++i) params[i].initial_counts = static_cast<std::int32_t>(initial_counts[i]);
  }
  if (heartbeat_ms >= 0) opt.heartbeat_period_us = static_cast<std::uint32_t>(heartbeat_ms * 1000);
  if (interp_us > 0) {  // 0x60C2: each SYNC advances the drives by this period, whatever the wall clock says
    opt.nominal_sync_period_us = static_cast<std::uint32_t>(interp_us);
    opt.fixed_interpolation_period = true;
  }
  if (lag_ms >= 0) {
    for (auto& p : params) p.lag_s = lag_ms * 1e-3;
  }
  opt.seed = seed;
  if (iface.empty()) iface = "vcan0";

  cfik::hal::SocketCanTransport can;
  cfik::hal::SocketCanConfig cc;
  cc.interface = iface.c_str();
  cc.error_frames = false;
  const cfik::hal::OpenStatus os = can.open(cc);
  if (os != cfik::hal::OpenStatus::ok) {
    std::cerr << "cfik_drive_sim: cannot open " << iface << ": " << cfik::hal::describe(os) << "\n";
    return 3;
  }
  int rcvbuf = 1 << 20;  // vcan has no flow control (vcan-vm.md pitfall 14)
  (void)::setsockopt(can.native_handle(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  ds::DriveSim sim(can, params, opt);
  for (const auto& f : faults) sim.schedule(f);
  const std::uint64_t t0 = now_us();
  sim.start(t0);
  std::fprintf(stderr, "cfik_drive_sim: %zu node(s) on %s ready\n", params.size(), iface.c_str());
  while (!g_stop) {
    pollfd p{can.native_handle(), POLLIN, 0};
    (void)::poll(&p, 1, 2);
    const std::uint64_t t = now_us();
    sim.poll(t);
    if (duration_s > 0 && t - t0 > duration_s * 1e6) break;
    const std::uint64_t last = sim.last_frame_us() ? sim.last_frame_us() : t0;
    if (idle_exit_s > 0 && sim.frames_received() > 0 && t - last > idle_exit_s * 1e6) break;
  }
  std::fprintf(stderr, "cfik_drive_sim: done; %s", sim.summary().c_str());
  return 0;
}
