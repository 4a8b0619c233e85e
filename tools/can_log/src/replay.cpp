// The timeline and the check of a candump -L log of a CSP run (docs/can-bus.md, "Replay").
#include "cfik_can_log/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <map>

#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/nmt.hpp"
#include "cfik_hal/canopen/pdo.hpp"
#include "cfik_hal/canopen/units.hpp"

namespace cfik::can_log {

namespace co = hal::canopen;

namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char b[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(b, sizeof b, f, ap);
  va_end(ap);
  return b;
}

const char* nmt_command_name(std::uint8_t c) {
  switch (c) {
    case 0x01: return "start";
    case 0x02: return "stop";
    case 0x80: return "enter pre-operational";
    case 0x81: return "reset node";
    case 0x82: return "reset communication";
    default: return nullptr;
  }
}

const char* nmt_state_name(std::uint8_t s) {
  switch (s) {
    case 0x00: return "boot-up";
    case 0x04: return "stopped";
    case 0x05: return "operational";
    case 0x7F: return "pre-operational";
    default: return nullptr;
  }
}

const char* controlword_name(std::uint16_t cw) {
  if (cw & co::cw::kFaultReset) return "fault reset";
  switch (cw & 0x000Fu) {
    case 0x0006: return "shutdown";
    case 0x0007: return "switch on";
    case 0x000F: return "enable operation";
    case 0x0002: return "quick stop";
    case 0x0000: return "disable voltage";
    default: return "?";
  }
}

std::string hex_bytes(const LogRecord& r) {
  std::string s;
  for (std::size_t i = 0; i < r.len; ++i) s += fmt("%02X", r.data[i]);
  return s.empty() ? "-" : s;
}

const bus_config::JointEntry* joint_of(const bus_config::BusFile* bus, std::uint8_t node) {
  if (!bus) return nullptr;
  for (const auto& j : bus->joints) {
    if (j.config.node_id == node) return &j;
  }
  return nullptr;
}

std::string counts_text(const bus_config::BusFile* bus, std::uint8_t node, std::int32_t counts) {
  const auto* j = joint_of(bus, node);
  double q = 0.0;
  if (j && co::counts_to_radians(j->config.scaling, counts, &q) == co::UnitStatus::ok) {
    return fmt("%d (%s %.5f rad)", counts, j->name.c_str(), q);
  }
  return fmt("%d", counts);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

std::string describe_record(const LogRecord& r, std::uint64_t t0_us, const bus_config::BusFile* bus) {
  const double t = (static_cast<double>(r.timestamp_us) - static_cast<double>(t0_us)) * 1e-6;
  std::string head = fmt("%+11.6f %s ", t, r.iface.c_str());
  if (r.err) {
    std::string what;
    const std::pair<std::uint32_t, const char*> classes[] = {
        {hal::can_error::kTxTimeout, "tx timeout"}, {hal::can_error::kLostArbitration, "lost arbitration"},
        {hal::can_error::kController, "controller"}, {hal::can_error::kProtocol, "protocol"},
        {hal::can_error::kTransceiver, "transceiver"}, {hal::can_error::kNoAck, "no ack"},
        {hal::can_error::kBusOff, "bus-off"}, {hal::can_error::kBusError, "bus error"},
        {hal::can_error::kRestarted, "restarted"}};
    for (const auto& c : classes) {
      if (r.id & c.first) what += std::string(what.empty() ? "" : ", ") + c.second;
    }
    return head + fmt("ERROR FRAME 0x%08X (%s) data %s", r.id, what.empty() ? "no class" : what.c_str(), hex_bytes(r).c_str());
  }
  if (r.fd) return head + fmt("CAN FD frame id 0x%03X len %u (not CANopen CSP; ignored)", r.id, r.len);
  if (r.extended) return head + fmt("extended frame 0x%08X [%s] (not CANopen; ignored)", r.id, hex_bytes(r).c_str());
  hal::CanFrame f;
  (void)r.to_can_frame(&f);
  if (r.rtr) return head + fmt("remote request id 0x%03X len %u", r.id, r.len);
  const co::CobId c = co::classify_cob_id(r.id);
  const std::string bad = fmt("MALFORMED id 0x%03X len %u [%s]", r.id, r.len, hex_bytes(r).c_str());
  switch (c.kind) {
    case co::CobKind::nmt: {
      co::NmtMessage m;
      if (co::decode_nmt(f, &m) != co::CodecStatus::ok) return head + "NMT " + bad;
      const char* name = nmt_command_name(static_cast<std::uint8_t>(m.command));
      return head + (m.node == 0 ? fmt("NMT %s, all nodes", name) : fmt("NMT %s, node %u", name, m.node));
    }
    case co::CobKind::sync: {
      co::SyncMessage m;
      if (co::decode_sync(f, &m) != co::CodecStatus::ok) return head + "SYNC " + bad;
      return head + (m.has_counter ? fmt("SYNC counter %u", m.counter) : std::string("SYNC"));
    }
    case co::CobKind::emcy: {
      co::Emcy e;
      if (co::decode_emcy(f, &e) != co::CodecStatus::ok) return head + fmt("EMCY node %u ", c.node) + bad;
      if (co::is_error_reset(e)) return head + fmt("EMCY node %u: error reset (0x0000)", c.node);
      return head + fmt("EMCY node %u: error code 0x%04X, register 0x%02X", c.node, e.error_code, e.error_register);
    }
    case co::CobKind::tpdo: {
      co::CspFeedback fb;
      if (co::decode_tpdo(f, c.pdo, c.node, &fb) != co::CodecStatus::ok) return head + fmt("TPDO%u node %u ", c.pdo, c.node) + bad;
      return head + fmt("TPDO%u node %u: statusword 0x%04X (%s), position actual ", c.pdo, c.node, fb.statusword,
                        co::to_string(co::decode_statusword(fb.statusword))) +
             counts_text(bus, c.node, fb.position_actual);
    }
    case co::CobKind::rpdo: {
      co::CspCommand cmd;
      if (co::decode_rpdo(f, c.pdo, c.node, &cmd) != co::CodecStatus::ok) return head + fmt("RPDO%u node %u ", c.pdo, c.node) + bad;
      return head + fmt("RPDO%u node %u: controlword 0x%04X (%s), target ", c.pdo, c.node, cmd.controlword,
                        controlword_name(cmd.controlword)) +
             counts_text(bus, c.node, cmd.target_position);
    }
    case co::CobKind::heartbeat: {
      co::Heartbeat hb;
      if (co::decode_heartbeat(f, &hb) != co::CodecStatus::ok) return head + fmt("heartbeat node %u ", c.node) + bad;
      const char* s = nmt_state_name(static_cast<std::uint8_t>(hb.state));
      return head + fmt("heartbeat node %u: %s", c.node, s ? s : "?");
    }
    case co::CobKind::sdo_tx:
      return head + fmt("SDO response node %u [%s]", c.node, hex_bytes(r).c_str());
    case co::CobKind::sdo_rx:
      return head + fmt("SDO request node %u [%s]", c.node, hex_bytes(r).c_str());
    case co::CobKind::time:
      return head + fmt("TIME [%s]", hex_bytes(r).c_str());
    default:
      return head + fmt("unknown id 0x%03X len %u [%s]", r.id, r.len, hex_bytes(r).c_str());
  }
}

CheckReport check_log(const Log& log, const bus_config::BusFile* bus, const CheckOptions& options) {
  CheckReport rep;
  struct Node {
    std::uint8_t rpdo = 0, tpdo = 0;  // 0 = any (no bus file)
    const bus_config::JointEntry* joint = nullptr;
    std::size_t started_line = 0;      // first NMT start
    std::size_t first_rpdo_line = 0;
    std::vector<std::uint16_t> cw;     // distinct consecutive controlwords
    bool op_enabled = false;
    std::size_t rpdos = 0, tpdos = 0, bad_targets = 0;
    std::string first_bad_target;
  };
  std::map<std::uint8_t, Node> nodes;
  if (bus) {
    for (const auto& j : bus->joints) {
      Node n;
      n.rpdo = j.config.rpdo;
      n.tpdo = j.config.tpdo;
      n.joint = &j;
      nodes[j.config.node_id] = n;
    }
  } else {
    for (const auto& r : log.records) {
      if (r.err || r.fd || r.extended || r.rtr) continue;
      const co::CobId c = co::classify_cob_id(r.id);
      if ((c.kind == co::CobKind::tpdo || c.kind == co::CobKind::rpdo) && r.len == co::kCspPdoLength) nodes[c.node];
    }
    rep.notes.push_back("no bus file: nodes taken from the PDO traffic, target limits not checked");
  }
  if (nodes.empty()) rep.failures.push_back("no CSP nodes: the log has no RPDO/TPDO traffic");

  std::vector<std::uint64_t> sync_ts;
  for (const auto& r : log.records) {
    if (r.err || r.fd || r.extended || r.rtr) continue;
    hal::CanFrame f;
    if (!r.to_can_frame(&f)) continue;
    const co::CobId c = co::classify_cob_id(r.id);
    if (c.kind == co::CobKind::nmt) {
      co::NmtMessage m;
      if (co::decode_nmt(f, &m) == co::CodecStatus::ok && m.command == co::NmtCommand::start) {
        if (m.node == 0) {
          for (auto& kv : nodes) {
            if (kv.second.started_line == 0) kv.second.started_line = r.line;
          }
        } else if (nodes.count(m.node) && nodes[m.node].started_line == 0) {
          nodes[m.node].started_line = r.line;
        }
      }
      continue;
    }
    if (c.kind == co::CobKind::sync) {
      co::SyncMessage m;
      if (co::decode_sync(f, &m) == co::CodecStatus::ok) sync_ts.push_back(r.timestamp_us);
      continue;
    }
    auto it = nodes.find(c.node);
    if (it == nodes.end()) continue;
    Node& n = it->second;
    if (c.kind == co::CobKind::rpdo && (n.rpdo == 0 || n.rpdo == c.pdo)) {
      co::CspCommand cmd;
      if (co::decode_rpdo(f, c.pdo, c.node, &cmd) != co::CodecStatus::ok) continue;
      ++n.rpdos;
      if (n.first_rpdo_line == 0) n.first_rpdo_line = r.line;
      if (n.cw.empty() || n.cw.back() != cmd.controlword) n.cw.push_back(cmd.controlword);
      if (n.joint && (cmd.controlword & 0x008Fu) == 0x000Fu) {  // the drive follows this target
        ++rep.targets_checked;
        double q = 0.0;
        (void)co::counts_to_radians(n.joint->config.scaling, cmd.target_position, &q);
        const double count = 1.0 / n.joint->config.scaling.counts_per_rad;
        if (q < n.joint->config.min_position_rad - count || q > n.joint->config.max_position_rad + count) {
          if (n.bad_targets++ == 0) {
            n.first_bad_target = fmt("line %zu: %.5f rad outside [%.5f, %.5f]", r.line, q, n.joint->config.min_position_rad,
                                     n.joint->config.max_position_rad);
          }
        }
      }
    } else if (c.kind == co::CobKind::tpdo && (n.tpdo == 0 || n.tpdo == c.pdo)) {
      co::CspFeedback fb;
      if (co::decode_tpdo(f, c.pdo, c.node, &fb) != co::CodecStatus::ok) continue;
      ++n.tpdos;
      if (co::decode_statusword(fb.statusword) == co::Cia402State::operation_enabled) n.op_enabled = true;
    }
  }

  for (const auto& kv : nodes) {
    const unsigned id = kv.first;
    const Node& n = kv.second;
    const std::string who = n.joint ? fmt("node %u (%s)", id, n.joint->name.c_str()) : fmt("node %u", id);
    if (n.started_line == 0) {
      rep.failures.push_back(who + ": no NMT start");
    } else if (n.first_rpdo_line != 0 && n.first_rpdo_line < n.started_line) {
      rep.failures.push_back(fmt("%s: RPDO at line %zu before its NMT start at line %zu", who.c_str(), n.first_rpdo_line,
                                 n.started_line));
    }
    const std::uint16_t ladder[3] = {co::cw::kShutdown, co::cw::kSwitchOnCmd, co::cw::kEnableOperationCmd};
    int pos = 0;
    for (std::uint16_t cw : n.cw) {
      if (pos < 3 && cw == ladder[pos]) ++pos;
    }
    if (n.rpdos == 0) {
      rep.failures.push_back(who + ": no RPDO");
    } else if (pos < 3) {
      std::string seq;
      for (std::size_t i = 0; i < n.cw.size() && i < 8; ++i) seq += fmt("%s0x%04X", i ? " " : "", n.cw[i]);
      rep.failures.push_back(who + ": controlwords [" + seq + "] miss the 0x0006 -> 0x0007 -> 0x000F sequence");
    }
    if (!n.op_enabled) rep.failures.push_back(who + ": no statusword in operation enabled");
    if (n.bad_targets) {
      rep.failures.push_back(fmt("%s: %zu targets outside the joint limits (first: %s)", who.c_str(), n.bad_targets,
                                 n.first_bad_target.c_str()));
    }
    rep.notes.push_back(fmt("%s: NMT start line %zu, %zu RPDOs, %zu TPDOs, operation enabled %s", who.c_str(),
                            n.started_line, n.rpdos, n.tpdos, n.op_enabled ? "yes" : "no"));
  }

  rep.syncs = sync_ts.size();
  if (sync_ts.size() < 3) {
    rep.failures.push_back(fmt("only %zu SYNCs: no cadence to check", sync_ts.size()));
  } else {
    std::vector<double> iv;
    for (std::size_t i = 1; i < sync_ts.size(); ++i) {
      iv.push_back(static_cast<double>(sync_ts[i]) - static_cast<double>(sync_ts[i - 1]));
    }
    rep.sync_median_us = median_of(iv);
    const double m = rep.sync_median_us;
    std::size_t worst_at = 0;
    for (std::size_t i = 0; i < iv.size(); ++i) {
      if (iv[i] < 0.5 * m || iv[i] > 1.5 * m) ++rep.irregular_syncs;
      const double g = m > 0.0 ? iv[i] / m : 0.0;
      if (g > rep.max_gap_periods) {
        rep.max_gap_periods = g;
        worst_at = i + 1;
      }
    }
    if (m <= 0.0) rep.failures.push_back("SYNC timestamps do not advance");
    if (bus && bus->cycle_period_us > 0 && (m < 0.5 * bus->cycle_period_us || m > 1.5 * bus->cycle_period_us)) {
      rep.notes.push_back(fmt("median SYNC period %.0f us differs from the bus file's %u us by more than 50%%", m,
                              bus->cycle_period_us));
    }
    const double allowed = options.irregular_sync_fraction * static_cast<double>(iv.size());
    if (static_cast<double>(rep.irregular_syncs) > allowed) {
      rep.failures.push_back(fmt("%zu of %zu SYNC intervals outside +-50%% of the median %.0f us (allowed %.0f)",
                                 rep.irregular_syncs, iv.size(), m, std::floor(allowed)));
    }
    if (rep.max_gap_periods > options.max_gap_periods) {
      rep.failures.push_back(fmt("SYNC gap of %.1f periods before SYNC #%zu (limit %.1f)", rep.max_gap_periods, worst_at,
                                 options.max_gap_periods));
    }
    rep.notes.push_back(fmt("%zu SYNCs, median period %.0f us, %zu intervals outside +-50%%, longest gap %.2f periods",
                            rep.syncs, m, rep.irregular_syncs, rep.max_gap_periods));
  }
  if (bus) rep.notes.push_back(fmt("%zu targets checked against the joint limits", rep.targets_checked));
  if (!log.malformed.empty()) rep.notes.push_back(fmt("%zu malformed lines skipped", log.malformed.size()));
  rep.ok = rep.failures.empty();
  return rep;
}

}  // namespace cfik::can_log
