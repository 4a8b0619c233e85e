// cfik::drive_sim::DriveSim: the drive side of the CANopen CiA 402 CSP bus for any number of
// node ids on one CanTransport. Tool code (not real-time, may allocate); the same class runs
// in-process over the memory bus in tests and as the cfik_drive_sim process over SocketCAN.
//
// Per node: NMT (boot-up, pre-operational, operational, stopped; reset), heartbeat production,
// the CiA 402 state machine (hal/canopen drive_apply), RPDO {controlword, target} buffered and
// applied at the next SYNC (so a target sent after SYNC n is applied at SYNC n+1), CSP position
// following with a first-order lag and a velocity limit, and one TPDO {statusword, position
// actual} answering every SYNC. Injectable faults: stop answering, drive fault with EMCY,
// wrong statusword, late TPDOs, garbage frames; now or scheduled at a SYNC count. A simulated
// drive fault survives an NMT reset: the drive boots back into fault and sends its EMCY again.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "cfik_args/parse_number.hpp"
#include "cfik_hal/can_transport.hpp"
#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/nmt.hpp"

namespace cfik::drive_sim {

struct NodeParams {
  std::uint8_t node = 1;                 ///< 1..127
  std::uint8_t rpdo = 1, tpdo = 1;       ///< PDO numbers 1..4
  std::int32_t initial_counts = 0;       ///< position actual at power on
  double lag_s = 0.02;                   ///< first-order lag time constant (0 = none)
  double max_velocity_counts_s = 1e12;   ///< velocity limit (counts/s)
};

struct SimOptions {
  std::uint32_t heartbeat_period_us = 100000;  ///< 0 = no heartbeat
  std::uint32_t nominal_sync_period_us = 10000;  ///< dt for the first SYNC (later: measured)
  /// CSP drives interpolate each SYNC over their interpolation time period (0x60C2), not over
  /// the measured SYNC interval: true = every SYNC advances by nominal_sync_period_us (what a
  /// drive does, and what keeps the motion per SYNC right when the master's host is slow or
  /// emulated); false = by the measured interval (at most 0.1 s).
  bool fixed_interpolation_period = false;
  std::uint64_t seed = 1;                      ///< garbage frames
};

enum class FaultKind : std::uint8_t { silent, drive_fault, wrong_statusword, late_pdo, garbage };

/// The most garbage frames per SYNC (garbage:N) and the longest TPDO delay in SYNCs
/// (late_pdo:N) a fault may ask for.
inline constexpr std::uint32_t kMaxGarbagePerSync = 1000;
inline constexpr std::uint32_t kMaxLateSyncs = 1000;

/// A fault switched on (on = true, with arg) or off at SYNC number at_sync (1 = the first SYNC;
/// 0 is not a SYNC number: schedule() refuses it). arg (only with on): drive_fault = EMCY error
/// code 0x0001..0xFFFF (0x0000 would mean "error reset"), wrong_statusword = the statusword
/// sent (0..0xFFFF), late_pdo = SYNCs of delay (1..kMaxLateSyncs), garbage = frames per SYNC
/// (1..kMaxGarbagePerSync); silent takes none.
struct FaultEvent {
  std::uint64_t at_sync = 0;
  std::uint8_t node = 0;  ///< 0 = every node
  FaultKind kind = FaultKind::silent;
  bool on = true;
  std::uint32_t arg = 0;
};

/// Checks e.node (0..127) and e.arg against the ranges above (at_sync is not checked: apply()
/// ignores it). Returns false with a message on error.
bool validate_fault(const FaultEvent& e, std::string* error);

/// Strict unsigned numbers: cfik::args::parse_decimal (decimal digits only, no sign, no space, no
/// leading zero: "010" is refused rather than read as octal or as ten), and parse_number, which
/// also takes explicit hex "0x1F". False on anything else or on overflow of 64 bits.
using cfik::args::parse_decimal;
bool parse_number(const std::string& s, std::uint64_t* v);

/// Parses "SYNC NODE KIND on|off [ARG]" (or the compact CLI form "NODE:KIND[:ARG]@SYNC", and
/// "NODE:KIND:off@SYNC"); kind names: silent, drive_fault, wrong_statusword, late_pdo, garbage.
/// SYNC (1..2^64-1) and NODE (0 = all, 1..127) are decimal; ARG is decimal or 0x hex, in the
/// range of its kind (FaultEvent); without ARG the defaults are drive_fault 0x2310,
/// wrong_statusword 0x0040, late_pdo 1, garbage 1. With bus_nodes, a NODE other than 0 must be
/// one of them. Returns false with a message on error.
bool parse_fault_line(const std::string& line, FaultEvent* out, std::string* error,
                      const std::vector<std::uint8_t>* bus_nodes = nullptr);
bool parse_fault_spec(const std::string& spec, FaultEvent* out, std::string* error,
                      const std::vector<std::uint8_t>* bus_nodes = nullptr);
/// A schedule file: one parse_fault_line per line, '#' comments; errors name file:line.
bool load_fault_schedule(const std::string& path, std::vector<FaultEvent>* out, std::string* error,
                         const std::vector<std::uint8_t>* bus_nodes = nullptr);

const char* to_string(FaultKind k);

struct NodeView {
  NodeParams params;
  hal::canopen::NmtState nmt = hal::canopen::NmtState::boot_up;
  hal::canopen::Cia402State state = hal::canopen::Cia402State::not_ready_to_switch_on;
  double position_counts = 0.0;
  std::int32_t demand_counts = 0;     ///< the target applied at the last SYNC
  std::int32_t received_target = 0;   ///< the last RPDO's target (applied at the next SYNC)
  bool rpdo_pending = false;
  std::uint16_t controlword = 0;      ///< last applied
  std::uint64_t rpdos = 0, tpdos = 0, heartbeats = 0, emcys = 0;
  std::uint64_t transitions = 0;
  // faults
  bool silent = false;
  bool fault_active = false;
  std::uint16_t fault_code = 0;
  bool wrong_statusword = false;
  std::uint16_t wrong_statusword_value = 0;
  std::uint32_t late_syncs = 0;
  std::uint32_t garbage_per_sync = 0;
};

class DriveSim {
 public:
  DriveSim(hal::CanTransport& transport, std::vector<NodeParams> nodes, SimOptions options);

  /// Power on: every node sends its boot-up heartbeat and enters pre-operational.
  void start(std::uint64_t now_us);
  /// Takes every received frame and acts on it; produces heartbeats that are due.
  void poll(std::uint64_t now_us);
  /// Applies a fault now (at_sync ignored). False (nothing applied) when validate_fault
  /// refuses it.
  bool apply(const FaultEvent& e);
  /// Queues a fault for its SYNC. False (not queued) for at_sync 0, a node not on this bus, or
  /// an event validate_fault refuses.
  bool schedule(const FaultEvent& e);

  std::size_t node_count() const { return nodes_.size(); }
  const NodeView& node(std::size_t i) const { return nodes_[i]; }
  std::uint64_t sync_count() const { return sync_count_; }
  std::uint64_t frames_received() const { return frames_received_; }
  std::uint64_t last_frame_us() const { return last_frame_us_; }
  /// A line per node, for logs.
  std::string summary() const;

 private:
  void on_nmt(const hal::CanFrame& f);
  void on_sync(std::uint64_t now_us);
  void on_rpdo(NodeView& n, const hal::CanFrame& f);
  void send_heartbeat(NodeView& n);
  void send_emcy(NodeView& n, std::uint16_t code, std::uint8_t reg);
  void send_garbage(NodeView& n);
  void boot(NodeView& n);
  bool send(const hal::CanFrame& f);

  struct Delayed {
    std::uint64_t release_sync;
    hal::CanFrame frame;
  };

  hal::CanTransport& transport_;
  std::vector<NodeView> nodes_;
  std::vector<std::uint16_t> pending_cw_;  // per node: the controlword of the pending RPDO
  SimOptions options_;
  std::vector<FaultEvent> schedule_;
  std::deque<Delayed> delayed_;
  std::mt19937_64 rng_;
  std::uint64_t sync_count_ = 0;
  std::uint64_t last_sync_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint64_t frames_received_ = 0;
  std::uint64_t last_frame_us_ = 0;
  bool started_ = false;
};

}  // namespace cfik::drive_sim
