#include "cfik_drive_sim/drive_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cfik_hal/canopen/cia402_drive.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/pdo.hpp"

namespace cfik::drive_sim {

namespace co = hal::canopen;

namespace {

bool parse_kind(const std::string& s, FaultKind* k) {
  static const std::pair<const char*, FaultKind> kinds[] = {
      {"silent", FaultKind::silent},           {"drive_fault", FaultKind::drive_fault},
      {"wrong_statusword", FaultKind::wrong_statusword}, {"late_pdo", FaultKind::late_pdo},
      {"garbage", FaultKind::garbage}};
  for (const auto& [name, kind] : kinds) {
    if (s == name) {
      *k = kind;
      return true;
    }
  }
  return false;
}

std::int32_t saturate(double x) {
  if (!(x == x)) return 0;
  if (x >= 2147483647.0) return INT32_MAX;
  if (x <= -2147483648.0) return INT32_MIN;
  return static_cast<std::int32_t>(std::llround(x));
}

}  // namespace

const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::silent: return "silent";
    case FaultKind::drive_fault: return "drive_fault";
    case FaultKind::wrong_statusword: return "wrong_statusword";
    case FaultKind::late_pdo: return "late_pdo";
    case FaultKind::garbage: return "garbage";
  }
  return "?";
}

bool parse_number(const std::string& s, std::uint64_t* v) {
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    if (s.size() > 18) return false;  // more than 16 hex digits
    std::uint64_t x = 0;
    for (std::size_t i = 2; i < s.size(); ++i) {
      const char c = s[i];
      int h = -1;
      if (c >= '0' && c <= '9') h = c - '0';
      else if (c >= 'a' && c <= 'f') h = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') h = c - 'A' + 10;
      if (h < 0) return false;
      x = x * 16u + static_cast<std::uint64_t>(h);
    }
    *v = x;
    return true;
  }
  return parse_decimal(s, v);
}

namespace {
std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", static_cast<unsigned>(v));
  return b;
}
}  // namespace

bool validate_fault(const FaultEvent& e, std::string* error) {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (e.node > 127) return fail("bad node id " + std::to_string(e.node) + " (0 = all, 1..127)");
  if (!e.on) return true;
  switch (e.kind) {
    case FaultKind::silent:
      return true;
    case FaultKind::drive_fault:
      if (e.arg == 0 || e.arg > 0xFFFFu) {
        return fail("drive_fault EMCY code " + hex(e.arg) + " out of range 0x0001..0xFFFF (0x0000 means error reset)");
      }
      return true;
    case FaultKind::wrong_statusword:
      if (e.arg > 0xFFFFu) return fail("wrong_statusword value " + hex(e.arg) + " out of range 0..0xFFFF");
      return true;
    case FaultKind::late_pdo:
      if (e.arg < 1 || e.arg > kMaxLateSyncs) {
        return fail("late_pdo delay " + std::to_string(e.arg) + " out of range 1.." + std::to_string(kMaxLateSyncs) + " SYNCs");
      }
      return true;
    case FaultKind::garbage:
      if (e.arg < 1 || e.arg > kMaxGarbagePerSync) {
        return fail("garbage count " + std::to_string(e.arg) + " out of range 1.." + std::to_string(kMaxGarbagePerSync) +
                    " frames per SYNC");
      }
      return true;
  }
  return fail("unknown fault kind");
}

namespace {

std::string node_list(const std::vector<std::uint8_t>& nodes) {
  std::string s;
  for (std::uint8_t n : nodes) s += (s.empty() ? "" : ",") + std::to_string(n);
  return s.empty() ? "none" : s;
}

// The fields of one fault, as text; arg empty = none given.
bool make_fault(const std::string& sync, const std::string& node, const std::string& kind, bool on,
                const std::string& arg, const std::vector<std::uint8_t>* bus_nodes, FaultEvent* out, std::string* error) {
  FaultEvent e;
  std::uint64_t v = 0;
  if (!parse_decimal(sync, &v)) return (*error = "bad SYNC number '" + sync + "' (decimal, 1 = the first SYNC)", false);
  if (v == 0) return (*error = "SYNC number 0: SYNCs count from 1 (the first SYNC)", false);
  e.at_sync = v;
  if (!parse_decimal(node, &v) || v > 127) return (*error = "bad node id '" + node + "' (decimal; 0 = all, 1..127)", false);
  e.node = static_cast<std::uint8_t>(v);
  if (bus_nodes != nullptr && e.node != 0 &&
      std::find(bus_nodes->begin(), bus_nodes->end(), e.node) == bus_nodes->end()) {
    return (*error = "node " + node + " is not on the bus (nodes " + node_list(*bus_nodes) + "; 0 = all)", false);
  }
  if (!parse_kind(kind, &e.kind)) {
    return (*error = "unknown fault '" + kind + "' (silent, drive_fault, wrong_statusword, late_pdo, garbage)", false);
  }
  e.on = on;
  if (!arg.empty()) {
    if (!on) return (*error = "'off' takes no argument (got '" + arg + "')", false);
    if (e.kind == FaultKind::silent) return (*error = "silent takes no argument (got '" + arg + "')", false);
    if (!parse_number(arg, &v) || v > 0xFFFFFFFFu) {
      return (*error = "bad argument '" + arg + "' (decimal, or hex as 0x..)", false);
    }
    e.arg = static_cast<std::uint32_t>(v);
  } else if (on && e.kind != FaultKind::silent) {
    e.arg = e.kind == FaultKind::drive_fault ? 0x2310u : (e.kind == FaultKind::wrong_statusword ? 0x0040u : 1u);
  }
  if (!validate_fault(e, error)) return false;
  *out = e;
  return true;
}

}  // namespace

bool parse_fault_line(const std::string& line, FaultEvent* out, std::string* error,
                      const std::vector<std::uint8_t>* bus_nodes) {
  std::istringstream in(line);
  std::string sync, node, kind, onoff, arg, extra;
  in >> sync >> node >> kind >> onoff >> arg >> extra;
  if (!extra.empty()) return (*error = "trailing text '" + extra + "'", false);
  if (onoff != "on" && onoff != "off") {
    FaultEvent scratch;  // a bad SYNC, node or kind is named first
    if (!make_fault(sync, node, kind, true, "", bus_nodes, &scratch, error)) return false;
    return (*error = "expected on|off, got '" + onoff + "'", false);
  }
  return make_fault(sync, node, kind, onoff == "on", arg, bus_nodes, out, error);
}

bool parse_fault_spec(const std::string& spec, FaultEvent* out, std::string* error,
                      const std::vector<std::uint8_t>* bus_nodes) {
  // NODE:KIND[:ARG|:off]@SYNC
  const std::string form = "fault '" + spec + "': expected NODE:KIND[:ARG|:off]@SYNC";
  const auto at = spec.find('@');
  if (at == std::string::npos || spec.find('@', at + 1) != std::string::npos) return (*error = form, false);
  if (spec.find_first_of(" \t\r\n") != std::string::npos) return (*error = form + " (no spaces)", false);
  const std::string head = spec.substr(0, at);
  const std::string sync = spec.substr(at + 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto colon = head.find(':', start);
    parts.push_back(head.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) return (*error = form, false);
  for (const auto& p : parts) {
    if (p.empty()) return (*error = form + " (an empty field)", false);
  }
  const bool off = parts.size() == 3 && parts[2] == "off";
  const std::string arg = parts.size() == 3 && !off ? parts[2] : std::string();
  if (!make_fault(sync, parts[0], parts[1], !off, arg, bus_nodes, out, error)) {
    return (*error = "fault '" + spec + "': " + *error, false);
  }
  return true;
}

bool load_fault_schedule(const std::string& path, std::vector<FaultEvent>* out, std::string* error,
                         const std::vector<std::uint8_t>* bus_nodes) {
  std::ifstream in(path);
  if (!in) return (*error = path + ": cannot open", false);
  int lineno = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    FaultEvent e;
    std::string msg;
    if (!parse_fault_line(line, &e, &msg, bus_nodes)) return (*error = path + ":" + std::to_string(lineno) + ": " + msg, false);
    out->push_back(e);
  }
  if (in.bad()) return (*error = path + ": read error", false);
  return true;
}

DriveSim::DriveSim(hal::CanTransport& transport, std::vector<NodeParams> nodes, SimOptions options)
    : transport_(transport), options_(options), rng_(options.seed) {
  for (const NodeParams& p : nodes) {
    NodeView v;
    v.params = p;
    v.position_counts = p.initial_counts;
    v.demand_counts = p.initial_counts;
    v.received_target = p.initial_counts;
    nodes_.push_back(v);
    pending_cw_.push_back(0);
  }
}

bool DriveSim::send(const hal::CanFrame& f) { return transport_.send(f) == hal::SendStatus::ok; }

void DriveSim::boot(NodeView& n) {
  n.nmt = co::NmtState::boot_up;
  n.state = co::Cia402State::not_ready_to_switch_on;
  n.controlword = 0;
  n.rpdo_pending = false;
  if (!n.silent) send_heartbeat(n);  // the boot-up message
  n.nmt = co::NmtState::pre_operational;
  if (n.fault_active) {
    // A reset does not repair the simulated fault: the drive comes back in fault (13) and
    // reports it again, and fault resets stay refused until the fault is switched off.
    n.state = co::drive_fault_occurs().state;
    ++n.transitions;
    if (!n.silent) send_emcy(n, n.fault_code, co::error_register::kGeneric | co::error_register::kCurrent);
  }
}

void DriveSim::start(std::uint64_t now_us) {
  for (NodeView& n : nodes_) boot(n);
  next_heartbeat_us_ = now_us + options_.heartbeat_period_us;
  last_sync_us_ = 0;
  started_ = true;
}

void DriveSim::send_heartbeat(NodeView& n) {
  hal::CanFrame f;
  if (co::encode_heartbeat(n.params.node, n.nmt, &f) == co::CodecStatus::ok && send(f)) ++n.heartbeats;
}

void DriveSim::send_emcy(NodeView& n, std::uint16_t code, std::uint8_t reg) {
  co::Emcy e;
  e.node = n.params.node;
  e.error_code = code;
  e.error_register = reg;
  hal::CanFrame f;
  if (co::encode_emcy(e, &f) == co::CodecStatus::ok && send(f)) ++n.emcys;
}

bool DriveSim::schedule(const FaultEvent& e) {
  if (e.at_sync == 0 || !validate_fault(e, nullptr)) return false;
  if (e.node != 0 && std::none_of(nodes_.begin(), nodes_.end(), [&](const NodeView& n) { return n.params.node == e.node; })) {
    return false;
  }
  schedule_.push_back(e);
  return true;
}

bool DriveSim::apply(const FaultEvent& e) {
  if (!validate_fault(e, nullptr)) return false;
  for (NodeView& n : nodes_) {
    if (e.node != 0 && e.node != n.params.node) continue;
    switch (e.kind) {
      case FaultKind::silent:
        n.silent = e.on;
        break;
      case FaultKind::drive_fault:
        if (e.on) {
          n.fault_active = true;
          n.fault_code = static_cast<std::uint16_t>(e.arg);
          if (n.state != co::Cia402State::fault && n.state != co::Cia402State::fault_reaction_active) {
            n.state = co::drive_fault_occurs().state;  // 13
            ++n.transitions;
          }
          if (!n.silent) send_emcy(n, n.fault_code, co::error_register::kGeneric | co::error_register::kCurrent);
        } else {
          n.fault_active = false;  // the next fault reset (15) now succeeds
        }
        break;
      case FaultKind::wrong_statusword:
        n.wrong_statusword = e.on;
        n.wrong_statusword_value = static_cast<std::uint16_t>(e.arg);
        break;
      case FaultKind::late_pdo:
        n.late_syncs = e.on ? e.arg : 0;
        break;
      case FaultKind::garbage:
        n.garbage_per_sync = e.on ? e.arg : 0;
        break;
    }
  }
  return true;
}

void DriveSim::send_garbage(NodeView& n) {
  const std::uint8_t node = n.params.node;
  hal::CanFrame f;
  switch (rng_() % 8) {
    case 0:  // own TPDO id, wrong length
      f.id = co::tpdo_cob_id(n.params.tpdo, node);
      f.len = static_cast<std::uint8_t>(rng_() % 9);
      if (f.len == co::kCspPdoLength) f.len = 7;
      break;
    case 1:  // own TPDO id, undefined statusword
      f.id = co::tpdo_cob_id(n.params.tpdo, node);
      f.len = co::kCspPdoLength;
      f.data[0] = 0xFF;
      f.data[1] = 0xFF;
      break;
    case 2:  // EMCY id, short
      f.id = co::emcy_cob_id(node);
      f.len = static_cast<std::uint8_t>(rng_() % 8);
      break;
    case 3:  // heartbeat with an undefined state
      f.id = co::heartbeat_cob_id(node);
      f.len = 1;
      f.data[0] = 0x42;
      break;
    case 4:  // remote frame on the TPDO id
      f.id = co::tpdo_cob_id(n.params.tpdo, node);
      f.rtr = true;
      break;
    case 5:  // 29-bit id
      f.id = static_cast<std::uint32_t>(rng_() & hal::kCanExtendedIdMask);
      f.extended = true;
      f.len = static_cast<std::uint8_t>(rng_() % 9);
      break;
    default:  // any 11-bit id, any length
      f.id = static_cast<std::uint32_t>(rng_() & hal::kCanStandardIdMask);
      f.len = static_cast<std::uint8_t>(rng_() % 9);
      break;
  }
  if (!f.rtr) {
    for (std::uint8_t i = 0; i < f.len; ++i) {
      if (!(f.id == co::tpdo_cob_id(n.params.tpdo, node) && f.len == co::kCspPdoLength && i < 2)) {
        f.data[i] = static_cast<std::uint8_t>(rng_());
      }
    }
  }
  // Garbage is malformed by construction: a random frame that happens to be well formed for a
  // CANopen object (a TPDO with a defined statusword, a full EMCY, a defined heartbeat, or
  // anything addressed to the drives) is spoiled or dropped.
  const co::CobId c = f.extended ? co::CobId{} : co::classify_cob_id(f.id);
  if (!f.rtr && !f.extended) {
    if (c.kind == co::CobKind::tpdo && f.len == co::kCspPdoLength) {
      f.data[0] = 0x01;  // undefined statusword pattern
      f.data[1] = 0x00;
    } else if (c.kind == co::CobKind::emcy && f.len == co::kEmcyLength) {
      f.len = 7;
    } else if (c.kind == co::CobKind::heartbeat && f.len == 1) {
      f.data[0] = 0x42;
    } else if (c.kind == co::CobKind::nmt || c.kind == co::CobKind::sync || c.kind == co::CobKind::rpdo) {
      return;
    }
  }
  (void)send(f);
}

void DriveSim::on_nmt(const hal::CanFrame& f) {
  co::NmtMessage m;
  if (co::decode_nmt(f, &m) != co::CodecStatus::ok) return;
  for (NodeView& n : nodes_) {
    if (m.node != 0 && m.node != n.params.node) continue;
    if (n.silent) continue;
    const co::NmtState before = n.nmt;
    switch (m.command) {
      case co::NmtCommand::start: n.nmt = co::NmtState::operational; break;
      case co::NmtCommand::stop: n.nmt = co::NmtState::stopped; break;
      case co::NmtCommand::enter_pre_operational: n.nmt = co::NmtState::pre_operational; break;
      case co::NmtCommand::reset_node:
      case co::NmtCommand::reset_communication: boot(n); break;
    }
    if (n.nmt != before && options_.heartbeat_period_us != 0) send_heartbeat(n);
  }
}

void DriveSim::on_rpdo(NodeView& n, const hal::CanFrame& f) {
  co::CspCommand c;
  if (n.silent || n.nmt != co::NmtState::operational) return;
  if (co::decode_rpdo(f, n.params.rpdo, n.params.node, &c) != co::CodecStatus::ok) return;
  n.received_target = c.target_position;
  n.rpdo_pending = true;
  pending_cw_[&n - nodes_.data()] = c.controlword;
  ++n.rpdos;
}

void DriveSim::on_sync(std::uint64_t now_us) {
  ++sync_count_;
  for (const FaultEvent& e : schedule_) {
    if (e.at_sync == sync_count_) (void)apply(e);  // validated by schedule()
  }
  double dt = options_.nominal_sync_period_us * 1e-6;
  if (!options_.fixed_interpolation_period && last_sync_us_ != 0 && now_us > last_sync_us_) {
    dt = std::min(0.1, (now_us - last_sync_us_) * 1e-6);
  }
  last_sync_us_ = now_us;

  // TPDOs held back by an earlier late_pdo fault go out first.
  while (!delayed_.empty() && delayed_.front().release_sync <= sync_count_) {
    (void)send(delayed_.front().frame);
    delayed_.pop_front();
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    NodeView& n = nodes_[i];
    if (n.silent || n.nmt != co::NmtState::operational) continue;
    // The controlword and target received since the last SYNC take effect now.
    const std::uint16_t cw = n.rpdo_pending ? pending_cw_[i] : n.controlword;
    const co::Cia402State before = n.state;
    co::DriveTransition t = co::drive_apply(n.state, cw, n.controlword);
    if (t.transition == 15 && n.fault_active) t = {co::Cia402State::fault, 0};  // reset refused
    n.state = t.state;
    if (t.transition != 0) ++n.transitions;
    if (t.transition == 15) send_emcy(n, co::kEmcyErrorReset, 0);  // the error is gone
    n.controlword = cw;
    if (n.state == co::Cia402State::operation_enabled && before == co::Cia402State::operation_enabled &&
        n.rpdo_pending) {
      n.demand_counts = n.received_target;  // applied at this SYNC
    } else if (n.state != co::Cia402State::operation_enabled) {
      n.demand_counts = saturate(n.position_counts);  // not following: brake where it is
    }
    n.rpdo_pending = false;

    // CSP following: first-order lag, then the velocity limit.
    const double err = static_cast<double>(n.demand_counts) - n.position_counts;
    const double gain = n.params.lag_s > 0.0 ? 1.0 - std::exp(-dt / n.params.lag_s) : 1.0;
    const double vmax_step = n.params.max_velocity_counts_s * dt;
    n.position_counts += std::clamp(err * gain, -vmax_step, vmax_step);

    co::CspFeedback fb;
    fb.statusword = n.wrong_statusword ? n.wrong_statusword_value : co::encode_statusword(n.state);
    fb.position_actual = saturate(n.position_counts);
    hal::CanFrame f;
    if (co::encode_tpdo(n.params.tpdo, n.params.node, fb, &f) == co::CodecStatus::ok) {
      if (n.late_syncs > 0) {
        delayed_.push_back({sync_count_ + n.late_syncs, f});
      } else if (send(f)) {
        ++n.tpdos;
      }
    }
    for (std::uint32_t g = 0; g < n.garbage_per_sync; ++g) send_garbage(n);
  }
}

void DriveSim::poll(std::uint64_t now_us) {
  if (!started_) start(now_us);
  hal::CanFrame f;
  while (transport_.receive(&f) == hal::ReceiveStatus::frame) {
    ++frames_received_;
    last_frame_us_ = now_us;
    if (f.err || f.rtr || f.extended) continue;
    const co::CobId c = co::classify_cob_id(f.id);
    if (c.kind == co::CobKind::nmt) {
      on_nmt(f);
    } else if (c.kind == co::CobKind::sync) {
      co::SyncMessage s;
      if (co::decode_sync(f, &s) == co::CodecStatus::ok) on_sync(now_us);
    } else if (c.kind == co::CobKind::rpdo) {
      for (NodeView& n : nodes_) {
        if (n.params.node == c.node && n.params.rpdo == c.pdo) on_rpdo(n, f);
      }
    }
  }
  if (options_.heartbeat_period_us != 0 && now_us >= next_heartbeat_us_) {
    for (NodeView& n : nodes_) {
      if (!n.silent) send_heartbeat(n);
    }
    next_heartbeat_us_ = now_us + options_.heartbeat_period_us;
  }
}

std::string DriveSim::summary() const {
  std::ostringstream o;
  o << "syncs " << sync_count_ << ", frames received " << frames_received_ << "\n";
  for (const NodeView& n : nodes_) {
    o << "  node " << int(n.params.node) << ": " << co::to_string(n.state) << ", position " << saturate(n.position_counts)
      << " counts, rpdos " << n.rpdos << ", tpdos " << n.tpdos << ", heartbeats " << n.heartbeats << ", emcys " << n.emcys
      << ", transitions " << n.transitions << "\n";
  }
  return o.str();
}

}  // namespace cfik::drive_sim
