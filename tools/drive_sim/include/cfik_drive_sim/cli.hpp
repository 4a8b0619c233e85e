// The cfik_drive_sim command line, parsed and checked (tools/drive_sim/src/main.cpp; the
// options are in docs/can-bus.md, "cfik_drive_sim"). Tool code: reads the bus file and the fault
// schedule, allocates.
#pragma once

#include <string>
#include <vector>

#include "cfik_drive_sim/drive_sim.hpp"

namespace cfik::drive_sim {

/// Bounds of the numeric options (the master's, see tools/bus_config: heartbeat times and the
/// bus file's cycle_period_us range).
inline constexpr std::uint32_t kMaxCliHeartbeatMs = 60000;
inline constexpr std::uint32_t kMinInterpolationPeriodUs = 500;
inline constexpr std::uint32_t kMaxInterpolationPeriodUs = 1000000;
inline constexpr double kMaxLagMs = 10000.0;

struct CliConfig {
  std::string iface;                ///< from --iface, else the bus file's, else vcan0
  std::vector<NodeParams> nodes;    ///< one per drive, node ids unique
  SimOptions options;
  std::vector<FaultEvent> faults;   ///< --fault and --schedule, every node id on the bus
  double duration_s = 0.0;          ///< 0 = no limit
  double idle_exit_s = 0.0;         ///< 0 = never
};

/// Parses the arguments after the program name. Every value is checked: node ids decimal
/// 1..127, unique (a list "1,2,5" and ranges "1-7" may be mixed: "1-3,5"); --initial-counts
/// integers within int32; --initial-rad finite and convertible to int32 counts by the joint's
/// scaling (needs --bus-config); --heartbeat-ms an integer 0..60000; --interpolation-period-us
/// an integer 500..1000000; --lag-ms finite, 0..10000; --duration-s and --idle-exit-s finite
/// and >= 0; --seed a decimal integer; --iface 1..15 characters; each single-valued option at
/// most once; --bus-config and --nodes exclusive, so are --initial-rad and --initial-counts.
/// Returns false with *error naming the argument (the caller exits 2).
bool parse_command_line(const std::vector<std::string>& args, CliConfig* out, std::string* error);

}  // namespace cfik::drive_sim
