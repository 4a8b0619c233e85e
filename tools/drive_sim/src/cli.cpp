// cfik_drive_sim's command line: every argument checked (docs/can-bus.md, "cfik_drive_sim").
#include "cfik_drive_sim/cli.hpp"

#include <algorithm>
#include <set>

#include "cfik_args/parse_number.hpp"
#include "cfik_args/split_commas.hpp"
#include "cfik_bus_config/bus_config.hpp"
#include "cfik_hal/canopen/units.hpp"

namespace cfik::drive_sim {

namespace {

using cfik::args::split_commas;

bool parse_int32(const std::string& s, std::int32_t* v) {
  const bool neg = !s.empty() && s[0] == '-';
  std::uint64_t m = 0;
  if (!parse_decimal(neg ? s.substr(1) : s, &m)) return false;
  if (neg ? m > 2147483648u : m > 2147483647u) return false;
  *v = neg ? static_cast<std::int32_t>(-static_cast<std::int64_t>(m)) : static_cast<std::int32_t>(m);
  return true;
}

bool parse_node_id(const std::string& s, int* n) {
  std::uint64_t v = 0;
  if (!parse_decimal(s, &v) || v < 1 || v > 127) return false;
  *n = static_cast<int>(v);
  return true;
}

// "1-7", "1,2,3", "1-3,5": decimal ids 1..127, ranges ascending, no id twice.
bool parse_nodes(const std::string& s, std::vector<int>* out, std::string* why) {
  std::set<int> seen;
  for (const std::string& item : split_commas(s)) {
    const auto dash = item.find('-');
    int a = 0, b = 0;
    if (dash == std::string::npos) {
      if (!parse_node_id(item, &a)) return (*why = "'" + item + "' is not a node id (decimal 1..127)", false);
      b = a;
    } else {
      if (!parse_node_id(item.substr(0, dash), &a) || !parse_node_id(item.substr(dash + 1), &b)) {
        return (*why = "'" + item + "' is not a node range A-B (decimal 1..127)", false);
      }
      if (a > b) return (*why = "range '" + item + "' runs backwards", false);
    }
    for (int n = a; n <= b; ++n) {
      if (!seen.insert(n).second) return (*why = "node " + std::to_string(n) + " given twice", false);
      out->push_back(n);
    }
  }
  return true;
}

bool fail(std::string* error, const std::string& m) {
  *error = m;
  return false;
}

}  // namespace

bool parse_command_line(const std::vector<std::string>& args, CliConfig* out, std::string* error) {
  std::string iface, bus_path, schedule_path, nodes_arg, rad_arg, counts_arg;
  std::vector<std::string> fault_specs;
  std::set<std::string> seen;
  bool have_heartbeat = false, have_lag = false, have_interp = false;
  std::uint64_t heartbeat_ms = 0, interp_us = 0, seed = 1;
  double lag_ms = 0.0, duration_s = 0.0, idle_exit_s = 0.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    static const char* const known[] = {"--iface",      "--bus-config", "--nodes",  "--initial-rad",
                                        "--initial-counts", "--heartbeat-ms", "--lag-ms", "--interpolation-period-us",
                                        "--duration-s", "--idle-exit-s", "--seed",  "--schedule", "--fault"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return a == k; }) == std::end(known)) {
      return fail(error, "unknown argument '" + a + "'");
    }
    if (i + 1 >= args.size()) return fail(error, a + " needs a value");
    const std::string& v = args[++i];
    if (a != "--fault" && !seen.insert(a).second) return fail(error, a + " given twice");
    const std::string bad = "bad " + a + " '" + v + "'";
    std::uint64_t u = 0;
    if (a == "--iface") {
      if (v.empty() || v.size() > 15) return fail(error, bad + ": an interface name has 1..15 characters");
      iface = v;
    } else if (a == "--bus-config") {
      if (v.empty()) return fail(error, bad + ": a file name");
      bus_path = v;
    } else if (a == "--nodes") {
      nodes_arg = v;
    } else if (a == "--initial-rad") {
      rad_arg = v;
    } else if (a == "--initial-counts") {
      counts_arg = v;
    } else if (a == "--heartbeat-ms") {
      if (!parse_decimal(v, &u) || u > kMaxCliHeartbeatMs) {
        return fail(error, bad + ": an integer 0.." + std::to_string(kMaxCliHeartbeatMs) + " (0 = no heartbeat)");
      }
      heartbeat_ms = u;
      have_heartbeat = true;
    } else if (a == "--interpolation-period-us") {
      if (!parse_decimal(v, &u) || u < kMinInterpolationPeriodUs || u > kMaxInterpolationPeriodUs) {
        return fail(error, bad + ": an integer " + std::to_string(kMinInterpolationPeriodUs) + ".." +
                               std::to_string(kMaxInterpolationPeriodUs));
      }
      interp_us = u;
      have_interp = true;
    } else if (a == "--lag-ms") {
      if (!cfik::args::parse_finite(v, &lag_ms) || lag_ms < 0.0 || lag_ms > kMaxLagMs) {
        return fail(error, bad + ": a number 0.." + std::to_string(static_cast<int>(kMaxLagMs)));
      }
      have_lag = true;
    } else if (a == "--duration-s") {
      if (!cfik::args::parse_finite(v, &duration_s) || duration_s < 0.0) return fail(error, bad + ": a number >= 0 (0 = no limit)");
    } else if (a == "--idle-exit-s") {
      if (!cfik::args::parse_finite(v, &idle_exit_s) || idle_exit_s < 0.0) return fail(error, bad + ": a number >= 0 (0 = never)");
    } else if (a == "--seed") {
      if (!parse_decimal(v, &seed)) return fail(error, bad + ": a decimal integer 0..2^64-1");
    } else if (a == "--schedule") {
      if (v.empty()) return fail(error, bad + ": a file name");
      schedule_path = v;
    } else if (a == "--fault") {
      fault_specs.push_back(v);
    }
  }

  CliConfig c;
  if (!bus_path.empty() && !nodes_arg.empty()) return fail(error, "give --bus-config or --nodes, not both");
  if (!rad_arg.empty() && !counts_arg.empty()) return fail(error, "give --initial-rad or --initial-counts, not both");
  if (!bus_path.empty()) {
    std::string err;
    const auto bus = bus_config::load_bus_config(bus_path, &err);
    if (!bus) return fail(error, err);
    c.iface = bus->interface;
    c.options.heartbeat_period_us = bus->heartbeat_producer_ms * 1000u;
    c.options.nominal_sync_period_us = bus->cycle_period_us;
    std::vector<std::string> rad;
    if (!rad_arg.empty()) {
      rad = split_commas(rad_arg);
      if (rad.size() != bus->joints.size()) {
        return fail(error, "bad --initial-rad '" + rad_arg + "': needs " + std::to_string(bus->joints.size()) +
                               " values (one per joint of " + bus_path + "), got " + std::to_string(rad.size()));
      }
    }
    for (std::size_t j = 0; j < bus->joints.size(); ++j) {
      const auto& je = bus->joints[j];
      NodeParams p;
      p.node = je.config.node_id;
      p.rpdo = je.config.rpdo;
      p.tpdo = je.config.tpdo;
      p.lag_s = bus->sim_lag_s;
      if (je.max_velocity_rad_s > 0) p.max_velocity_counts_s = je.max_velocity_rad_s * je.config.scaling.counts_per_rad;
      double q = 0.0;
      if (!rad.empty() && !cfik::args::parse_finite(rad[j], &q)) {
        return fail(error, "bad --initial-rad value " + std::to_string(j + 1) + " '" + rad[j] + "': a finite number (rad)");
      }
      std::int32_t counts = 0;
      if (hal::canopen::radians_to_counts(je.config.scaling, q, &counts) != hal::canopen::UnitStatus::ok) {
        return fail(error, "bad --initial-rad value " + std::to_string(j + 1) + " '" + (rad.empty() ? "0" : rad[j]) +
                               "': joint " + je.name +
                               " at that angle is outside the int32 count range");
      }
      p.initial_counts = counts;
      c.nodes.push_back(p);
    }
  } else {
    if (nodes_arg.empty()) return fail(error, "give --bus-config or --nodes");
    if (!rad_arg.empty()) return fail(error, "--initial-rad needs --bus-config (for the scaling)");
    std::vector<int> ids;
    std::string why;
    if (!parse_nodes(nodes_arg, &ids, &why)) return fail(error, "bad --nodes '" + nodes_arg + "': " + why);
    for (int n : ids) {
      NodeParams p;
      p.node = static_cast<std::uint8_t>(n);
      c.nodes.push_back(p);
    }
  }
  if (!counts_arg.empty()) {
    const std::vector<std::string> counts = split_commas(counts_arg);
    if (counts.size() != c.nodes.size()) {
      return fail(error, "bad --initial-counts '" + counts_arg + "': needs one value per node (" +
                             std::to_string(c.nodes.size()) + "), got " + std::to_string(counts.size()));
    }
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (!parse_int32(counts[i], &c.nodes[i].initial_counts)) {
        return fail(error, "bad --initial-counts value " + std::to_string(i + 1) + " '" + counts[i] +
                               "': a decimal integer within int32");
      }
    }
  }
  if (have_heartbeat) c.options.heartbeat_period_us = static_cast<std::uint32_t>(heartbeat_ms * 1000u);
  if (have_interp) {  // 0x60C2: each SYNC advances the drives by this period, whatever the wall clock says
    c.options.nominal_sync_period_us = static_cast<std::uint32_t>(interp_us);
    c.options.fixed_interpolation_period = true;
  }
  if (have_lag) {
    for (auto& p : c.nodes) p.lag_s = lag_ms * 1e-3;
  }
  c.options.seed = seed;
  if (!iface.empty()) c.iface = iface;
  if (c.iface.empty()) c.iface = "vcan0";
  c.duration_s = duration_s;
  c.idle_exit_s = idle_exit_s;

  std::vector<std::uint8_t> bus_nodes;
  for (const auto& p : c.nodes) bus_nodes.push_back(p.node);
  for (const std::string& spec : fault_specs) {
    FaultEvent e;
    std::string err;
    if (!parse_fault_spec(spec, &e, &err, &bus_nodes)) return fail(error, "bad --fault: " + err);
    c.faults.push_back(e);
  }
  if (!schedule_path.empty()) {
    std::string err;
    if (!load_fault_schedule(schedule_path, &c.faults, &err, &bus_nodes)) return fail(error, "bad --schedule: " + err);
  }
  *out = std::move(c);
  return true;
}

}  // namespace cfik::drive_sim
