// cfik::hal::canopen::CspMaster: the CANopen CiA 402 cyclic-synchronous-position master as a
// JointBus backend, over any CanTransport (memory bus in tests, SocketCAN on vcan / hardware).
//
// One cycle of the control loop on the wire (docs/can-bus.md):
//   read(now):  drain every received frame (TPDOs answering the last SYNC, heartbeats, EMCYs,
//               error frames) and report each joint's state and health;
//   write(now): per joint one RPDO {controlword, target position}, then one SYNC.
// A synchronous RPDO received after SYNC n is applied by the drive at SYNC n+1, i.e. at the
// SYNC this same write() sends; the drives answer that SYNC with TPDOs the next read() sees.
// The command written in cycle k is therefore what read() reports in cycle k+1 (as the loopback).
//
// Faults (each reported per joint in JointState::health and fault_code; see the table in
// docs/can-bus.md): heartbeat timeout and TPDO timeout -> timeout (quick stop to that drive);
// statusword fault / EMCY -> drive_fault (fault reset, rising edge of bit 7, until it clears);
// statusword not operation enabled -> not_enabled (the state machine is walked back up);
// bus-off / error passive / tx failure -> bus_error; malformed or unexpected frames ->
// protocol_error (the frame is dropped, nothing it says is used). Whenever any joint is not ok
// no joint gets a new target: every drive is sent its hold position (the last target while it
// was enabled, else its actual position) from the same cycle on.
//
// Everything is resolved into fixed arrays indexed by joint at construction/configure (a
// 128-entry node -> joint table); read() and write() allocate nothing, look nothing up by key
// and never throw.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cfik_hal/can_transport.hpp"
#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/nmt.hpp"
#include "cfik_hal/canopen/units.hpp"
#include "cfik_hal/joint_bus.hpp"

namespace cfik::hal::canopen {

/// One joint's drive on the bus.
struct CspJointConfig {
  std::uint8_t node_id = 0;  ///< 1..127, unique on the bus
  JointScaling scaling{};    ///< counts per rad, direction, zero offset (valid_scaling)
  std::uint8_t rpdo = 1;     ///< RPDO number 1..4 carrying {controlword, target position}
  std::uint8_t tpdo = 1;     ///< TPDO number 1..4 carrying {statusword, position actual}
  /// Joint limits (rad); targets are clamped into them as a last safety net. min < max.
  double min_position_rad = -1e9;
  double max_position_rad = 1e9;
  /// Largest change of the target from one cycle to the next while enabled (rad, >= 0; 0 = no
  /// limit). A second safety net behind the solver's velocity limit: a controller fault that
  /// commands a jump moves the drive by at most this much per SYNC (plus one count of rounding).
  double max_target_step_rad = 0.0;
};

/// The master's options; must list exactly the joints the BusConfig has.
struct CspMasterOptions {
  CspJointConfig joints[kMaxJoints] = {};
  std::size_t joint_count = 0;
  /// Heartbeat consumer time (us): a node whose heartbeat is older is in timeout.
  /// 0 disables heartbeat supervision. A node that has sent none since activate() is in
  /// timeout this long after it (activate() itself does not wait).
  std::uint32_t heartbeat_timeout_us = 0;
  /// Consecutive cycles without a TPDO before a joint is in timeout (>= 1); fewer missing
  /// cycles report stale (retry).
  std::uint32_t tpdo_timeout_cycles = 3;
  /// Send the SYNC counter (1..240, CiA 301) with every SYNC.
  bool sync_counter = false;
  /// Most frames one read() takes from the transport (bounds the cycle's work).
  std::uint32_t max_frames_per_read = 512;
};

/// Whether options are usable for `joint_count` joints: node ids valid and unique, scalings
/// valid, PDO numbers 1..4, limits ordered, tpdo_timeout_cycles >= 1. Real-time safe: yes.
bool valid_options(const CspMasterOptions& options, std::size_t joint_count) noexcept;

/// Counters since configure(), for diagnostics. Only ever incremented.
struct CspMasterCounters {
  std::uint64_t syncs_sent = 0;
  std::uint64_t rpdos_sent = 0;
  std::uint64_t tpdos_received = 0;
  std::uint64_t heartbeats_received = 0;
  std::uint64_t emcys_received = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t malformed_frames = 0;   ///< a configured node's frame that failed decoding
  std::uint64_t unexpected_frames = 0;  ///< ids the master does not consume (other nodes, SDO...)
  std::uint64_t send_failures = 0;      ///< send() != ok
  std::uint64_t nmt_starts_sent = 0;
  std::uint64_t fault_resets_sent = 0;  ///< controlwords with the bit-7 rising edge
  std::uint64_t quick_stops_sent = 0;
  std::uint64_t targets_step_limited = 0;  ///< new targets shortened to max_target_step_rad
};

/// One joint's bus-level view (diagnostics and tests). Real-time safe to read.
struct CspJointDiagnostics {
  Cia402State state = Cia402State::unknown;  ///< from the last valid statusword
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;  ///< counts
  std::uint16_t last_controlword = 0;
  std::int32_t last_target = 0;      ///< counts, as last sent
  bool holding = true;               ///< the last RPDO carried the hold position
  NmtState nmt = NmtState::boot_up;  ///< from the last heartbeat
  bool heard = false;                ///< any heartbeat or TPDO since activate
};

class CspMaster final : public JointBus {
 public:
  /// The transport must outlive the master. Real-time safe: no.
  CspMaster(CanTransport& transport, const CspMasterOptions& options) noexcept;

  /// Real-time safe: yes.
  const CspMasterCounters& counters() const noexcept { return counters_; }
  /// Joint j's bus view (j < joint_count()). Real-time safe: yes.
  const CspJointDiagnostics& diagnostics(std::size_t j) const noexcept { return diag_[j < kMaxJoints ? j : 0]; }
  /// The joint served by `node` (-1 if none). Real-time safe: yes.
  int joint_of_node(std::uint8_t node) const noexcept { return node <= kMaxNodeId ? node_to_joint_[node] : -1; }

 protected:
  Result on_configure(const BusConfig& config) override;
  Result on_activate() override;
  Result on_read(std::uint64_t now_us, JointState* states) override;
  Result on_write(std::uint64_t now_us, const JointCommand* commands) override;
  Result on_deactivate() override;
  Result on_cleanup() override;

 private:
  void handle_frame(const CanFrame& frame, std::uint64_t now_us) noexcept;
  void handle_error_frame(const CanFrame& frame) noexcept;
  void evaluate(std::size_t j, std::uint64_t now_us, JointState* state) noexcept;
  bool send(const CanFrame& frame) noexcept;
  bool send_nmt(NmtCommand command, std::uint8_t node) noexcept;
  std::int32_t limit_target_step(const CspJointConfig& cfg, std::int32_t previous, std::int32_t wanted) noexcept;
  Result send_rpdos_and_sync(const std::int32_t* targets, bool use_targets, Cia402Goal goal) noexcept;
  void reset_runtime() noexcept;

  CanTransport& transport_;
  CspMasterOptions options_;
  bool options_valid_ = false;
  std::size_t n_ = 0;
  double dt_s_ = 0.0;
  std::int8_t node_to_joint_[kMaxNodeId + 1] = {};

  // Per joint, indexed 0..n_-1.
  CspJointDiagnostics diag_[kMaxJoints] = {};
  std::uint64_t last_heartbeat_us_[kMaxJoints] = {};
  std::uint32_t tpdos_this_cycle_[kMaxJoints] = {};
  std::uint32_t missed_cycles_[kMaxJoints] = {};
  bool have_position_[kMaxJoints] = {};
  std::int32_t prev_position_[kMaxJoints] = {};
  std::uint64_t prev_position_us_[kMaxJoints] = {};  // the read that brought prev_position_
  double velocity_rad_s_[kMaxJoints] = {};
  bool protocol_error_[kMaxJoints] = {};   // this cycle
  bool emcy_latched_[kMaxJoints] = {};
  std::uint16_t fault_code_[kMaxJoints] = {};
  bool seen_fault_state_[kMaxJoints] = {};  // since the EMCY: the drive went into fault
  bool nmt_start_pending_[kMaxJoints] = {};
  JointHealth health_[kMaxJoints] = {};     // from the last read
  std::int32_t hold_target_[kMaxJoints] = {};
  /// The last RPDO that went out gave this joint a target while it was operation enabled (so
  /// hold_target_ is where the drive is going, and the base of the next step limit). Both change
  /// only when an RPDO is really sent: a blocked send leaves the drive at the older target.
  bool target_live_[kMaxJoints] = {};

  bool bus_error_ = false;
  std::uint16_t bus_error_code_ = 0;  // the error class bits of the last error frame
  std::uint32_t good_cycles_since_bus_error_ = 0;
  bool any_unhealthy_ = true;  // from the last read: no new targets this cycle
  bool sync_sent_ = false;     // a SYNC is outstanding: TPDOs are due by the next read
  // write() had a SYNC to send, sent or not: a cycle without fresh TPDOs counts as missed even
  // when the SYNC itself could not go out (a full tx queue must not look like a quiet bus).
  bool sync_due_ = false;
  std::uint64_t activated_us_ = 0;
  bool activation_time_known_ = false;
  std::uint8_t sync_counter_ = 0;
  CspMasterCounters counters_{};
};

}  // namespace cfik::hal::canopen
