// Reading a candump -L log of a cfik CSP run back: a decoded timeline (NMT, SYNC, RPDO, TPDO,
// heartbeat, EMCY, error frames; anything else named as such) and the bring-up / cadence /
// limits check of `cfik_can_replay --check` (docs/can-bus.md, "Replay"). Tool code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cfik_bus_config/bus_config.hpp"
#include "cfik_can_log/candump.hpp"

namespace cfik::can_log {

/// One line of the timeline for a record: "+0.120000 vcan0 RPDO1 node 3: cw 0x000F (enable
/// operation) target 45612 (1.0933 rad)". `bus` (may be null) adds radians and joint names.
std::string describe_record(const LogRecord& r, std::uint64_t t0_us, const bus_config::BusFile* bus);

struct CheckOptions {
  /// Intervals between SYNCs outside +-50% of the median SYNC period that are tolerated, as a
  /// fraction of all intervals (a loaded or emulated host delays single cycles). 0 = strict.
  double irregular_sync_fraction = 0.05;
  /// A gap longer than this many median periods fails the check.
  double max_gap_periods = 3.0;
};

struct CheckReport {
  bool ok = false;
  std::vector<std::string> failures;  ///< each a sentence naming the node / line
  std::vector<std::string> notes;     ///< what was checked, counts
  std::size_t syncs = 0;
  double sync_median_us = 0.0;
  std::size_t irregular_syncs = 0;
  double max_gap_periods = 0.0;
  std::size_t targets_checked = 0;
};

/// Checks a log of a CSP run: per node (the bus file's nodes, else every node with PDO
/// traffic) an NMT start before its first RPDO, the controlwords 0x06 -> 0x07 -> 0x0F in that
/// order, a statusword in operation enabled; SYNC cadence (intervals within +-50% of the
/// median, up to irregular_sync_fraction of them excepted; no gap > max_gap_periods); and with
/// a bus file every target sent while the controlword enables operation inside the joint's
/// limits (to one count).
CheckReport check_log(const Log& log, const bus_config::BusFile* bus, const CheckOptions& options = {});

}  // namespace cfik::can_log
