// cfik_drive_sim's command line (cfik::drive_sim::parse_command_line): each kind of bad
// argument is refused with a message naming it, and good ones mean what they say.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cfik_drive_sim/cli.hpp"

namespace {

namespace ds = cfik::drive_sim;

const std::string kBus = CFIK_SOURCE_DIR "/tools/scenarios/can/baxter_right.yaml";

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + " ";
  return s;
}

// Refused, with a message containing `needle`.
void expect_refused(const std::vector<std::string>& args, const std::string& needle) {
  ds::CliConfig c;
  std::string err;
  EXPECT_FALSE(ds::parse_command_line(args, &c, &err)) << joined(args);
  EXPECT_NE(err.find(needle), std::string::npos) << joined(args) << "-> '" << err << "'";
}

ds::CliConfig accepted(const std::vector<std::string>& args) {
  ds::CliConfig c;
  std::string err;
  EXPECT_TRUE(ds::parse_command_line(args, &c, &err)) << joined(args) << "-> " << err;
  return c;
}

TEST(DriveSimCli, NodeIdsAreDecimalUniqueAndInRange) {
  expect_refused({"--nodes", "nan"}, "--nodes");
  expect_refused({"--nodes", "1e10"}, "--nodes");
  expect_refused({"--nodes", "1.9"}, "--nodes");  // was node 1
  expect_refused({"--nodes", "0"}, "--nodes");
  expect_refused({"--nodes", "128"}, "--nodes");
  expect_refused({"--nodes", "-3"}, "--nodes");
  expect_refused({"--nodes", "010"}, "--nodes");                    // neither octal 8 nor ten
  expect_refused({"--nodes", "2147483647-2147483647"}, "--nodes");  // was signed overflow
  expect_refused({"--nodes", "1-100000000"}, "--nodes");            // was 1e8 ids allocated
  expect_refused({"--nodes", "7-1"}, "backwards");
  expect_refused({"--nodes", "1,1"}, "node 1 given twice");  // was two drives on one COB-ID
  expect_refused({"--nodes", "1-3,3"}, "node 3 given twice");
  expect_refused({"--nodes", "1,,2"}, "--nodes");
  expect_refused({"--nodes", "1,2,"}, "--nodes");
  expect_refused({"--nodes", ""}, "--nodes");
  const ds::CliConfig c = accepted({"--nodes", "1-3,5,127"});
  ASSERT_EQ(c.nodes.size(), 5u);
  EXPECT_EQ(c.nodes[3].node, 5);
  EXPECT_EQ(c.nodes[4].node, 127);
  EXPECT_EQ(accepted({"--nodes", "1-127"}).nodes.size(), 127u);
}

TEST(DriveSimCli, InitialCountsAreInt32Integers) {
  expect_refused({"--nodes", "1", "--initial-counts", "1e10"}, "--initial-counts");  // was an out-of-range cast
  expect_refused({"--nodes", "1", "--initial-counts", "nan"}, "--initial-counts");
  expect_refused({"--nodes", "1", "--initial-counts", "2147483648"}, "--initial-counts");
  expect_refused({"--nodes", "1", "--initial-counts", "-2147483649"}, "--initial-counts");
  expect_refused({"--nodes", "1", "--initial-counts", "1.5"}, "--initial-counts");
  expect_refused({"--nodes", "1,2", "--initial-counts", "5"}, "one value per node");
  const ds::CliConfig c = accepted({"--nodes", "1,2", "--initial-counts", "-2147483648,2147483647"});
  EXPECT_EQ(c.nodes[0].initial_counts, INT32_MIN);
  EXPECT_EQ(c.nodes[1].initial_counts, INT32_MAX);
}

TEST(DriveSimCli, InitialRadiansAreFiniteAndConvertible) {
  // Was: a drive started at 0 counts (outside the joint's limits) for the nan.
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,nan,0,0,0,0"}, "--initial-rad value 3");
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,inf,0,0,0,0"}, "--initial-rad value 3");
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,1e300,0,0,0,0"}, "--initial-rad value 3");
  expect_refused({"--bus-config", kBus, "--initial-rad", "1e6,0,0,0,0,0,0"}, "int32");  // 4e10 counts
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,0"}, "needs 7 values");
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,0,0,0,0,0,"}, "needs 7 values");
  expect_refused({"--nodes", "1", "--initial-rad", "0"}, "--initial-rad needs --bus-config");
  expect_refused({"--bus-config", kBus, "--initial-rad", "0,0,0,0,0,0,0", "--initial-counts", "1,2,3,4,5,6,7"},
                 "not both");
  const ds::CliConfig c = accepted({"--bus-config", kBus, "--initial-rad", "-0.3,-0.9,1.1,1.8,-0.6,1.1,0.5"});
  ASSERT_EQ(c.nodes.size(), 7u);
  EXPECT_EQ(c.nodes[0].initial_counts, -12516);          // round(-0.3 * 41721.5)
  EXPECT_EQ(c.nodes[1].initial_counts, 100000 + 37549);  // direction -1, offset 100000
  EXPECT_EQ(c.iface, "vcan0");
}

TEST(DriveSimCli, HeartbeatPeriodAndLagAreBounded) {
  expect_refused({"--nodes", "1", "--heartbeat-ms", "1e12"}, "--heartbeat-ms");  // was an out-of-range cast
  expect_refused({"--nodes", "1", "--heartbeat-ms", "inf"}, "--heartbeat-ms");
  expect_refused({"--nodes", "1", "--heartbeat-ms", "60001"}, "--heartbeat-ms");
  expect_refused({"--nodes", "1", "--heartbeat-ms", "-1"}, "--heartbeat-ms");
  expect_refused({"--nodes", "1", "--heartbeat-ms", "0.5"}, "--heartbeat-ms");
  expect_refused({"--nodes", "1", "--interpolation-period-us", "1e20"}, "--interpolation-period-us");
  expect_refused({"--nodes", "1", "--interpolation-period-us", "499"}, "--interpolation-period-us");
  expect_refused({"--nodes", "1", "--interpolation-period-us", "1000001"}, "--interpolation-period-us");
  expect_refused({"--nodes", "1", "--interpolation-period-us", "0"}, "--interpolation-period-us");
  expect_refused({"--nodes", "1", "--lag-ms", "-5"}, "--lag-ms");  // was ignored
  expect_refused({"--nodes", "1", "--lag-ms", "nan"}, "--lag-ms");
  expect_refused({"--nodes", "1", "--lag-ms", "inf"}, "--lag-ms");  // was a drive that never moves
  expect_refused({"--nodes", "1", "--lag-ms", "10001"}, "--lag-ms");
  expect_refused({"--nodes", "1", "--lag-ms", "20ms"}, "--lag-ms");
  const ds::CliConfig c = accepted({"--nodes", "1", "--heartbeat-ms", "60000", "--interpolation-period-us", "1000000",
                                    "--lag-ms", "0"});
  EXPECT_EQ(c.options.heartbeat_period_us, 60000000u);
  EXPECT_EQ(c.options.nominal_sync_period_us, 1000000u);
  EXPECT_TRUE(c.options.fixed_interpolation_period);
  EXPECT_EQ(c.nodes[0].lag_s, 0.0);
  const ds::CliConfig d = accepted({"--nodes", "1", "--heartbeat-ms", "0", "--interpolation-period-us", "500",
                                    "--lag-ms", "10000"});
  EXPECT_EQ(d.options.heartbeat_period_us, 0u);
  EXPECT_EQ(d.options.nominal_sync_period_us, 500u);
  EXPECT_DOUBLE_EQ(d.nodes[0].lag_s, 10.0);
  // Without the options: the bus file's values.
  const ds::CliConfig e = accepted({"--bus-config", kBus});
  EXPECT_EQ(e.options.heartbeat_period_us, 100000u);
  EXPECT_EQ(e.options.nominal_sync_period_us, 20000u);
  EXPECT_FALSE(e.options.fixed_interpolation_period);
  EXPECT_DOUBLE_EQ(e.nodes[0].lag_s, 0.02);
}

TEST(DriveSimCli, OtherArguments) {
  expect_refused({"--nodes", "1", "--duration-s", "nan"}, "--duration-s");
  expect_refused({"--nodes", "1", "--duration-s", "-1"}, "--duration-s");
  expect_refused({"--nodes", "1", "--idle-exit-s", "inf"}, "--idle-exit-s");
  expect_refused({"--nodes", "1", "--seed", "-1"}, "--seed");
  expect_refused({"--nodes", "1", "--seed", "18446744073709551616"}, "--seed");
  expect_refused({"--nodes", "1", "--iface", ""}, "--iface");
  expect_refused({"--nodes", "1", "--iface", "averyveryverylongname0"}, "--iface");
  expect_refused({"--nodes", "1", "--nodes", "2"}, "--nodes given twice");
  expect_refused({"--nodes", "1", "--bus-config", kBus}, "not both");
  expect_refused({"--nodes", "1", "--bogus", "1"}, "unknown argument '--bogus'");
  expect_refused({"--nodes"}, "--nodes needs a value");
  expect_refused({}, "give --bus-config or --nodes");
  expect_refused({"--bus-config", "/nonexistent/bus.yaml"}, "/nonexistent/bus.yaml");
  const ds::CliConfig c = accepted({"--nodes", "4", "--seed", "18446744073709551615", "--iface", "can1",
                                    "--duration-s", "1.5", "--idle-exit-s", "0"});
  EXPECT_EQ(c.options.seed, UINT64_MAX);
  EXPECT_EQ(c.iface, "can1");
  EXPECT_DOUBLE_EQ(c.duration_s, 1.5);
}

TEST(DriveSimCli, FaultsAreCheckedAgainstTheNodeList) {
  expect_refused({"--nodes", "1-3", "--fault", "3:silent@0"}, "SYNC number 0");  // was never fired
  expect_refused({"--nodes", "1-3", "--fault", "3:silent@-1"}, "bad SYNC number '-1'");
  expect_refused({"--nodes", "1-8", "--fault", "010:silent@5"}, "bad node id '010'");
  expect_refused({"--nodes", "1-3", "--fault", "3:drive_fault:0x12345@5"}, "0x12345");
  expect_refused({"--nodes", "1-3", "--fault", "9:silent@5"}, "node 9 is not on the bus");
  // The fault may come before the node list on the command line.
  expect_refused({"--fault", "9:silent@5", "--bus-config", kBus}, "node 9 is not on the bus");
  expect_refused({"--nodes", "1-3", "--fault", "3:garbage:4000000000@5"}, "garbage count");
  const ds::CliConfig c = accepted({"--fault", "0:garbage:1000@1", "--nodes", "1-3", "--fault", "3:silent@7"});
  ASSERT_EQ(c.faults.size(), 2u);
  EXPECT_EQ(c.faults[0].arg, 1000u);
  EXPECT_EQ(c.faults[1].node, 3);
  EXPECT_EQ(c.faults[1].at_sync, 7u);
}

TEST(DriveSimCli, ScheduleFileErrorsNameTheLine) {
  const std::string path = testing::TempDir() + "drive_sim_schedule.txt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("# a schedule\n10 2 silent on\n20 2 silent off\n30 9 silent on\n", f);
  std::fclose(f);
  expect_refused({"--nodes", "1-3", "--schedule", path}, path + ":4: node 9 is not on the bus");
  const ds::CliConfig c = accepted({"--nodes", "1-9", "--schedule", path});
  EXPECT_EQ(c.faults.size(), 3u);
  expect_refused({"--nodes", "1-9", "--schedule", "/nonexistent/s.txt"}, "/nonexistent/s.txt: cannot open");
}

}  // namespace
