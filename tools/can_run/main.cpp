// cfik_can_run SCENARIO --bus-config FILE --out DIR [--interface IF] [--duration S] [--rate HZ]
//              [--arm NAME] [--no-sim] [--no-plots] [--with-off] [--sim-lag-ms MS]
//              [--sim-fault SPEC]... [--drive-sim PATH] [--boot-timeout S]
// Runs a scenario with one arm (default: the first CFIK arm) on the CANopen CSP master over
// SocketCAN (the other arms stay on the loopback bus), the control loop with CFIK, against a
// cfik_drive_sim process started here on the same interface (or one already running:
// --no-sim) whose drives start at the arm's start_q. The drives are brought up (NMT start, the
// CiA 402 ladder) before the cell's first cycle; then each cycle is paced at the real period
// (absolute deadlines on CLOCK_MONOTONIC; a late cycle re-phases the schedule so the drives
// always get at least half a period to answer a SYNC, instead of a burst). Writes the loopback run's report (per-arm traces, clearance,
// summary.json/md, plots unless --no-plots; the CFIK-off comparison on the loopback with
// --with-off) plus commanded_vs_actual.csv, bus.log (candump -L, every frame the master's
// transport sent or received), bus_summary.json (master counters, pacing, the measured
// command -> feedback lag) and drive_sim.log. docs/can-bus.md.
// Exit status: 0 ok; 1 a collision, a limit violation or drives that never enabled; 2 bad
// arguments or files; 3 I/O, plotting, drive simulator or bus failure; 77 no SocketCAN here
// (no AF_CAN in the kernel, or the interface is missing / down).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cfik_args/parse_number.hpp"
#include "cfik_bus_config/bus_config.hpp"
#include "cfik_can_log/candump.hpp"
#include "cfik_cell/cell.hpp"
#include "cfik_cell/plots.hpp"
#include "cfik_cell/report.hpp"
#include "cfik_cell/scenario.hpp"
#include "cfik_hal/canopen/csp_master.hpp"
#include "cfik_hal/socketcan/socketcan_transport.hpp"

extern char** environ;

namespace {

namespace co = cfik::hal::canopen;
using cfik::hal::JointBus;
using cfik::hal::Result;

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

std::uint64_t mono_us() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

void sleep_until_mono_us(std::uint64_t t_us) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_us / 1000000u);
  ts.tv_nsec = static_cast<long>((t_us % 1000000u) * 1000u);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    if (g_interrupted) return;
  }
}

int usage(const std::string& why = "") {
  if (!why.empty()) std::cerr << "cfik_can_run: " << why << "\n";
  std::cerr << "usage: cfik_can_run SCENARIO.yaml --bus-config FILE --out DIR [--interface IF] [--duration S] [--rate HZ]\n"
               "                    [--arm NAME] [--no-sim] [--no-plots] [--with-off] [--sim-lag-ms MS]\n"
               "                    [--sim-fault NODE:KIND[:ARG|:off]@SYNC]... [--drive-sim PATH] [--boot-timeout S]\n";
  return 2;
}

std::string self_dir() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : p.parent_path().string();
}

/// One cycle as the bus saw it.
struct CycleRow {
  double t_s = 0.0;
  Result read = Result::error;
  bool written = false;
  double q_cmd[cfik::hal::kMaxJoints] = {};   // what the control loop commanded
  double target[cfik::hal::kMaxJoints] = {};  // what the RPDO carried (the hold position when holding)
  double actual[cfik::hal::kMaxJoints] = {};  // the TPDO's position actual, as read() reported it
  bool holding = false;
};

/// The bus the cell gets for the CAN arm: forwards every call to the CSP master and records
/// each cycle's command, sent target and TPDO feedback. Rows are reserved up front.
class RecordingBus final : public JointBus {
 public:
  /// `time_offset_us` is added to the cell's nominal time (which starts at 0) so the master's
  /// clock continues monotonically after the bring-up cycles run before the cell starts.
  RecordingBus(co::CspMaster& master, const cfik::bus_config::BusFile& bus, std::vector<CycleRow>& rows)
      : master_(master), bus_(bus), rows_(rows) {}
  void set_time_offset_us(std::uint64_t t) { offset_us_ = t; }
  ~RecordingBus() override {
    if (master_.state() == cfik::hal::LifecycleState::active) (void)master_.deactivate();
    if (master_.state() == cfik::hal::LifecycleState::inactive) (void)master_.cleanup();
  }

 protected:
  Result on_configure(const cfik::hal::BusConfig& c) override {
    n_ = c.joint_count;
    period_s_ = c.cycle_period_us * 1e-6;
    return master_.configure(c);
  }
  Result on_activate() override { return master_.activate(); }
  Result on_read(std::uint64_t now_us, cfik::hal::JointState* states) override {
    const Result r = master_.read(now_us + offset_us_, states, n_);
    CycleRow row;
    row.t_s = static_cast<double>(now_us) * 1e-6;
    row.read = r;
    for (std::size_t j = 0; j < n_; ++j) row.actual[j] = states[j].position_rad;
    rows_.push_back(row);
    return r;
  }
  Result on_write(std::uint64_t now_us, const cfik::hal::JointCommand* commands) override {
    const Result r = master_.write(now_us + offset_us_, commands, n_);
    if (!rows_.empty() && !rows_.back().written) {
      CycleRow& row = rows_.back();
      row.written = true;
      for (std::size_t j = 0; j < n_; ++j) {
        row.q_cmd[j] = commands[j].position_rad;
        const auto& d = master_.diagnostics(j);
        double q = 0.0;
        (void)co::counts_to_radians(bus_.joints[j].config.scaling, d.last_target, &q);
        row.target[j] = q;
        row.holding = row.holding || d.holding;
      }
    }
    return r;
  }
  Result on_deactivate() override { return master_.deactivate(); }
  Result on_cleanup() override { return master_.cleanup(); }

 private:
  co::CspMaster& master_;
  const cfik::bus_config::BusFile& bus_;
  std::vector<CycleRow>& rows_;
  std::size_t n_ = 0;
  double period_s_ = 0.0;
  std::uint64_t offset_us_ = 0;
};

struct Child {
  pid_t pid = -1;
  void stop() {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    int st = 0;
    for (int i = 0; i < 100; ++i) {  // up to 5 s, then SIGKILL
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        pid = -1;
        return;
      }
      ::usleep(50000);
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    pid = -1;
  }
  bool alive() {
    if (pid <= 0) return false;
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      pid = -1;
      return false;
    }
    return true;
  }
  ~Child() { stop(); }
};

std::string csv_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, bus_path, out, iface, arm_name, drive_sim_path;
  double duration = -1, rate = -1, sim_lag_ms = -1, boot_timeout_s = 60;
  bool plots = true, start_sim = true, with_off = false;
  std::vector<std::string> sim_faults;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    auto num = [&](double* d) {
      std::string v;
      return val(&v) && cfik::args::parse_finite(v, d);
    };
    std::string v;
    if (a == "--bus-config") {
      if (!val(&bus_path)) return usage();
    } else if (a == "--out") {
      if (!val(&out)) return usage();
    } else if (a == "--interface" || a == "--iface") {
      if (!val(&iface)) return usage();
    } else if (a == "--arm") {
      if (!val(&arm_name)) return usage();
    } else if (a == "--drive-sim") {
      if (!val(&drive_sim_path)) return usage();
    } else if (a == "--sim-fault") {
      if (!val(&v)) return usage();
      sim_faults.push_back(v);
    } else if (a == "--duration") {
      if (!num(&duration) || duration <= 0) return usage("bad --duration");
    } else if (a == "--rate") {
      // The bus file's cycle_period_us range, 500 us .. 1 s.
      if (!num(&rate) || rate < 1 || rate > 2000) return usage("bad --rate (1 <= HZ <= 2000)");
    } else if (a == "--sim-lag-ms") {
      if (!num(&sim_lag_ms) || sim_lag_ms < 0 || sim_lag_ms > 10000) return usage("bad --sim-lag-ms (0 <= MS <= 10000)");
    } else if (a == "--boot-timeout") {
      if (!num(&boot_timeout_s) || boot_timeout_s <= 0 || boot_timeout_s > 3600) return usage("bad --boot-timeout (0 < S <= 3600)");
    } else if (a == "--no-plots") {
      plots = false;
    } else if (a == "--no-sim") {
      start_sim = false;
    } else if (a == "--with-off") {
      with_off = true;
    } else if (!a.empty() && a[0] != '-' && scenario_path.empty()) {
      scenario_path = a;
    } else {
      return usage("unknown argument '" + a + "'");
    }
  }
  if (scenario_path.empty() || bus_path.empty() || out.empty()) return usage();

  std::string error;
  auto scenario = cfik::cell::load_scenario(scenario_path, error);
  if (!scenario) {
    std::cerr << "cfik_can_run: " << error << "\n";
    return 2;
  }
  auto bus = cfik::bus_config::load_bus_config(bus_path, &error);
  if (!bus) {
    std::cerr << "cfik_can_run: " << error << "\n";
    return 2;
  }
  if (iface.empty()) iface = bus->interface;
  if (rate <= 0) rate = 1e6 / bus->cycle_period_us;  // the bus file's SYNC period
  scenario->rate_hz = rate;
  if (duration > 0) scenario->duration_s = duration;
  // Every cycle is a row kept in memory, reserved before the first cycle so the loop never
  // allocates; a run too long to hold is refused before any drive starts.
  // The cell's bound (cfik_cell/scenario.hpp): it keeps every cycle in memory too.
  const double cycles = cfik::cell::cell_cycles(scenario->duration_s, rate);
  if (!(cycles <= cfik::cell::kMaxCellCycles)) {
    return usage("duration x rate is " + std::to_string(static_cast<long long>(cycles)) + " cycles; at most " +
                 std::to_string(static_cast<long long>(cfik::cell::kMaxCellCycles)) + " are recorded");
  }
  const auto n_cycles = static_cast<std::size_t>(cycles);
  const auto period_us = static_cast<std::uint64_t>(std::lround(1e6 / rate));
  if (period_us != bus->cycle_period_us) {
    std::cerr << "cfik_can_run: note: cycle " << period_us << " us, the bus file says " << bus->cycle_period_us
              << " us (the rate given wins; the drive simulator is given the same period)\n";
    bus->set_cycle_period_us(static_cast<std::uint32_t>(period_us));
  }

  cfik::cell::ArmSpec* arm = nullptr;
  for (auto& a : scenario->arms) {
    if (arm_name.empty() ? a.cfik : a.name == arm_name) {
      arm = &a;
      break;
    }
  }
  if (!arm) return usage(arm_name.empty() ? "the scenario has no CFIK arm" : "no arm '" + arm_name + "' in the scenario");
  if (arm->start_q.size() != bus->joints.size()) {
    return usage("arm '" + arm->name + "' has " + std::to_string(arm->start_q.size()) + " joints, the bus file " +
                 std::to_string(bus->joints.size()));
  }
  // Positions come back as whole encoder counts: the cell's limit check allows one count.
  arm->position_resolution_rad.clear();
  for (const auto& j : bus->joints) arm->position_resolution_rad.push_back(1.0 / j.config.scaling.counts_per_rad);

  // The master's transport: SocketCAN, no filters (the log sees the whole bus), error frames on.
  cfik::hal::SocketCanTransport can;
  cfik::hal::SocketCanConfig cc;
  cc.interface = iface.c_str();
  const cfik::hal::OpenStatus os = can.open(cc);
  if (os == cfik::hal::OpenStatus::no_can_support || os == cfik::hal::OpenStatus::no_such_interface ||
      os == cfik::hal::OpenStatus::interface_down) {
    std::cerr << "cfik_can_run: SKIP: cannot use " << iface << ": " << cfik::hal::describe(os)
              << " (run it inside tools/vcan-vm, or on a Linux with `modprobe vcan`)\n";
    return 77;
  }
  if (os != cfik::hal::OpenStatus::ok) {
    std::cerr << "cfik_can_run: cannot open " << iface << ": " << cfik::hal::describe(os) << "\n";
    return 3;
  }
  {  // vcan has no flow control: a deep receive queue rides out a late cycle (SO_RCVBUFFORCE as root)
    int rcvbuf = 1 << 22;
    if (::setsockopt(can.native_handle(), SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf, sizeof rcvbuf) != 0) {
      rcvbuf = 1 << 21;
      (void)::setsockopt(can.native_handle(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    }
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "cfik_can_run: cannot create " << out << ": " << ec.message() << "\n";
    return 3;
  }
  std::FILE* log_file = std::fopen((out + "/bus.log").c_str(), "w");
  if (!log_file) {
    std::cerr << "cfik_can_run: cannot write " << out << "/bus.log\n";
    return 3;
  }
  // Lines are buffered (16 MiB, about 5 min of a 7-drive bus at 50 Hz) and written at the end,
  // or when the buffer is full: no file I/O inside the paced cycles.
  cfik::can_log::CandumpLogger logger(can, log_file, iface, std::size_t{16} << 20);

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);

  Child sim;
  if (start_sim) {
    if (drive_sim_path.empty()) drive_sim_path = self_dir() + "/cfik_drive_sim";
    std::string q0;
    for (double q : arm->start_q) q0 += (q0.empty() ? "" : ",") + csv_num(q);
    std::vector<std::string> args = {drive_sim_path, "--iface", iface, "--bus-config", bus->path, "--initial-rad", q0,
                                     "--idle-exit-s", "30", "--interpolation-period-us", std::to_string(period_us)};
    if (sim_lag_ms >= 0) {
      args.push_back("--lag-ms");
      args.push_back(csv_num(sim_lag_ms));
    }
    for (const auto& f : sim_faults) {
      args.push_back("--fault");
      args.push_back(f);
    }
    std::vector<char*> argvs;
    for (auto& s : args) argvs.push_back(s.data());
    argvs.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string sim_log = out + "/drive_sim.log";
    posix_spawn_file_actions_addopen(&fa, 1, sim_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const int rc = ::posix_spawn(&sim.pid, drive_sim_path.c_str(), &fa, nullptr, argvs.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
      sim.pid = -1;
      std::cerr << "cfik_can_run: cannot start " << drive_sim_path << ": " << std::strerror(rc) << "\n";
      return 3;
    }
  }

  // Every configured node must be heard (a heartbeat) before the master starts them; the drive
  // process can take seconds to start in the emulated VM. The frames are logged.
  {
    std::vector<bool> heard(bus->joints.size(), false);
    std::size_t count = 0;
    const std::uint64_t t0 = mono_us();
    while (count < heard.size() && mono_us() - t0 < static_cast<std::uint64_t>(boot_timeout_s * 1e6) && !g_interrupted) {
      pollfd p{can.native_handle(), POLLIN, 0};
      (void)::poll(&p, 1, 100);
      cfik::hal::CanFrame f;
      while (logger.receive(&f) == cfik::hal::ReceiveStatus::frame) {
        if (f.err || f.extended || f.len != 1 || f.id < 0x701 || f.id > 0x77F) continue;
        for (std::size_t j = 0; j < heard.size(); ++j) {
          if (!heard[j] && f.id == 0x700u + bus->joints[j].config.node_id) {
            heard[j] = true;
            ++count;
          }
        }
      }
      if (start_sim && !sim.alive()) break;
    }
    if (count < heard.size()) {
      std::cerr << "cfik_can_run: heard only " << count << " of " << heard.size() << " drives on " << iface
                << (start_sim ? " (see " + out + "/drive_sim.log)" : " (is cfik_drive_sim running? --no-sim)") << "\n";
      logger.flush();
      std::fclose(log_file);
      return 3;
    }
  }

  std::vector<CycleRow> rows;
  rows.reserve(n_cycles + 16);
  co::CspMaster master(logger, bus->master_options());
  std::uint64_t next_deadline_us = 0, late_cycles = 0, restarts = 0, max_late_us = 0, bringup_cycles = 0;
  bool bus_made = false;

  cfik::cell::BusFactory factory = [&](const cfik::cell::ArmSpec& a,
                                       const cfik::hal::BusConfig& bc) -> std::unique_ptr<cfik::hal::JointBus> {
    if (&a != arm && a.name != arm->name) return nullptr;
    if (bc.joint_count != bus->joints.size()) throw std::runtime_error("the arm's joint count differs from the bus file");
    auto b = std::make_unique<RecordingBus>(master, *bus, rows);
    if (b->configure(bc) != Result::ok) throw std::runtime_error("the CSP master refused the configuration");
    if (b->activate() != Result::ok) throw std::runtime_error("the CSP master did not activate");
    // Bring-up before the control loop starts: SYNC cycles at the real period, holding, until
    // every drive is in operation enabled with fresh feedback, then one more cycle commanding
    // the measured positions, so the cell's first read sees the real arm (not zeros).
    std::vector<cfik::hal::JointState> st(bc.joint_count);
    std::vector<cfik::hal::JointCommand> cmd(bc.joint_count);
    const std::uint64_t t_start = mono_us();
    std::uint64_t deadline = t_start;
    for (bool ready = false;; ++bringup_cycles) {
      const std::uint64_t now = bringup_cycles * period_us;
      const Result r = master.read(now, st.data(), bc.joint_count);
      for (std::size_t j = 0; j < bc.joint_count; ++j) cmd[j].position_rad = st[j].position_rad;
      (void)master.write(now, cmd.data(), bc.joint_count);
      deadline = std::max(deadline + period_us, mono_us() + period_us / 2);
      sleep_until_mono_us(deadline);
      if (ready) break;
      ready = r == Result::ok;
      if (g_interrupted) throw Interrupted();
      if (mono_us() - t_start > static_cast<std::uint64_t>(boot_timeout_s * 1e6)) {
        std::string why;
        for (std::size_t j = 0; j < bc.joint_count; ++j) {
          why += " " + bus->joints[j].name + "=" + cfik::hal::to_string(st[j].health);
        }
        throw std::runtime_error("the drives did not reach operation enabled:" + why);
      }
    }
    b->set_time_offset_us((bringup_cycles + 1) * period_us);
    bus_made = true;
    next_deadline_us = deadline + period_us;
    return b;
  };
  auto after_cycle = [&](double) {
    if (g_interrupted) throw Interrupted();
    const std::uint64_t now = mono_us();
    if (now > next_deadline_us) {
      ++late_cycles;
      max_late_us = std::max(max_late_us, now - next_deadline_us);
    }
    // The drives get at least half a period to answer the SYNC just sent: a late cycle moves
    // the schedule (no burst of back-to-back cycles whose reads would find no TPDO yet).
    if (next_deadline_us < now + period_us / 2) {
      ++restarts;
      next_deadline_us = now + period_us / 2;
    }
    sleep_until_mono_us(next_deadline_us);
    next_deadline_us += period_us;
  };
  auto progress = [&](double t) {
    std::fprintf(stderr, "\r[%s on %s] t = %5.1f / %.1f s", scenario->name.c_str(), iface.c_str(), t, scenario->duration_s);
    std::fflush(stderr);
  };

  cfik::cell::RunResult run;
  try {
    run = cfik::cell::run_cell(*scenario, true, progress, factory, after_cycle);
  } catch (const Interrupted&) {
    std::cerr << "\ncfik_can_run: interrupted\n";
    logger.flush();
    std::fclose(log_file);
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "\ncfik_can_run: " << e.what() << "\n";
    logger.flush();
    std::fclose(log_file);
    return 3;
  }
  std::fprintf(stderr, "\n");
  // The cell has destroyed the RecordingBus: the master is deactivated and cleaned up.
  (void)logger.flush();
  const bool log_ok = !logger.failed();
  std::fclose(log_file);
  sim.stop();
  if (!bus_made) {
    std::cerr << "cfik_can_run: the cell never asked for arm '" << arm->name << "''s bus\n";
    return 3;
  }

  run.bus = "arm " + arm->name + " on CANopen CSP over " + iface + " (the joint positions are the drives' feedback), the other arms on the loopback HAL";
  cfik::cell::RunResult off;
  if (with_off) off = cfik::cell::run_cell(*scenario, false);  // loopback, unpaced
  if (!cfik::cell::write_traces(run, out, error) || (with_off && !cfik::cell::write_traces(off, out + "/no_avoidance", error)) ||
      !cfik::cell::write_summary(run, with_off ? &off : nullptr, out, error)) {
    std::cerr << "cfik_can_run: " << error << "\n";
    return 3;
  }

  // commanded_vs_actual.csv and the measured lag: actual(k + s) against target(k), s = 0, 1, 2.
  const std::size_t n = bus->joints.size();
  std::ofstream cva(out + "/commanded_vs_actual.csv");
  cva << "t_s,read,holding";
  for (std::size_t j = 0; j < n; ++j) cva << ",q_cmd" << j + 1;
  for (std::size_t j = 0; j < n; ++j) cva << ",target" << j + 1;
  for (std::size_t j = 0; j < n; ++j) cva << ",actual" << j + 1;
  cva << "\n";
  std::size_t ok_cycles = 0;
  for (const auto& r : rows) {
    if (r.read == Result::ok) ++ok_cycles;
    cva << csv_num(r.t_s) << "," << cfik::hal::to_string(r.read) << "," << (r.holding ? 1 : 0);
    for (std::size_t j = 0; j < n; ++j) cva << "," << (r.written ? csv_num(r.q_cmd[j]) : "");
    for (std::size_t j = 0; j < n; ++j) cva << "," << (r.written ? csv_num(r.target[j]) : "");
    for (std::size_t j = 0; j < n; ++j) cva << "," << csv_num(r.actual[j]);
    cva << "\n";
  }
  cva.close();
  double lag_err[3] = {0, 0, 0};
  std::size_t lag_pairs = 0;
  for (std::size_t k = 0; k + 2 < rows.size(); ++k) {
    if (!rows[k].written || rows[k + 1].read != Result::ok || rows[k + 2].read != Result::ok || rows[k].read != Result::ok) continue;
    ++lag_pairs;
    for (int s = 0; s < 3; ++s) {
      double e = 0;
      for (std::size_t j = 0; j < n; ++j) e = std::max(e, std::abs(rows[k + static_cast<std::size_t>(s)].actual[j] - rows[k].target[j]));
      lag_err[s] += e;
    }
  }
  int best_lag = 0;
  for (int s = 0; s < 3; ++s) {
    if (lag_pairs) lag_err[s] /= static_cast<double>(lag_pairs);
    if (lag_err[s] < lag_err[best_lag]) best_lag = s;
  }
  const auto& c = master.counters();
  std::ofstream js(out + "/bus_summary.json");
  js << "{\n  \"interface\": " << cfik::cell::json_string(iface) << ",\n  \"arm\": " << cfik::cell::json_string(arm->name)
     << ",\n  \"bus_config\": " << cfik::cell::json_string(bus->path) << ",\n  \"period_us\": " << period_us << ",\n  \"cycles\": " << rows.size() << ",\n  \"ok_cycles\": " << ok_cycles
     << ",\n  \"late_cycles\": " << late_cycles << ",\n  \"rephased_cycles\": " << restarts
     << ",\n  \"bringup_cycles\": " << bringup_cycles << ",\n  \"max_late_ms\": " << csv_num(max_late_us * 1e-3) << ",\n  \"lag_cycles\": " << best_lag
     << ",\n  \"mean_max_error_rad_by_lag\": [" << csv_num(lag_err[0]) << ", " << csv_num(lag_err[1]) << ", "
     << csv_num(lag_err[2]) << "],\n  \"lag_pairs\": " << lag_pairs << ",\n  \"master\": {\"syncs_sent\": " << c.syncs_sent
     << ", \"rpdos_sent\": " << c.rpdos_sent << ", \"tpdos_received\": " << c.tpdos_received
     << ", \"heartbeats_received\": " << c.heartbeats_received << ", \"emcys_received\": " << c.emcys_received
     << ", \"error_frames\": " << c.error_frames << ", \"malformed_frames\": " << c.malformed_frames
     << ", \"unexpected_frames\": " << c.unexpected_frames << ", \"send_failures\": " << c.send_failures
     << ", \"nmt_starts_sent\": " << c.nmt_starts_sent << ", \"fault_resets_sent\": " << c.fault_resets_sent
     << ", \"quick_stops_sent\": " << c.quick_stops_sent << ", \"targets_step_limited\": " << c.targets_step_limited
     << "},\n  \"rx_dropped\": " << can.stats().rx_dropped
     << ",\n  \"log_lines\": " << logger.lines_logged() << "\n}\n";
  js.close();
  if (!cva || !js || !log_ok) {
    std::cerr << "cfik_can_run: writing " << out << " failed\n";
    return 3;
  }
  if (plots && !cfik::cell::draw_plots(out, error)) {
    std::cerr << "cfik_can_run: " << error << "\n";
    return 3;
  }
  std::cout << cfik::cell::summary_markdown(run, with_off ? &off : nullptr);
  std::printf("\nbus: %s, %zu cycles (%zu ok) after %llu bring-up cycles, %llu late (max %.1f ms, %llu re-phased), lag %d cycle(s), %llu SYNCs, "
              "%llu TPDOs, %llu log lines\nreport: %s/summary.md, bus log: %s/bus.log\n",
              iface.c_str(), rows.size(), ok_cycles, static_cast<unsigned long long>(bringup_cycles), static_cast<unsigned long long>(late_cycles), max_late_us * 1e-3,
              static_cast<unsigned long long>(restarts), best_lag, static_cast<unsigned long long>(c.syncs_sent),
              static_cast<unsigned long long>(c.tpdos_received), static_cast<unsigned long long>(logger.lines_logged()),
              out.c_str(), out.c_str());
  if (ok_cycles == 0) {
    std::cerr << "cfik_can_run: the drives never reached operation enabled\n";
    return 1;
  }
  return (run.collisions == 0 && run.limit_violations == 0) ? 0 : 1;
}
