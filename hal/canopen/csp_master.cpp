#include "cfik_hal/canopen/csp_master.hpp"

#include <cmath>

#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/pdo.hpp"

namespace cfik::hal::canopen {

namespace {

// fault_code values the master itself reports (CiA 301 EMCY error codes where one fits).
constexpr std::uint16_t kCodeHeartbeatTimeout = 0x8130;  // life guard / heartbeat error
constexpr std::uint16_t kCodeTpdoTimeout = 0x8250;       // PDO timeout (from the master's side)
constexpr std::uint16_t kCodeGenericFault = 0x1000;      // statusword fault without an EMCY

// Bus-level error classes that stop the bus (or make it unreliable): latched as bus_error.
constexpr std::uint32_t kSeriousErrorClasses = can_error::kBusOff | can_error::kTxTimeout | can_error::kNoAck;
constexpr std::uint8_t kSeriousControllerDetails = can_error::kCtrlRxPassive | can_error::kCtrlTxPassive |
                                                   can_error::kCtrlRxOverflow | can_error::kCtrlTxOverflow;
// Cycles of complete, error-free traffic after which a latched bus error is considered over.
constexpr std::uint32_t kBusRecoveryCycles = 2;

bool is_fault_state(Cia402State s) noexcept {
  return s == Cia402State::fault || s == Cia402State::fault_reaction_active;
}

}  // namespace

bool valid_options(const CspMasterOptions& o, std::size_t joint_count) noexcept {
  if (joint_count == 0 || joint_count > kMaxJoints || o.joint_count != joint_count) return false;
  if (o.tpdo_timeout_cycles == 0 || o.max_frames_per_read == 0) return false;
  for (std::size_t j = 0; j < joint_count; ++j) {
    const CspJointConfig& c = o.joints[j];
    if (!valid_node_id(c.node_id) || !valid_pdo_number(c.rpdo) || !valid_pdo_number(c.tpdo)) return false;
    if (!valid_scaling(c.scaling)) return false;
    if (!std::isfinite(c.min_position_rad) || !std::isfinite(c.max_position_rad) ||
        !(c.min_position_rad < c.max_position_rad)) {
      return false;
    }
    if (!std::isfinite(c.max_target_step_rad) || !(c.max_target_step_rad >= 0.0)) return false;
    for (std::size_t k = 0; k < j; ++k) {
      if (o.joints[k].node_id == c.node_id) return false;
    }
  }
  return true;
}

CspMaster::CspMaster(CanTransport& transport, const CspMasterOptions& options) noexcept
    : transport_(transport), options_(options) {
  options_valid_ = valid_options(options_, options_.joint_count);
  for (auto& e : node_to_joint_) e = -1;
}

void CspMaster::reset_runtime() noexcept {
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    diag_[j] = CspJointDiagnostics{};
    last_heartbeat_us_[j] = 0;
    tpdos_this_cycle_[j] = 0;
    missed_cycles_[j] = 0;
    have_position_[j] = false;
    prev_position_[j] = 0;
    prev_position_us_[j] = 0;
    velocity_rad_s_[j] = 0.0;
    protocol_error_[j] = false;
    emcy_latched_[j] = false;
    fault_code_[j] = 0;
    seen_fault_state_[j] = false;
    nmt_start_pending_[j] = false;
    health_[j] = JointHealth::not_enabled;
    hold_target_[j] = 0;
    target_live_[j] = false;
  }
  bus_error_ = false;
  bus_error_code_ = 0;
  good_cycles_since_bus_error_ = 0;
  any_unhealthy_ = true;
  sync_sent_ = false;
  sync_due_ = false;
  activation_time_known_ = false;
  sync_counter_ = 0;
}

Result CspMaster::on_configure(const BusConfig& config) {
  if (!options_valid_ || options_.joint_count != config.joint_count) return Result::error;
  n_ = config.joint_count;
  dt_s_ = static_cast<double>(config.cycle_period_us) * 1e-6;
  for (auto& e : node_to_joint_) e = -1;
  for (std::size_t j = 0; j < n_; ++j) node_to_joint_[options_.joints[j].node_id] = static_cast<std::int8_t>(j);
  reset_runtime();
  counters_ = CspMasterCounters{};
  return Result::ok;
}

Result CspMaster::on_activate() {
  reset_runtime();
  // NMT start, per configured node (never broadcast: other nodes on the bus are not ours).
  for (std::size_t j = 0; j < n_; ++j) {
    if (!send_nmt(NmtCommand::start, options_.joints[j].node_id)) return Result::error;
  }
  return Result::ok;
}

bool CspMaster::send(const CanFrame& frame) noexcept {
  const SendStatus s = transport_.send(frame);
  if (s == SendStatus::ok) return true;
  ++counters_.send_failures;
  if (s == SendStatus::error) {
    bus_error_ = true;
    good_cycles_since_bus_error_ = 0;
  }
  return false;
}

bool CspMaster::send_nmt(NmtCommand command, std::uint8_t node) noexcept {
  CanFrame f;
  if (encode_nmt(command, node, &f) != CodecStatus::ok) return false;
  if (!send(f)) return false;
  if (command == NmtCommand::start) ++counters_.nmt_starts_sent;
  return true;
}

void CspMaster::handle_error_frame(const CanFrame& frame) noexcept {
  ++counters_.error_frames;
  const bool controller = (frame.id & can_error::kController) != 0u && frame.len >= 2;
  const bool serious = (frame.id & kSeriousErrorClasses) != 0u ||
                       (controller && (frame.data[1] & kSeriousControllerDetails) != 0u);
  if (serious) {
    bus_error_ = true;
    bus_error_code_ = static_cast<std::uint16_t>(frame.id & 0xFFFFu);
    good_cycles_since_bus_error_ = 0;
  }
}

void CspMaster::handle_frame(const CanFrame& frame, std::uint64_t now_us) noexcept {
  if (frame.err) {
    handle_error_frame(frame);
    return;
  }
  const CobId c = frame.extended ? CobId{} : classify_cob_id(frame.id);
  const int j = (c.node != 0) ? node_to_joint_[c.node] : -1;
  if (j < 0) {  // not one of our nodes (or a broadcast object): never acted upon
    ++counters_.unexpected_frames;
    return;
  }
  const auto ju = static_cast<std::size_t>(j);
  switch (c.kind) {
    case CobKind::tpdo: {
      CspFeedback fb;
      if (c.pdo != options_.joints[ju].tpdo) {
        ++counters_.unexpected_frames;
        protocol_error_[ju] = true;
      } else if (decode_tpdo(frame, c.pdo, c.node, &fb) != CodecStatus::ok) {
        ++counters_.malformed_frames;
        protocol_error_[ju] = true;
      } else {
        ++counters_.tpdos_received;
        ++tpdos_this_cycle_[ju];
        diag_[ju].statusword = fb.statusword;
        diag_[ju].state = decode_statusword(fb.statusword);
        diag_[ju].position_actual = fb.position_actual;
        diag_[ju].heard = true;
      }
      return;
    }
    case CobKind::heartbeat: {
      Heartbeat hb;
      if (decode_heartbeat(frame, &hb) != CodecStatus::ok) {
        ++counters_.malformed_frames;
        protocol_error_[ju] = true;
        return;
      }
      ++counters_.heartbeats_received;
      last_heartbeat_us_[ju] = now_us;
      diag_[ju].nmt = hb.state;
      diag_[ju].heard = true;
      // A node that is not operational (it rebooted, or someone stopped it) is started again.
      if (hb.state != NmtState::operational && state() == LifecycleState::active) nmt_start_pending_[ju] = true;
      return;
    }
    case CobKind::emcy: {
      Emcy e;
      if (decode_emcy(frame, &e) != CodecStatus::ok) {
        ++counters_.malformed_frames;
        protocol_error_[ju] = true;
        return;
      }
      ++counters_.emcys_received;
      if (is_error_reset(e)) {
        emcy_latched_[ju] = false;
      } else {
        emcy_latched_[ju] = true;
        fault_code_[ju] = e.error_code;
        seen_fault_state_[ju] = false;
      }
      return;
    }
    default:  // SDO, an RPDO or NMT/SYNC someone else sends to our node: not ours to use
      ++counters_.unexpected_frames;
      protocol_error_[ju] = true;
      return;
  }
}

void CspMaster::evaluate(std::size_t j, std::uint64_t now_us, JointState* st) noexcept {
  const CspJointConfig& cfg = options_.joints[j];
  CspJointDiagnostics& d = diag_[j];
  const bool fresh = tpdos_this_cycle_[j] > 0;

  if (fresh) {
    // Over the time since the previous fresh position: after lost TPDOs that is several periods.
    const double span_s =
        have_position_[j] && now_us > prev_position_us_[j] ? static_cast<double>(now_us - prev_position_us_[j]) * 1e-6 : dt_s_;
    if (have_position_[j] && span_s > 0.0) {
      const double dcounts = static_cast<double>(static_cast<std::int64_t>(d.position_actual) - prev_position_[j]);
      velocity_rad_s_[j] = static_cast<double>(cfg.scaling.direction) * dcounts / cfg.scaling.counts_per_rad / span_s;
    }
    prev_position_[j] = d.position_actual;
    prev_position_us_[j] = now_us;
    have_position_[j] = true;
  }
  if (sync_due_) missed_cycles_[j] = fresh ? 0 : missed_cycles_[j] + 1;

  double q = 0.0;
  if (have_position_[j]) (void)counts_to_radians(cfg.scaling, d.position_actual, &q);
  st->position_rad = q;
  st->velocity_rad_s = fresh ? velocity_rad_s_[j] : 0.0;
  st->fault_code = 0;

  // Drive fault bookkeeping: an EMCY stays latched until the drive, having been in fault,
  // leaves it (the fault reset went through) or sends the EMCY "error reset".
  if (is_fault_state(d.state)) {
    seen_fault_state_[j] = true;
  } else if (emcy_latched_[j] && seen_fault_state_[j] && fresh) {
    emcy_latched_[j] = false;
  }

  const bool active = state() == LifecycleState::active;
  const std::uint64_t hb_ref = last_heartbeat_us_[j] != 0 ? last_heartbeat_us_[j] : activated_us_;
  const bool hb_timeout = active && options_.heartbeat_timeout_us != 0 && now_us > hb_ref &&
                          now_us - hb_ref > options_.heartbeat_timeout_us;

  JointHealth h = JointHealth::ok;
  if (bus_error_) {
    h = JointHealth::bus_error;
    st->fault_code = bus_error_code_;
  } else if (hb_timeout) {
    h = JointHealth::timeout;
    st->fault_code = kCodeHeartbeatTimeout;
  } else if (missed_cycles_[j] >= options_.tpdo_timeout_cycles) {
    h = JointHealth::timeout;
    st->fault_code = kCodeTpdoTimeout;
  } else if (is_fault_state(d.state) || emcy_latched_[j]) {
    h = JointHealth::drive_fault;
    st->fault_code = fault_code_[j] != 0 ? fault_code_[j] : kCodeGenericFault;
  } else if (protocol_error_[j]) {
    h = JointHealth::protocol_error;
  } else if (missed_cycles_[j] > 0) {
    h = JointHealth::stale;
  } else if (!have_position_[j] || d.state != Cia402State::operation_enabled ||
             (options_.heartbeat_timeout_us != 0 && d.nmt != NmtState::operational)) {
    h = JointHealth::not_enabled;
  }
  if (h != JointHealth::drive_fault && !emcy_latched_[j] && !is_fault_state(d.state)) fault_code_[j] = 0;
  st->health = h;
  health_[j] = h;
}

Result CspMaster::on_read(std::uint64_t now_us, JointState* states) {
  if (state() == LifecycleState::active && !activation_time_known_) {
    activated_us_ = now_us;
    activation_time_known_ = true;
  }
  for (std::size_t j = 0; j < n_; ++j) {
    tpdos_this_cycle_[j] = 0;
    protocol_error_[j] = false;
  }
  const std::uint64_t errors_before = counters_.error_frames;
  const bool bus_error_before = bus_error_;
  Result r = Result::ok;
  for (std::uint32_t i = 0; i < options_.max_frames_per_read; ++i) {
    CanFrame f;
    const ReceiveStatus s = transport_.receive(&f);
    if (s == ReceiveStatus::none) break;
    if (s == ReceiveStatus::error) {
      bus_error_ = true;
      good_cycles_since_bus_error_ = 0;
      r = Result::error;
      break;
    }
    handle_frame(f, now_us);
  }
  // A latched bus error ends after a few cycles of complete traffic without error frames.
  if (bus_error_before && bus_error_ && counters_.error_frames == errors_before && r == Result::ok) {
    bool complete = sync_sent_;
    for (std::size_t j = 0; j < n_; ++j) complete = complete && tpdos_this_cycle_[j] > 0;
    good_cycles_since_bus_error_ = complete ? good_cycles_since_bus_error_ + 1 : 0;
    if (good_cycles_since_bus_error_ >= kBusRecoveryCycles) {
      bus_error_ = false;
      bus_error_code_ = 0;
    }
  }
  bool unhealthy = false;
  for (std::size_t j = 0; j < n_; ++j) {
    evaluate(j, now_us, &states[j]);
    unhealthy = unhealthy || states[j].health != JointHealth::ok;
  }
  any_unhealthy_ = unhealthy;
  sync_sent_ = false;
  sync_due_ = false;
  return r;
}

// The previous target (what the drive was last told; its actual position on the first enabled
// cycle) plus at most max_target_step_rad, in counts rounded up by one so that a
// step of exactly the limit is never cut by the rounding of the two conversions.
std::int32_t CspMaster::limit_target_step(const CspJointConfig& cfg, std::int32_t previous, std::int32_t wanted) noexcept {
  if (!(cfg.max_target_step_rad > 0.0)) return wanted;
  const double step_counts = std::ceil(cfg.max_target_step_rad * cfg.scaling.counts_per_rad) + 1.0;
  const std::int64_t step = step_counts < 2147483647.0 ? static_cast<std::int64_t>(step_counts) : 2147483647;
  const std::int64_t lo = static_cast<std::int64_t>(previous) - step;
  const std::int64_t hi = static_cast<std::int64_t>(previous) + step;
  const std::int64_t w = wanted;
  if (w >= lo && w <= hi) return wanted;
  ++counters_.targets_step_limited;
  // lo and hi lie between previous and wanted, both of which fit int32.
  return static_cast<std::int32_t>(w < lo ? lo : hi);
}

Result CspMaster::on_write(std::uint64_t, const JointCommand* commands) {
  Result r = Result::ok;
  for (std::size_t j = 0; j < n_; ++j) {
    const CspJointConfig& cfg = options_.joints[j];
    CspJointDiagnostics& d = diag_[j];
    if (nmt_start_pending_[j]) {
      if (send_nmt(NmtCommand::start, cfg.node_id)) nmt_start_pending_[j] = false;
    }
    // Nothing to say before the drive's first TPDO: its state and position are unknown, and an
    // RPDO would carry a made-up controlword and target (0x0000 and 0 counts).
    if (!have_position_[j]) continue;
    // The target: a new one only when every joint is healthy; otherwise the hold position, which
    // is where the drive stands until it has been sent a live target (a drive found enabled, e.g.
    // after a restart of the master, while another joint is not ready yet).
    std::int32_t target = target_live_[j] ? hold_target_[j] : d.position_actual;
    bool holding = true;
    const bool following = d.state == Cia402State::operation_enabled;  // and it has reported (above)
    if (!following) {
      target = d.position_actual;  // not following: enabling must start where the drive is
    } else if (!any_unhealthy_) {
      double q = commands[j].position_rad;
      q = q < cfg.min_position_rad ? cfg.min_position_rad : (q > cfg.max_position_rad ? cfg.max_position_rad : q);
      std::int32_t counts = 0;
      if (radians_to_counts(cfg.scaling, q, &counts) == UnitStatus::ok) {
        // On the first enabled cycle the drive stands at its actual position.
        target = limit_target_step(cfg, target_live_[j] ? hold_target_[j] : d.position_actual, counts);
        holding = false;
      }
    }

    // The controlword: walk the state machine toward operation enabled; quick stop (11) a drive
    // whose feedback or heartbeat is lost.
    const Cia402Goal goal = health_[j] == JointHealth::timeout ? Cia402Goal::quick_stop : Cia402Goal::operation_enabled;
    const ControlwordStep step = next_controlword(d.state, goal, d.last_controlword);
    if ((step.controlword & cw::kFaultReset) != 0u && (d.last_controlword & cw::kFaultReset) == 0u) {
      ++counters_.fault_resets_sent;
    }
    if (step.controlword == cw::kQuickStopCmd && d.last_controlword != cw::kQuickStopCmd) ++counters_.quick_stops_sent;

    CanFrame f;
    if (encode_rpdo(cfg.rpdo, cfg.node_id, CspCommand{step.controlword, target}, &f) == CodecStatus::ok && send(f)) {
      ++counters_.rpdos_sent;
      d.last_controlword = step.controlword;
      d.last_target = target;
      d.holding = holding;
      hold_target_[j] = target;
      target_live_[j] = following;
    } else {
      r = worst(r, Result::retry);
    }
  }
  CanFrame sync;
  CodecStatus cs = CodecStatus::ok;
  if (options_.sync_counter) {
    sync_counter_ = static_cast<std::uint8_t>(sync_counter_ >= kMaxSyncCounter ? 1 : sync_counter_ + 1);
    cs = encode_sync(sync_counter_, &sync);
  } else {
    cs = encode_sync(&sync);
  }
  sync_due_ = true;
  if (cs == CodecStatus::ok && send(sync)) {
    ++counters_.syncs_sent;
    sync_sent_ = true;
  } else {
    r = worst(r, Result::retry);
  }
  if (bus_error_) r = Result::error;
  return r;
}

Result CspMaster::on_deactivate() {
  // Transition 5 (disable operation) at the drives' next SYNC, holding the actual position.
  for (std::size_t j = 0; j < n_; ++j) {
    CanFrame f;
    const CspCommand c{cw::kDisableOperation, diag_[j].position_actual};
    if (encode_rpdo(options_.joints[j].rpdo, options_.joints[j].node_id, c, &f) == CodecStatus::ok && send(f)) {
      diag_[j].last_controlword = c.controlword;
    }
  }
  CanFrame sync;
  if (encode_sync(&sync) == CodecStatus::ok && send(sync)) ++counters_.syncs_sent;
  return Result::ok;
}

Result CspMaster::on_cleanup() {
  // Disable voltage (transitions 7, 9, 10, 12), then the nodes go back to pre-operational.
  for (std::size_t j = 0; j < n_; ++j) {
    CanFrame f;
    const CspCommand c{cw::kDisableVoltage, diag_[j].position_actual};
    if (encode_rpdo(options_.joints[j].rpdo, options_.joints[j].node_id, c, &f) == CodecStatus::ok) (void)send(f);
  }
  CanFrame sync;
  if (encode_sync(&sync) == CodecStatus::ok) (void)send(sync);
  for (std::size_t j = 0; j < n_; ++j) (void)send_nmt(NmtCommand::enter_pre_operational, options_.joints[j].node_id);
  for (auto& e : node_to_joint_) e = -1;
  n_ = 0;
  return Result::ok;
}

}  // namespace cfik::hal::canopen
