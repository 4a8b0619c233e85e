// The report's numbers and strings: a missing statistic is null / "n/a" (never a sentinel that
// reads as a measurement), every string is valid JSON, each arm's refused obstacles are noted.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <fstream>
#include <string>

#include "cfik_cell/cell.hpp"
#include "cfik_cell/report.hpp"
#include "cfik_cell/scenario.hpp"

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

cfik::cell::Scenario load(const std::string& text) {
  std::string error;
  auto s = cfik::cell::load_scenario(write_temp("report_test.yaml", text), error);
  EXPECT_TRUE(s.has_value()) << error;
  return s.value_or(cfik::cell::Scenario{});
}

std::string arm(const std::string& name, const std::string& mode, double base_y_m) {
  return "  - name: " + name + "\n    model: iiwa7\n    mode: " + mode +
         "\n    avoidance_set: compact\n    clearance_set: dense\n    base: {xyz: [0, " + std::to_string(base_y_m) +
         ", 0]}\n    start_q: [0, 0.3, 0, -1.2, 0, 0.9, 0]\n    path:\n      - {t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}\n";
}

const std::string kHead = "name: t\nrate_hz: 50\nduration_s: 0.2\narms:\n";

}  // namespace

// One plain-IK arm, nothing else: no pair to measure a clearance of, no CFIK arm to time.
TEST(Report, MissingStatisticsAreNullNotSentinels) {
  const cfik::cell::Scenario sc = load(kHead + arm("a", "plain", 0.0));
  for (const bool avoidance : {true, false}) {
    const cfik::cell::RunResult r = cfik::cell::run_cell(sc, avoidance);
    ASSERT_TRUE(r.pairs.empty());
    EXPECT_FALSE(std::isfinite(r.min_clearance_m)) << r.min_clearance_m;
    EXPECT_TRUE(std::isnan(r.step_us_median)) << "the CFIK-off run timed arms the CFIK-on run does not: " << r.step_us_median;
    EXPECT_TRUE(std::isnan(r.step_us_max)) << r.step_us_max;
    const YAML::Node j = YAML::Load(cfik::cell::summary_json(r, &r));
    EXPECT_TRUE(j["min_clearance_m"].IsNull());
    EXPECT_TRUE(j["step_us_median"].IsNull());
    EXPECT_TRUE(j["no_avoidance"]["step_us_max"].IsNull());
    const std::string md = cfik::cell::summary_markdown(r, nullptr);
    EXPECT_NE(md.find("| minimum clearance (m) | n/a |"), std::string::npos) << md;
    EXPECT_NE(md.find("| step time median (us) | n/a |"), std::string::npos) << md;
  }
}

TEST(Report, StringsAreValidJson) {
  cfik::cell::RunResult r;
  r.scenario = "quote \" backslash \\ newline \n tab \t";
  r.arm_names = {"a\"b"};
  r.notes = {"note with \"quotes\"\nand a line break", std::string("nul\x01")};
  r.pairs.push_back({"p\\q"});
  const YAML::Node j = YAML::Load(cfik::cell::summary_json(r, nullptr));
  EXPECT_EQ(j["scenario"].as<std::string>(), r.scenario);
  EXPECT_EQ(j["arms"][0].as<std::string>(), r.arm_names[0]);
  EXPECT_EQ(j["notes"][0].as<std::string>(), r.notes[0]);
  EXPECT_EQ(j["notes"][1].as<std::string>(), r.notes[1]);
  EXPECT_EQ(j["pairs"][0]["pair"].as<std::string>(), "p\\q");
  EXPECT_EQ(cfik::cell::json_string("\x1f"), "\"\\u001f\"");
}

TEST(Report, UnwritableFolderIsAnError) {
  std::string error;
  EXPECT_FALSE(cfik::cell::write_summary(cfik::cell::RunResult{}, nullptr, "/nonexistent/cfik/report", error));
  EXPECT_NE(error.find("/nonexistent/cfik/report/summary.json"), std::string::npos) << error;
}

// A box 20 km away is outside every arm's scene bounds: each CFIK arm's scene refuses it, and
// each arm is named in a note of its own. The loader refuses such a file (coordinates beyond
// 1 km), so the box is moved after loading: run_cell must still note it.
TEST(Report, EveryArmWhoseSceneRefusesObstaclesIsNoted) {
  cfik::cell::Scenario sc = load(kHead + arm("a", "cfik", -0.5) + arm("b", "cfik", 0.5) +
                                 "static:\n  boxes:\n    - {name: far, pose: {xyz: [2, 0, 0]}, half_extents: [0.1, 0.1, 0.1]}\n");
  ASSERT_EQ(sc.boxes.size(), 1u);
  sc.boxes[0].pose.xyz.x() = 20000.0;
  const cfik::cell::RunResult r = cfik::cell::run_cell(sc, true);
  int a = 0, b = 0;
  for (const auto& n : r.notes) {
    a += n.find("arm a refused") != std::string::npos;
    b += n.find("arm b refused") != std::string::npos;
  }
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 1);
}

// A body's ignore_arm_links_upto applies to the arms in ignore_arms only (before 2026-12-24 to
// every arm: scenario C's iiwa, on its own base, was not compared with Baxter on links 0-2).
// Both arms stand inside Baxter's torso; "a" is told to ignore every link, "c" is not.
TEST(Report, IgnoredLinksApplyOnlyToTheListedArms) {
  const std::string body = "static:\n  bodies:\n    - {name: b, model: baxter_body, set: all, ignore_arm_links_upto: 64, ignore_arms: [a]}\n";
  const cfik::cell::Scenario s = load(kHead + arm("a", "plain", 0.0) + arm("c", "plain", 0.0) + body);
  const cfik::cell::RunResult r = cfik::cell::run_cell(s, false);
  const cfik::cell::BodyPair* ab = nullptr;
  const cfik::cell::BodyPair* cb = nullptr;
  for (const auto& p : r.pairs) {
    if (p.name == "a-b") ab = &p;
    if (p.name == "c-b") cb = &p;
  }
  ASSERT_NE(ab, nullptr);
  ASSERT_NE(cb, nullptr);
  EXPECT_EQ(ab->collision_events, 0);
  EXPECT_TRUE(std::isinf(ab->min_clearance_m)) << "every link of a is ignored: no sphere compared";
  EXPECT_GT(cb->collision_events, 0) << "c stands inside the torso and is compared";
  EXPECT_LT(cb->min_clearance_m, 0.0);
  const std::string md = cfik::cell::summary_markdown(r, nullptr);
  EXPECT_NE(md.find("not compared: a links <= 64 against b"), std::string::npos) << md;
  EXPECT_EQ(md.find("c links"), std::string::npos) << md;
}

// A clearance that is not a number is a collision, with a note, never "n/a" (which reads as no
// sphere compared). The loader refuses such a scenario, so the box is spoiled after loading;
// every gap to it is then NaN.
TEST(Report, ANanClearanceCountsAsACollision) {
  cfik::cell::Scenario sc = load(kHead + arm("a", "plain", 0.0) +
                                 "static:\n  boxes:\n    - {name: bad, pose: {xyz: [2, 0, 0]}, half_extents: [0.1, 0.1, 0.1]}\n");
  ASSERT_EQ(sc.boxes.size(), 1u);
  sc.boxes[0].pose.xyz.x() = std::numeric_limits<double>::quiet_NaN();
  const cfik::cell::RunResult r = cfik::cell::run_cell(sc, false);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].name, "a-bad");
  EXPECT_EQ(r.pairs[0].collision_events, 1);  // one entry: it stays "in collision"
  EXPECT_EQ(r.pairs[0].collision_cycles, static_cast<int>(r.times.size()));
  EXPECT_GE(r.collisions, 1);
  int noted = 0;
  for (const auto& n : r.notes) noted += n.find("clearance of a-bad is not a number") != std::string::npos;
  EXPECT_EQ(noted, 1);
}
