// The bus file loader: the shipped file loads into the master's options; every malformed or
// out-of-range entry is an error with file:line, never a value that silently means something else.
#include <gtest/gtest.h>

#include <string>

#include "cfik_bus_config/bus_config.hpp"

namespace {

using cfik::bus_config::parse_bus_config;

const std::string kBase = R"(interface: vcan0
cycle_period_us: 10000
tpdo_timeout_cycles: 3
heartbeat:
  producer_ms: 100
  consumer_timeout_ms: 500
joints:
  - {name: j1, node_id: 1, counts_per_rad: 1000, min_rad: -1, max_rad: 1, max_velocity_rad_s: 1}
  - {name: j2, node_id: 2, counts_per_rad: 1000, direction: -1, zero_offset_counts: 5}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expect_error(const std::string& text, const std::string& line, const std::string& what) {
  std::string error;
  EXPECT_FALSE(parse_bus_config(text, "bus.yaml", &error).has_value()) << text;
  EXPECT_NE(error.find("bus.yaml:" + line + ":"), std::string::npos) << error;
  EXPECT_NE(error.find(what), std::string::npos) << error;
}

}  // namespace

TEST(BusConfig, ShippedFileLoads) {
  std::string error;
  const auto b = cfik::bus_config::load_bus_config(std::string(CFIK_SOURCE_DIR) + "/tools/scenarios/can/baxter_right.yaml", &error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_EQ(b->joints.size(), 7u);
  EXPECT_EQ(b->master_options().heartbeat_timeout_us, 2000u * 1000u);
  EXPECT_EQ(b->master_options().tpdo_timeout_cycles, 10u);
}

TEST(BusConfig, BaseLoadsWithItsValues) {
  std::string error;
  const auto b = parse_bus_config(kBase, "bus.yaml", &error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_EQ(b->joints[1].config.scaling.direction, -1);
  EXPECT_EQ(b->joints[1].config.scaling.zero_offset_counts, 5);
  EXPECT_EQ(b->master_options().heartbeat_timeout_us, 500000u);
  // max_target_step_rad from the velocity limit: 1.1 * 1 rad/s * 10 ms.
  EXPECT_DOUBLE_EQ(b->joints[0].config.max_target_step_rad, 0.011);
}

TEST(BusConfig, RepeatedKeysAreErrors) {
  expect_error(replaced(kBase, "{name: j1, node_id: 1,", "{name: j1, node_id: 1, node_id: 2,"), "8", "key 'node_id' given twice");
  expect_error(replaced(kBase, "interface: vcan0\n", "interface: vcan0\ninterface: can9\n"), "2", "key 'interface' given twice");
  expect_error(replaced(kBase, "  producer_ms: 100\n", "  producer_ms: 100\n  producer_ms: 5\n"), "6", "key 'producer_ms' given twice");
}

// 536,870,912 ms x 1000 wrapped to 0 us (supervision off) in 32 bits; 4,294,968 ms to 704 us.
TEST(BusConfig, HeartbeatTimesAreBounded) {
  expect_error(replaced(kBase, "consumer_timeout_ms: 500", "consumer_timeout_ms: 536870912"), "6", "consumer_timeout_ms must be 0..60000");
  expect_error(replaced(kBase, "consumer_timeout_ms: 500", "consumer_timeout_ms: 4294968"), "6", "consumer_timeout_ms must be 0..60000");
  expect_error(replaced(kBase, "producer_ms: 100", "producer_ms: 4294968"), "5", "producer_ms must be 0..60000");
  expect_error(replaced(kBase, "producer_ms: 100", "producer_ms: 0"), "5", "needs consumer_timeout_ms 0");
  expect_error(replaced(kBase, "consumer_timeout_ms: 500", "consumer_timeout_ms: 100"), "5", "must exceed producer_ms");
  std::string error;
  const auto off = parse_bus_config(replaced(replaced(kBase, "producer_ms: 100", "producer_ms: 0"), "consumer_timeout_ms: 500", "consumer_timeout_ms: 0"),
                                    "bus.yaml", &error);
  ASSERT_TRUE(off.has_value()) << error;
  EXPECT_EQ(off->master_options().heartbeat_timeout_us, 0u);
  const auto max = parse_bus_config(replaced(kBase, "consumer_timeout_ms: 500", "consumer_timeout_ms: 60000"), "bus.yaml", &error);
  ASSERT_TRUE(max.has_value()) << error;
  EXPECT_EQ(max->master_options().heartbeat_timeout_us, 60000000u);
}

TEST(BusConfig, TpdoTimeoutIsBounded) {
  expect_error(replaced(kBase, "tpdo_timeout_cycles: 3", "tpdo_timeout_cycles: 4294967295"), "3", "tpdo_timeout_cycles must be 1..1000");
  expect_error(replaced(kBase, "tpdo_timeout_cycles: 3", "tpdo_timeout_cycles: 0"), "3", "tpdo_timeout_cycles must be 1..1000");
  expect_error(replaced(kBase, "tpdo_timeout_cycles: 3", "tpdo_timeout_cycles: -1"), "3", "wrong type");
}

TEST(BusConfig, JointEntries) {
  expect_error(replaced(kBase, "node_id: 2,", "node_id: 1,"), "9", "node_id 1 used twice");
  expect_error(replaced(kBase, "node_id: 2,", "node_id: 128,"), "9", "node_id must be 1..127");
  expect_error(replaced(kBase, "node_id: 2,", "node_id: two,"), "9", "'node_id' has the wrong type");
  expect_error(replaced(kBase, "direction: -1", "direction: 2"), "9", "direction must be 1 or -1");
  expect_error(replaced(kBase, "zero_offset_counts: 5", "zero_offset_counts: 2147483648"), "9", "must fit int32");
  expect_error(replaced(kBase, "node_id: 2, counts_per_rad: 1000", "node_id: 2, counts_per_rad: 0"), "9", "counts_per_rad must be finite and > 0");
  expect_error(replaced(kBase, "min_rad: -1, max_rad: 1", "min_rad: 1, max_rad: -1"), "8", "min_rad must be below max_rad");
  expect_error(replaced(kBase, "min_rad: -1, max_rad: 1", "min_rad: .nan, max_rad: 1"), "8", "min_rad must be below max_rad");
  expect_error(replaced(kBase, "max_velocity_rad_s: 1}", "max_velocity_rad_s: .inf}"), "8", "max_target_step_rad must be finite");
  expect_error(replaced(kBase, "{name: j1,", "{name: j1, rpdo: 5,"), "8", "rpdo must be 1..4");
  expect_error(replaced(kBase, "{name: j1,", "{name: j1, speed: 5,"), "8", "unknown key 'speed'");
  expect_error(replaced(kBase, "{name: j1, ", "{"), "8", "missing 'name'");
}

TEST(BusConfig, FileLevelErrors) {
  expect_error(replaced(kBase, "cycle_period_us: 10000", "cycle_period_us: 100"), "1", "cycle_period_us must be 500..1000000");
  expect_error(replaced(kBase, "interface: vcan0", "interface: a_very_long_name0"), "1", "interface name must be 1..15 characters");
  expect_error(kBase + "pdo_mapping: {rpdo: [0x6040, 0x6071]}\n", "10", "cfik's CSP mapping needs 0x607a");
  expect_error("joints: [\n", "2", "");
  expect_error("- 1\n", "1", "the bus file must be a map");
  std::string error;
  EXPECT_FALSE(cfik::bus_config::load_bus_config("/nonexistent/bus.yaml", &error).has_value());
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}
