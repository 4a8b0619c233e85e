// Scenario files: the paper's three load; malformed files fail with file, line and field.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "cfik_cell/scenario.hpp"

namespace {

const std::string kDir = std::string(CFIK_SOURCE_DIR) + "/tools/scenarios/";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const char* kMinimal = R"(name: t
rate_hz: 100
duration_s: 1
arms:
  - name: a
    model: iiwa7
    mode: cfik
    avoidance_set: compact
    clearance_set: dense
    start_q: [0, 0.3, 0, -1.2, 0, 0.9, 0]
    path:
      - {t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_error(const std::string& text, const std::string& line, const std::string& field, const std::string& what) {
  const std::string path = write_temp("bad.yaml", text);
  std::string error;
  EXPECT_FALSE(cfik::cell::load_scenario(path, error).has_value());
  EXPECT_NE(error.find(path + ":" + line + ":"), std::string::npos) << error;
  EXPECT_NE(error.find(field), std::string::npos) << error;
  EXPECT_NE(error.find(what), std::string::npos) << error;
}

}  // namespace

TEST(ScenarioLoader, PaperScenariosLoad) {
  for (const char* name : {"paper_a_human", "paper_b_dual_arm", "paper_c_three_arms"}) {
    std::string error;
    const auto s = cfik::cell::load_scenario(kDir + name + ".yaml", error);
    ASSERT_TRUE(s.has_value()) << error;
    EXPECT_EQ(s->name, name);
    EXPECT_FALSE(s->arms.empty());
  }
}

TEST(ScenarioLoader, MinimalLoads) {
  std::string error;
  const auto s = cfik::cell::load_scenario(write_temp("ok.yaml", kMinimal), error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->arms[0].path.size(), 1u);
}

TEST(ScenarioLoader, MissingField) { expect_error(replaced(kMinimal, "rate_hz: 100\n", ""), "1", "rate_hz", "missing"); }
TEST(ScenarioLoader, UnknownModel) { expect_error(replaced(kMinimal, "model: iiwa7", "model: ur5"), "6", "arms[0].model", "unknown arm model"); }
TEST(ScenarioLoader, UnknownSet) { expect_error(replaced(kMinimal, "avoidance_set: compact", "avoidance_set: huge"), "8", "avoidance_set", "no avoidance set"); }
TEST(ScenarioLoader, WrongLength) { expect_error(replaced(kMinimal, "start_q: [0, 0.3, 0, -1.2, 0, 0.9, 0]", "start_q: [0, 0.3]"), "10", "start_q", "expected 7 entries"); }
TEST(ScenarioLoader, NotANumber) { expect_error(replaced(kMinimal, "duration_s: 1", "duration_s: soon"), "3", "duration_s", "expected a number"); }
TEST(ScenarioLoader, OutsideLimits) { expect_error(replaced(kMinimal, "start_q: [0, 0.3,", "start_q: [0, 3.0,"), "10", "start_q[1]", "outside the joint limits"); }
TEST(ScenarioLoader, BadMode) { expect_error(replaced(kMinimal, "mode: cfik", "mode: fast"), "7", "arms[0].mode", "expected 'cfik' or 'plain'"); }
TEST(ScenarioLoader, TimesMustIncrease) {
  expect_error(replaced(kMinimal, "      - {t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}\n",
                        "      - {t: 1, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}\n      - {t: 1, xyz: [0.5, 0, 0.5]}\n"),
               "13", "path[1].t", "must increase");
}
TEST(ScenarioLoader, ReservedArmName) {
  expect_error(replaced(kMinimal, "  - name: a\n", "  - name: static\n"), "5", "arms[0].name", "reserved for a report file");
}
TEST(ScenarioLoader, SweepRanges) {
  std::string error;
  const auto dflt = cfik::cell::load_scenario(write_temp("ok.yaml", kMinimal), error);
  ASSERT_TRUE(dflt.has_value()) << error;
  EXPECT_EQ(dflt->sweep.dx_m.lo, -0.3);  // the documented defaults
  EXPECT_EQ(dflt->sweep.speed.hi, 1.6);
  const auto s = cfik::cell::load_scenario(
      write_temp("sweep.yaml", std::string(kMinimal) + "sweep: {dx_m: [-0.1, 0.2], speed: [0.5, 2], arm_shift_s: [0, 0]}\n"), error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->sweep.dx_m.lo, -0.1);
  EXPECT_EQ(s->sweep.dx_m.hi, 0.2);
  EXPECT_EQ(s->sweep.speed.lo, 0.5);
  EXPECT_EQ(s->sweep.arm_shift_s.hi, 0.0);
  EXPECT_EQ(s->sweep.dy_m.hi, 0.3);  // not given: default
}
TEST(ScenarioLoader, SweepErrors) {
  const std::string base(kMinimal);
  expect_error(base + "sweep: {dx_m: [0.2, -0.1]}\n", "13", "sweep.dx_m", "lo <= hi");
  expect_error(base + "sweep: {dx_m: [0.2]}\n", "13", "sweep.dx_m", "expected 2 entries");
  expect_error(base + "sweep: {speed: [0, 1]}\n", "13", "sweep.speed[0]", "must be in [0.1, 10]");
  expect_error(base + "sweep: {scale: [-1, 1]}\n", "13", "sweep.scale[0]", "must be in [0.3, 2]");
  expect_error(base + "sweep: {dz_m: [0, 1]}\n", "13", "sweep.dz_m", "unknown field");
  expect_error(base + "sweep: {dy_m: [a, 1]}\n", "13", "sweep.dy_m[0]", "expected a number");
  expect_error(base + "sweep: [1, 2]\n", "13", "sweep", "expected a mapping");
}
TEST(ScenarioLoader, WarmStart) {
  std::string error;
  const auto cold = cfik::cell::load_scenario(write_temp("cold.yaml", kMinimal), error);
  ASSERT_TRUE(cold.has_value()) << error;
  EXPECT_EQ(cold->track_warm_start, -1) << "absent: the solver's default";
  EXPECT_LT(cold->track_warm_beta, 0.0);
  const char* names[] = {"off", "always", "after_miss"};
  for (int i = 0; i < 3; ++i) {
    const std::string text = replaced(kMinimal, "duration_s: 1\n",
                                      std::string("duration_s: 1\nsolver: {track_warm_start: ") + names[i] +
                                          ", track_warm_beta: 0.75}\n");
    const auto s = cfik::cell::load_scenario(write_temp("warm.yaml", text), error);
    ASSERT_TRUE(s.has_value()) << error;
    EXPECT_EQ(s->track_warm_start, i) << names[i];
    EXPECT_EQ(s->track_warm_beta, 0.75);
  }
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nsolver: {track_warm_start: sometimes}\n"), "4",
               "solver.track_warm_start", "must be off, always or after_miss");
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nsolver: {track_warm_beta: 1.5}\n"), "4",
               "solver.track_warm_beta", "must be in (0, 1]");
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nsolver: {track_warm_beta: 0}\n"), "4",
               "solver.track_warm_beta", "must be in (0, 1]");
}
TEST(ScenarioLoader, BadYaml) {
  const std::string path = write_temp("bad.yaml", std::string(kMinimal) + "  - [unclosed\n");
  std::string error;
  EXPECT_FALSE(cfik::cell::load_scenario(path, error).has_value());
  // The line and the "yaml" field, then a message of its own (not empty).
  const std::string head = path + ":14: yaml: ";
  ASSERT_EQ(error.rfind(head, 0), 0u) << error;
  EXPECT_GT(error.size(), head.size() + 3) << error;
}

// A misspelt or repeated field is an error, not a value silently ignored or overwritten.
TEST(ScenarioLoader, UnknownAndRepeatedFields) {
  expect_error(replaced(kMinimal, "    mode: cfik\n", "    mode: cfik\n    lag: 0.1\n"), "8", "arms[0].lag", "unknown field");
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nduration_s: -5\n"), "4", "duration_s", "given twice");
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\npathh: []\n"), "4", "pathh", "unknown field");
  expect_error(replaced(kMinimal, "{t: 0, q:", "{t: 0, w: 1, q:"), "12", "arms[0].path[0].w", "unknown field");
  expect_error(replaced(kMinimal, "{t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}", "{t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0], xyz: [0, 0, 1]}"),
               "12", "arms[0].path[0]", "not both");
  expect_error(replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nsolver: {tau: 2}\n"), "4", "solver.tau", "unknown field");
}

// Overrides the solver would refuse on every call (invalid_input: the arm only holds) are
// refused here; integers are checked before they are cast.
TEST(ScenarioLoader, SolverOverridesOutOfRange) {
  const auto with = [](const std::string& solver) { return replaced(kMinimal, "duration_s: 1\n", "duration_s: 1\nsolver: {" + solver + "}\n"); };
  expect_error(with("margin_m: -1"), "4", "solver.margin_m", "must be in [0, 1]");
  expect_error(with("gamma: -3"), "4", "solver.gamma", "must be > 0");
  expect_error(with("gamma: 0"), "4", "solver.gamma", "must be > 0");
  expect_error(with("track_iterations: 0"), "4", "solver.track_iterations", "whole number in [1, 1000]");
  expect_error(with("track_iterations: 1.0e+30"), "4", "solver.track_iterations", "whole number in [1, 1000]");
  expect_error(with("track_iterations: 2.5"), "4", "solver.track_iterations", "whole number");
  expect_error(with("track_fallback_iterations: -7"), "4", "solver.track_fallback_iterations", "whole number in [0, 1000]");
  std::string error;
  const auto ok = cfik::cell::load_scenario(write_temp("ok.yaml", with("track_iterations: 3, track_fallback_iterations: 0")), error);
  ASSERT_TRUE(ok.has_value()) << error;
  EXPECT_EQ(ok->track_iterations, 3);
  EXPECT_EQ(ok->track_fallback_iterations, 0);
}

TEST(ScenarioLoader, ArmAndSectionValues) {
  expect_error(replaced(kMinimal, "    mode: cfik\n", "    mode: cfik\n    lag_s: 1.0e+300\n"), "8", "arms[0].lag_s", "must be in [0, 10]");
  expect_error(replaced(kMinimal, "    mode: cfik\n", "    mode: cfik\n    max_ee_error_m: -1\n"), "8", "arms[0].max_ee_error_m",
               "must be > 0");
  expect_error(replaced(kMinimal, "{t: 0, q: [0, 0.3,", "{t: 0, q: [0, 3.0,"), "12", "arms[0].path[0].q[1]", "outside the joint limits");
  expect_error(std::string(kMinimal) + "humans: 5\n", "13", "humans", "expected a list");
  expect_error(std::string(kMinimal) + "humans: {name: p}\n", "13", "humans", "expected a list");
  expect_error(std::string(kMinimal) + "static: 5\n", "13", "static", "expected a mapping");
  expect_error(std::string(kMinimal) + "static: {boxes: {name: b}}\n", "13", "static.boxes", "expected a list");
  expect_error(std::string(kMinimal) + "static:\n  bodies:\n    - {name: b, model: baxter_body, set: all, ignore_arm_links_upto: 1.0e+30}\n", "15",
               "static.bodies[0].ignore_arm_links_upto", "whole number");
}
// Values the cell cannot mean: each one used to be accepted (a review ran them): 1e300 s exited
// at once with one row and "0 collisions"; a base at 1e300 m or a floor at 1e308 m gave NaN
// clearances that read as safe; a person at 1e17 m moved by cancellation; sweep ranges of
// +-1e308 drew infinity; a tau the solver refuses made every call invalid_input.
TEST(ScenarioLoader, ValuesBeyondTheCellsBounds) {
  const std::string base(kMinimal);
  const auto top = [&](const std::string& field) { return replaced(base, "duration_s: 1\n", "duration_s: 1\n" + field + "\n"); };
  expect_error(replaced(base, "duration_s: 1", "duration_s: 1.0e+300"), "3", "duration_s", "at most 86400 s");
  expect_error(replaced(base, "duration_s: 1", "duration_s: 3600.01"), "3", "duration_s", "360001 cycles");
  expect_error(top("solver: {tau_s: 1.0e+300}"), "4", "solver.tau_s", "at most 10000 s");
  expect_error(top("solver: {gamma: 1.0e+300}"), "4", "solver.gamma", "at most 1000");
  expect_error(replaced(base, "    mode: cfik\n", "    mode: cfik\n    base: {xyz: [1.0e+300, 0, 0]}\n"), "8", "arms[0].base.xyz[0]",
               "must be in [-1000, 1000] m");
  expect_error(replaced(base, "    mode: cfik\n", "    mode: cfik\n    base: {rpy: [0, 0, 1.0e+9]}\n"), "8", "arms[0].base.rpy[2]",
               "must be in [-1000, 1000] rad");
  expect_error(replaced(base, "{t: 0, q:", "{t: 1.0e+12, q:"), "12", "arms[0].path[0].t", "must be in [-86400, 86400] s");
  const std::string person = "humans:\n  - name: p\n    path:\n      - {t: 0, x: X, y: 0, theta: 0}\n";
  expect_error(base + replaced(person, "X", "1.0e+17"), "16", "humans[0].path[0].x", "must be in [-1000, 1000] m");
  expect_error(base + replaced(person, "X", "2") + "    floor_z: 1.0e+308\n", "17", "humans[0].floor_z", "must be in [-1000, 1000] m");
  expect_error(base + "sweep: {dx_m: [-1.0e+308, 1.0e+308]}\n", "13", "sweep.dx_m[0]", "must be in [-1000, 1000] m");
  expect_error(base + "sweep: {speed: [1.0e-300, 1.0e-300]}\n", "13", "sweep.speed[0]", "must be in [0.1, 10]");
  expect_error(base + "sweep: {shift_s: [0, 1.0e+9]}\n", "13", "sweep.shift_s[1]", "must be in [-86400, 86400] s");
  expect_error(base + "sweep: {scale: [0.3, 1]}\n", "13", "sweep.scale", "must be in (0.3, 2)");  // the ends are open
  expect_error(base + "static:\n  boxes:\n    - {name: b, pose: {xyz: [1, 0, 0]}, half_extents: [0.1, 1.0e+6, 0.1]}\n", "15",
               "static.boxes[0].half_extents[1]", "at most 100 m");
  expect_error(base + "static:\n  cylinders:\n    - {name: c, pose: {xyz: [1, 0, 0]}, radius: 0.1, half_length: 0}\n", "15",
               "static.cylinders[0].half_length", "must be > 0");
  // The edges are accepted: one hour at 100 Hz (360001 samples, t = 0 to 3600 s) and
  // coordinates at 1000 m.
  std::string error;
  const auto edge = cfik::cell::load_scenario(
      write_temp("edge.yaml", replaced(replaced(base, "duration_s: 1", "duration_s: 3600"), "    mode: cfik\n",
                                       "    mode: cfik\n    base: {xyz: [1000, -1000, 0]}\n")),
      error);
  ASSERT_TRUE(edge.has_value()) << error;
  EXPECT_EQ(cfik::cell::cell_cycles(edge->duration_s, edge->rate_hz), 360001.0);
}

// A directory is not a scenario (it used to abort both programs with an uncaught ios_failure).
TEST(ScenarioLoader, DirectoryIsAnError) {
  std::string error;
  EXPECT_FALSE(cfik::cell::load_scenario(::testing::TempDir(), error).has_value());
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
}

TEST(ScenarioLoader, IgnoreArmsNamesArmsOfTheScenario) {
  const std::string body = "static:\n  bodies:\n    - {name: b, model: baxter_body, set: all, ignore_arm_links_upto: 2, ignore_arms: LIST}\n";
  const std::string base(kMinimal);
  expect_error(base + replaced(body, "LIST", "[x]"), "15", "static.bodies[0].ignore_arms[0]", "no arm named 'x'");
  expect_error(base + replaced(body, "LIST", "[a, a]"), "15", "static.bodies[0].ignore_arms[1]", "given twice");
  expect_error(base + replaced(body, "LIST", "[]"), "15", "static.bodies[0].ignore_arms", "non-empty list");
  expect_error(base + replaced(replaced(body, "ignore_arm_links_upto: 2, ", ""), "LIST", "[a]"), "15", "static.bodies[0].ignore_arms",
               "needs ignore_arm_links_upto");
  std::string error;
  const auto s = cfik::cell::load_scenario(write_temp("ignore.yaml", base + replaced(body, "LIST", "[a]")), error);
  ASSERT_TRUE(s.has_value()) << error;
  ASSERT_EQ(s->bodies.size(), 1u);
  EXPECT_EQ(s->bodies[0].ignore_arms, std::vector<std::string>{"a"});
}

TEST(ScenarioLoader, MissingFile) {
  std::string error;
  EXPECT_FALSE(cfik::cell::load_scenario("/nonexistent/x.yaml", error).has_value());
  EXPECT_NE(error.find("cannot read"), std::string::npos) << error;
}

// Names become file names, CSV columns, JSON strings and "<arm>-<name>" pair names: a quote,
// comma, slash or dash would break one of those, and a repeated name gives two equal columns.
TEST(ScenarioLoader, NamesAreIdentifiersAndUnique) {
  const std::string base(kMinimal);
  expect_error(replaced(base, "name: t\n", "name: \"paper \\\"a\\\"\"\n"), "1", "name", "only letters, digits and '_'");
  expect_error(replaced(base, "  - name: a\n", "  - name: a/b\n"), "5", "arms[0].name", "only letters, digits and '_'");
  expect_error(replaced(base, "  - name: a\n", "  - name: \"a,b\"\n"), "5", "arms[0].name", "only letters, digits and '_'");
  expect_error(replaced(base, "  - name: a\n", "  - name: a-b\n"), "5", "arms[0].name", "only letters, digits and '_'");
  expect_error(replaced(base, "  - name: a\n", "  - name: \"\"\n"), "5", "arms[0].name", "1 to 64 characters");
  const std::string box = "  - {name: t1, pose: {xyz: [1, 0, 0]}, half_extents: [0.1, 0.1, 0.1]}\n";
  expect_error(base + "static:\n  boxes:\n" + box + box, "16", "static.boxes[1].name", "duplicate name 't1'");
  expect_error(base + "static:\n  cylinders:\n    - {name: a, pose: {xyz: [1, 0, 0]}, radius: 0.1, half_length: 0.1}\n", "15",
               "static.cylinders[0].name", "duplicate name 'a'");
  std::string error;
  const auto ok = cfik::cell::load_scenario(write_temp("ok.yaml", base + "static:\n  boxes:\n" + box), error);
  EXPECT_TRUE(ok.has_value()) << error;
}
