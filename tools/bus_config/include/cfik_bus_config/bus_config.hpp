// The CANopen bus configuration file (YAML, docs/can-bus.md): per joint the node id, counts per
// radian, direction, zero offset, limits and PDO numbers; the fixed CSP PDO mapping (checked);
// heartbeat and timeouts; the drive simulator's parameters. Tool code (yaml-cpp), never in
// hal/ or firmware/: the loader resolves everything into the master's fixed options.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cfik_hal/canopen/csp_master.hpp"

namespace cfik::bus_config {

/// Upper bounds the loader enforces: heartbeat times (ms) and the TPDO timeout (cycles). A lost
/// drive must reach `timeout` within a bounded time, and the master's microsecond counters must
/// not wrap.
inline constexpr std::uint32_t kMaxHeartbeatMs = 60000;
inline constexpr std::uint32_t kMaxTpdoTimeoutCycles = 1000;

struct JointEntry {
  std::string name;
  hal::canopen::CspJointConfig config;
  double max_velocity_rad_s = 0.0;  ///< the simulated drive's limit (0 = none)
  /// max_target_step_rad was not in the file: it is 1.1 * max_velocity_rad_s * the cycle period.
  bool target_step_from_velocity = true;
};

struct BusFile {
  std::string path;
  std::string interface = "vcan0";
  std::uint32_t cycle_period_us = 10000;
  std::uint32_t heartbeat_producer_ms = 100;     ///< the drives' 0x1017
  std::uint32_t heartbeat_consumer_ms = 500;     ///< the master's 0x1016 (0 = off)
  std::uint32_t tpdo_timeout_cycles = 3;
  bool sync_counter = false;
  double sim_lag_s = 0.02;                       ///< cfik_drive_sim following lag
  std::vector<JointEntry> joints;

  /// The master's options (joint_count = joints.size()).
  hal::canopen::CspMasterOptions master_options() const;
  /// Runs the bus at another cycle period: the target step limits that follow from the
  /// velocity limits are recomputed for it.
  void set_cycle_period_us(std::uint32_t period_us);
};

/// Loads and validates a bus file. On error: nullopt and "file:line: what" in *error.
std::optional<BusFile> load_bus_config(const std::string& path, std::string* error);
/// The same from a string (path only names it in messages).
std::optional<BusFile> parse_bus_config(const std::string& text, const std::string& path, std::string* error);

}  // namespace cfik::bus_config
