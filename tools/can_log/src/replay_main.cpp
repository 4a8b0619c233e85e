// cfik_can_replay LOG [--check] [--bus-config FILE] [--quiet] [--strict-sync]
//                 [--sync-tolerance FRACTION] [--max-gap PERIODS]
// Reads a candump -L log (cfik_can_run's bus.log, or one candump itself wrote) and prints a
// decoded timeline: NMT, SYNC, RPDO, TPDO, heartbeat, EMCY, error frames. With --check it
// verifies the CiA 402 bring-up (NMT start per node, controlwords 0x06 -> 0x07 -> 0x0F,
// statusword in operation enabled), the SYNC cadence and, with a bus file, that every target
// lies inside the joint limits (docs/can-bus.md, "Replay").
// --sync-tolerance is a fraction 0..1 (not a percentage), --max-gap a number >= 1; both parsed
// strictly. Exit status: 0 ok, 1 the check failed, 2 bad arguments (the message names the
// argument) or an unreadable log (cannot be read, or no frame line in it).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "cfik_args/parse_number.hpp"
#include "cfik_bus_config/bus_config.hpp"
#include "cfik_can_log/candump.hpp"
#include "cfik_can_log/replay.hpp"

namespace {
int usage(const std::string& why) {
  std::cerr << "cfik_can_replay: " << why
            << "\nusage: cfik_can_replay LOG [--check] [--bus-config FILE] [--quiet] [--strict-sync]\n"
               "                       [--sync-tolerance FRACTION (0.05; 0..1)] [--max-gap PERIODS (3; >= 1)]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string log_path, bus_path;
  bool check = false, quiet = false, strict = false, have_tol = false, have_gap = false;
  double sync_tol = 0.0, max_gap = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--check") check = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--strict-sync") strict = true;
    else if (a == "--bus-config" && has_value) {
      if (!bus_path.empty()) return usage("--bus-config given twice");
      bus_path = argv[++i];
      if (bus_path.empty()) return usage("bad --bus-config '': a file name");
    } else if (a == "--sync-tolerance" && has_value) {
      const char* v = argv[++i];
      if (have_tol) return usage("--sync-tolerance given twice");
      if (!cfik::args::parse_finite(v, &sync_tol) || sync_tol < 0.0 || sync_tol > 1.0) {
        return usage(std::string("bad --sync-tolerance '") + v +
                     "': a fraction of the SYNC intervals, 0..1 (0.05 = 5%; 0 = strict)");
      }
      have_tol = true;
    } else if (a == "--max-gap" && has_value) {
      const char* v = argv[++i];
      if (have_gap) return usage("--max-gap given twice");
      if (!cfik::args::parse_finite(v, &max_gap) || max_gap < 1.0) {
        return usage(std::string("bad --max-gap '") + v + "': a number of median SYNC periods >= 1");
      }
      have_gap = true;
    } else if (!a.empty() && a[0] != '-' && log_path.empty()) {
      log_path = a;
    } else if (!a.empty() && a[0] != '-') {
      return usage("a second LOG '" + a + "' (one log at a time)");
    } else {
      return usage("unknown or incomplete argument '" + a + "'");
    }
  }
  if (log_path.empty()) return usage("no LOG given");
  if (strict && have_tol) return usage("give --strict-sync or --sync-tolerance, not both");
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
  if (have_tol) opt.irregular_sync_fraction = sync_tol;
  if (have_gap) opt.max_gap_periods = max_gap;
  if (strict) opt.irregular_sync_fraction = 0.0;
  const auto rep = cfik::can_log::check_log(log, b, opt);
  for (const auto& n : rep.notes) std::cout << "check: " << n << "\n";
  for (const auto& f : rep.failures) std::cout << "check FAILED: " << f << "\n";
  std::cout << (rep.ok ? "check: OK\n" : "check: FAILED\n");
  return rep.ok ? 0 : 1;
}
