// The value types of the joint bus: results, per-joint health, states, commands, the bus
// configuration and the lifecycle states. OS-free, no heap, C++17.
//
// Names map one to one onto ros2_control's hardware_interface:
//   JointState::position_rad   <-> state interface   "position" (rad)
//   JointState::velocity_rad_s <-> state interface   "velocity" (rad/s)
//   JointCommand::position_rad <-> command interface "position" (rad)
//   LifecycleState             <-> unconfigured / inactive / active
//   Result                     <-> return_type OK / (failure, retried) / ERROR
#pragma once

#include <cstddef>
#include <cstdint>

namespace cfik::hal {

/// Compile-time capacity of every joint bus: the most joints one bus serves.
inline constexpr std::size_t kMaxJoints = 16;

/// Result of every JointBus call. The meanings are fixed for all backends:
/// - ok:    the call did what it says; all joints are healthy.
/// - retry: transient; nothing is wrong with the caller. Hold (send no new targets this
///          cycle) and call again next cycle. Example: a drive still enabling, one late frame.
/// - error: go to the error handler (safe hold, report, deactivate or reset). Examples: a drive
///          fault, a heartbeat timeout, bus-off, a call not allowed in the current state.
enum class Result : std::uint8_t { ok, retry, error };

/// Per-joint health, reported with every state so the loop can tell which joint and what.
/// Each code has a fixed severity (result_for): the Result of read() is the worst over joints.
enum class JointHealth : std::uint8_t {
  ok,              ///< State valid and fresh; the joint follows commands.          -> ok
  not_enabled,     ///< Drive not (yet) in operation enabled while the bus is active. -> retry
  stale,           ///< No fresh feedback this cycle; the last value is repeated.    -> retry
  protocol_error,  ///< A malformed or unexpected frame from this joint was dropped. -> retry
  timeout,         ///< Feedback or heartbeat missing beyond its limit.              -> error
  drive_fault,     ///< The drive reports a fault (statusword fault, EMCY).          -> error
  bus_error,       ///< The bus itself failed (bus-off, error passive, tx failure).  -> error
};

/// The fixed severity of a health code. Real-time safe: yes.
constexpr Result result_for(JointHealth health) noexcept {
  switch (health) {
    case JointHealth::ok:
      return Result::ok;
    case JointHealth::not_enabled:
    case JointHealth::stale:
    case JointHealth::protocol_error:
      return Result::retry;
    case JointHealth::timeout:
    case JointHealth::drive_fault:
    case JointHealth::bus_error:
      return Result::error;
  }
  return Result::error;
}

/// The more severe of two results (error > retry > ok). Real-time safe: yes.
constexpr Result worst(Result a, Result b) noexcept {
  return static_cast<std::uint8_t>(a) >= static_cast<std::uint8_t>(b) ? a : b;
}

/// Lifecycle of a bus, as in ros2_control. What each state allows:
/// - unconfigured: configure() only; read() and write() return error.
/// - inactive:     configured and sized; states may be read, commands not (write() returns
///                 error); activate() or cleanup().
/// - active:       read() and write() every cycle; deactivate().
enum class LifecycleState : std::uint8_t { unconfigured, inactive, active };

/// One joint's measured state, filled by JointBus::read().
struct JointState {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  JointHealth health = JointHealth::ok;
  /// Backend detail for a fault, 0 when none (CANopen: the EMCY / 0x603F error code).
  std::uint16_t fault_code = 0;
};

/// One joint's command, consumed by JointBus::write(). Must be finite.
struct JointCommand {
  double position_rad = 0.0;
};

/// Generic bus configuration: sizes and timing. Backend specifics (node ids, scaling, lag)
/// belong to the backend's own options; everything is resolved into arrays indexed by joint.
struct BusConfig {
  std::size_t joint_count = 0;        ///< 1..kMaxJoints; joints are indexed 0..joint_count-1.
  std::uint32_t cycle_period_us = 0;  ///< The control period (> 0), e.g. 1000 for 1 kHz.
  /// Where simulated joints start (rad); hardware backends ignore it. Must be finite.
  double initial_position_rad[kMaxJoints] = {};
};

/// Names for logs and reports (static strings). Real-time safe: yes (all three).
constexpr const char* to_string(Result r) noexcept {
  switch (r) {
    case Result::ok:
      return "ok";
    case Result::retry:
      return "retry";
    case Result::error:
      return "error";
  }
  return "?";
}

constexpr const char* to_string(JointHealth h) noexcept {
  switch (h) {
    case JointHealth::ok:
      return "ok";
    case JointHealth::not_enabled:
      return "not_enabled";
    case JointHealth::stale:
      return "stale";
    case JointHealth::protocol_error:
      return "protocol_error";
    case JointHealth::timeout:
      return "timeout";
    case JointHealth::drive_fault:
      return "drive_fault";
    case JointHealth::bus_error:
      return "bus_error";
  }
  return "?";
}

constexpr const char* to_string(LifecycleState s) noexcept {
  switch (s) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::inactive:
      return "inactive";
    case LifecycleState::active:
      return "active";
  }
  return "?";
}

}  // namespace cfik::hal
