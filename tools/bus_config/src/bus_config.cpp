#include "cfik_bus_config/bus_config.hpp"

#include "cfik_hal/canopen/objects.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace cfik::bus_config {

namespace co = hal::canopen;

namespace {

struct Error {
  std::string what;
};

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& what) {
  const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  throw Error{path + ":" + std::to_string(line) + ": " + what};
}

template <typename T>
T get(const std::string& path, const YAML::Node& map, const char* key, const T& fallback, bool required = false) {
  const YAML::Node v = map[key];
  if (!v) {
    if (required) fail(path, map, std::string("missing '") + key + "'");
    return fallback;
  }
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, v, std::string("'") + key + "' has the wrong type");
  }
}

// yaml-cpp keeps the first of two equal keys and drops the second without a word: a repeated key
// is an error here, like an unknown one.
void check_keys(const std::string& path, const YAML::Node& map, const std::set<std::string>& allowed) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) fail(path, kv.first, "unknown key '" + k + "'");
    if (!seen.insert(k).second) fail(path, kv.first, "key '" + k + "' given twice");
  }
}

void check_mapping(const std::string& path, const YAML::Node& list, const std::vector<std::uint32_t>& want,
                   const char* what) {
  if (!list.IsSequence() || list.size() != want.size()) fail(path, list, std::string(what) + " must list 2 objects");
  for (std::size_t i = 0; i < want.size(); ++i) {
    std::uint32_t idx = 0;
    try {
      idx = list[i].as<std::uint32_t>();
    } catch (const YAML::Exception&) {
      fail(path, list[i], "mapping entries are object indices (e.g. 0x6040)");
    }
    if (idx != want[i]) {
      std::ostringstream o;
      o << what << " entry " << i << " is 0x" << std::hex << idx << ", cfik's CSP mapping needs 0x" << want[i];
      fail(path, list[i], o.str());
    }
  }
}

// The velocity limit over one cycle plus 10%: the solver already keeps within the limit, so the
// master's step limit only acts on a controller fault. 0 (no velocity limit) means no step limit.
double default_target_step_rad(double max_velocity_rad_s, std::uint32_t cycle_period_us) {
  return 1.1 * max_velocity_rad_s * 1e-6 * static_cast<double>(cycle_period_us);
}

}  // namespace

void BusFile::set_cycle_period_us(std::uint32_t period_us) {
  cycle_period_us = period_us;
  for (auto& j : joints) {
    if (j.target_step_from_velocity) j.config.max_target_step_rad = default_target_step_rad(j.max_velocity_rad_s, period_us);
  }
}

co::CspMasterOptions BusFile::master_options() const {
  co::CspMasterOptions o;
  o.joint_count = joints.size();
  for (std::size_t j = 0; j < joints.size() && j < hal::kMaxJoints; ++j) o.joints[j] = joints[j].config;
  o.heartbeat_timeout_us = heartbeat_consumer_ms * 1000u;
  o.tpdo_timeout_cycles = tpdo_timeout_cycles;
  o.sync_counter = sync_counter;
  return o;
}

std::optional<BusFile> parse_bus_config(const std::string& text, const std::string& path, std::string* error) {
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw Error{path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
    }
    if (!root.IsMap()) fail(path, root, "the bus file must be a map");
    check_keys(path, root, {"interface", "cycle_period_us", "sync_counter", "heartbeat", "tpdo_timeout_cycles",
                            "pdo_mapping", "sim", "joints"});
    BusFile b;
    b.path = path;
    b.interface = get<std::string>(path, root, "interface", "vcan0");
    if (b.interface.empty() || b.interface.size() > 15) fail(path, root["interface"], "interface name must be 1..15 characters");
    b.cycle_period_us = get<std::uint32_t>(path, root, "cycle_period_us", 10000);
    if (b.cycle_period_us < 500 || b.cycle_period_us > 1000000) fail(path, root, "cycle_period_us must be 500..1000000");
    b.sync_counter = get<bool>(path, root, "sync_counter", false);
    b.tpdo_timeout_cycles = get<std::uint32_t>(path, root, "tpdo_timeout_cycles", 3);
    if (b.tpdo_timeout_cycles < 1 || b.tpdo_timeout_cycles > kMaxTpdoTimeoutCycles) {
      fail(path, root["tpdo_timeout_cycles"], "tpdo_timeout_cycles must be 1.." + std::to_string(kMaxTpdoTimeoutCycles));
    }
    if (const YAML::Node hb = root["heartbeat"]) {
      if (!hb.IsMap()) fail(path, hb, "heartbeat must be a map");
      check_keys(path, hb, {"producer_ms", "consumer_timeout_ms"});
      b.heartbeat_producer_ms = get<std::uint32_t>(path, hb, "producer_ms", 100);
      b.heartbeat_consumer_ms = get<std::uint32_t>(path, hb, "consumer_timeout_ms", 500);
      // The master counts microseconds in 32 bits: beyond 4,294,967 ms the timeout would wrap
      // (536,870,912 ms became 0, supervision off). A minute is far beyond any real drive's.
      if (b.heartbeat_producer_ms > kMaxHeartbeatMs) fail(path, hb["producer_ms"], "producer_ms must be 0.." + std::to_string(kMaxHeartbeatMs));
      if (b.heartbeat_consumer_ms > kMaxHeartbeatMs) {
        fail(path, hb["consumer_timeout_ms"], "consumer_timeout_ms must be 0.." + std::to_string(kMaxHeartbeatMs));
      }
      if (b.heartbeat_consumer_ms != 0 && b.heartbeat_producer_ms == 0) {
        fail(path, hb, "producer_ms 0 (the drives send no heartbeat) needs consumer_timeout_ms 0 (supervision off)");
      }
      if (b.heartbeat_consumer_ms != 0 && b.heartbeat_consumer_ms <= b.heartbeat_producer_ms) {
        fail(path, hb, "consumer_timeout_ms must exceed producer_ms (or be 0 = off)");
      }
    }
    if (const YAML::Node m = root["pdo_mapping"]) {
      check_keys(path, m, {"rpdo", "tpdo"});
      if (m["rpdo"]) check_mapping(path, m["rpdo"], {co::od::kControlword, co::od::kTargetPosition}, "rpdo");
      if (m["tpdo"]) check_mapping(path, m["tpdo"], {co::od::kStatusword, co::od::kPositionActualValue}, "tpdo");
    }
    if (const YAML::Node s = root["sim"]) {
      check_keys(path, s, {"lag_ms"});
      b.sim_lag_s = get<double>(path, s, "lag_ms", 20.0) * 1e-3;
      if (!(b.sim_lag_s >= 0.0) || !std::isfinite(b.sim_lag_s)) fail(path, s, "lag_ms must be >= 0");
    }
    const YAML::Node joints = root["joints"];
    if (!joints || !joints.IsSequence() || joints.size() == 0) fail(path, root, "'joints' must be a non-empty list");
    if (joints.size() > hal::kMaxJoints) fail(path, joints, "at most 16 joints per bus");
    std::set<int> nodes;
    for (const YAML::Node& jn : joints) {
      if (!jn.IsMap()) fail(path, jn, "each joint must be a map");
      check_keys(path, jn, {"name", "node_id", "counts_per_rad", "direction", "zero_offset_counts", "rpdo", "tpdo",
                            "min_rad", "max_rad", "max_velocity_rad_s", "max_target_step_rad"});
      JointEntry e;
      e.name = get<std::string>(path, jn, "name", "", true);
      const int node = get<int>(path, jn, "node_id", 0, true);
      if (node < 1 || node > 127) fail(path, jn["node_id"], "node_id must be 1..127");
      if (!nodes.insert(node).second) fail(path, jn["node_id"], "node_id " + std::to_string(node) + " used twice");
      e.config.node_id = static_cast<std::uint8_t>(node);
      e.config.scaling.counts_per_rad = get<double>(path, jn, "counts_per_rad", 0.0, true);
      const int dir = get<int>(path, jn, "direction", 1);
      if (dir != 1 && dir != -1) fail(path, jn["direction"], "direction must be 1 or -1");
      e.config.scaling.direction = static_cast<std::int8_t>(dir);
      const long long zero = get<long long>(path, jn, "zero_offset_counts", 0);
      if (zero < INT32_MIN || zero > INT32_MAX) fail(path, jn["zero_offset_counts"], "zero_offset_counts must fit int32");
      e.config.scaling.zero_offset_counts = static_cast<std::int32_t>(zero);
      if (!co::valid_scaling(e.config.scaling)) fail(path, jn, "counts_per_rad must be finite and > 0");
      const int rpdo = get<int>(path, jn, "rpdo", 1), tpdo = get<int>(path, jn, "tpdo", 1);
      if (rpdo < 1 || rpdo > 4) fail(path, jn["rpdo"], "rpdo must be 1..4");
      if (tpdo < 1 || tpdo > 4) fail(path, jn["tpdo"], "tpdo must be 1..4");
      e.config.rpdo = static_cast<std::uint8_t>(rpdo);
      e.config.tpdo = static_cast<std::uint8_t>(tpdo);
      e.config.min_position_rad = get<double>(path, jn, "min_rad", -1e9);
      e.config.max_position_rad = get<double>(path, jn, "max_rad", 1e9);
      if (!(e.config.min_position_rad < e.config.max_position_rad)) fail(path, jn, "min_rad must be below max_rad");
      e.max_velocity_rad_s = get<double>(path, jn, "max_velocity_rad_s", 0.0);
      if (!(e.max_velocity_rad_s >= 0.0)) fail(path, jn, "max_velocity_rad_s must be >= 0");
      e.target_step_from_velocity = !jn["max_target_step_rad"];
      e.config.max_target_step_rad = get<double>(path, jn, "max_target_step_rad", 0.0);
      if (e.target_step_from_velocity) e.config.max_target_step_rad = default_target_step_rad(e.max_velocity_rad_s, b.cycle_period_us);
      if (!std::isfinite(e.config.max_target_step_rad) || !(e.config.max_target_step_rad >= 0.0)) {
        fail(path, jn, "max_target_step_rad must be finite and >= 0");
      }
      b.joints.push_back(e);
    }
    std::string why;
    if (!co::valid_options(b.master_options(), b.joints.size())) fail(path, root, "the options are not valid for the master");
    return b;
  } catch (const Error& e) {
    *error = e.what;
  } catch (const YAML::Exception& e) {
    *error = path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
  }
  return std::nullopt;
}

std::optional<BusFile> load_bus_config(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_bus_config(ss.str(), path, error);
}

}  // namespace cfik::bus_config
