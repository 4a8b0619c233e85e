// cfik_can_replay LOG [--check] [--bus-config FILE] [--quiet] [--strict-sync]
//                 [--sync-tolerance FRACTION] [--max-gap PERIODS]
// Reads a candump -L log (cfik_can_run's bus.log, or one candump itself wrote) and prints a
// decoded timeline: NMT, SYNC, RPDO, TPDO, heartbeat, EMCY, error frames. With --check it
// verifies the CiA 402 bring-up (NMT start per node, controlwords 0x06 -> 0x07 -> 0x0F,
// statusword in operation enabled), the SYNC cadence and, with a bus file, that every target
// lies inside the joint limits (docs/can-bus.md, "Replay").
// Exit status: 0 ok, 1 the check failed, 2 bad arguments or an unreadable log (cannot be read,
// or no frame line in it).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cfik_bus_config/bus_config.hpp"
#include "cfik_can_log/candump.hpp"
#include "cfik_can_log/replay.hpp"

namespace {
int usage() {
  std::cerr << "usage: cfik_can_replay LOG [--check] [--bus-config FILE] [--quiet] [--strict-sync]\n"
               "                       [--sync-tolerance FRACTION (0.05)] [--max-gap PERIODS (3)]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string log_path, bus_path;
  bool check = false, quiet = false, strict = false;
  double sync_tol = -1, max_gap = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") check = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--strict-sync") strict = true;
    else if (a == "--bus-config" && i + 1 < argc) bus_path = argv[++i];
    else if (a == "--sync-tolerance" && i + 1 < argc) sync_tol = std::atof(argv[++i]);
    else if (a == "--max-gap" && i + 1 < argc) max_gap = std::atof(argv[++i]);
    else if (!a.empty() && a[0] != '-' && log_path.empty()) log_path = a;
    else return usage();
  }
  if (log_path.empty()) return usage();
  std::optional<cfik::bus_config::BusFile> bus;
  std::string error;
  if (!bus_path.empty()) {
    bus = cfik::bus_config::load_bus_config(bus_path, &error);
    if (!bus) {
      std::cerr << "cfik_can_replay: " << error << "\n";
      return 2;
    }
  }
  cfik::can_log::Log log;
  if (!cfik::can_log::read_candump_file(log_path, &log, &error)) {
    std::cerr << "cfik_can_replay: " << error << "\n";
    return 2;
  }
  for (const auto& m : log.malformed) std::cerr << "cfik_can_replay: " << log_path << ": malformed " << m << "\n";
  if (log.records.empty()) {
    std::cerr << "cfik_can_replay: " << log_path << ": no candump -L frame line in " << log.lines << " lines\n";
    return 2;
  }
  const cfik::bus_config::BusFile* b = bus ? &*bus : nullptr;
  if (!quiet) {
    const std::uint64_t t0 = log.records.front().timestamp_us;
    for (const auto& r : log.records) std::cout << cfik::can_log::describe_record(r, t0, b) << "\n";
  }
  std::cout << log.records.size() << " frames, " << log.malformed.size() << " malformed lines\n";
  if (!check) return 0;
  cfik::can_log::CheckOptions opt;
  if (sync_tol >= 0) opt.irregular_sync_fraction = sync_tol;
  if (max_gap > 0) opt.max_gap_periods = max_gap;
  if (strict) opt.irregular_sync_fraction = 0.0;
  const auto rep = cfik::can_log::check_log(log, b, opt);
  for (const auto& n : rep.notes) std::cout << "check: " << n << "\n";
  for (const auto& f : rep.failures) std::cout << "check FAILED: " << f << "\n";
  std::cout << (rep.ok ? "check: OK\n" : "check: FAILED\n");
  return rep.ok ? 0 : 1;
}
