// The cell's track probe (arm_registry.hpp, TrackReplay): it is called once per cycle of every
// CFIK arm and never for a plain-IK arm; its re-run gives the status and iterations the control
// loop's own call reported in the trace, and says so (reproduced); and probing leaves the run
// itself bit-identical (the loop's commands do not change).
#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "cfik_cell/cell.hpp"
#include "cfik_cell/scenario.hpp"
#include "cfik/solver/params.hpp"

namespace {

struct Probed {
  std::string status;
  int iterations = 0;
  bool reproduced = false;
};

cfik::cell::Scenario three_arms() {
  std::string error;
  auto s = cfik::cell::load_scenario(std::string(CFIK_SOURCE_DIR) + "/tools/scenarios/paper_c_three_arms.yaml", error);
  EXPECT_TRUE(s.has_value()) << error;
  cfik::cell::Scenario sc = s.value_or(cfik::cell::Scenario{});
  // Long enough for the arms to meet (calls that spend the whole budget), short for ASan.
  sc.rate_hz = 25;
  sc.duration_s = 12;
  return sc;
}

}  // namespace

TEST(TrackReplay, ReRunsEveryCfikCallExactlyAndLeavesTheRunUnchanged) {
  const cfik::cell::Scenario sc = three_arms();
  ASSERT_EQ(sc.arms.size(), 3u);
  std::map<std::string, std::vector<Probed>> probed;
  const auto probe = [&](const std::string& arm, cfik::cell::TrackReplay& replay) {
    replay.run();
    probed[arm].push_back({replay.status(), replay.iterations(), replay.reproduced()});
  };
  const cfik::cell::RunResult with = cfik::cell::run_cell(sc, true, {}, {}, {}, probe);
  const cfik::cell::RunResult without = cfik::cell::run_cell(sc, true);

  ASSERT_LE(sc.track_iterations, 0) << "the scenario keeps the default budget";
  const cfik::SolverParams<double> defaults;
  const int budget = defaults.track_iterations + defaults.track_fallback_iterations;  // both passes
  int full_budget = 0;
  for (std::size_t a = 0; a < sc.arms.size(); ++a) {
    const std::string& name = sc.arms[a].name;
    const auto& trace = with.arm_traces[a];
    ASSERT_EQ(trace.size(), without.arm_traces[a].size());
    for (std::size_t c = 0; c < trace.size(); ++c) {
      ASSERT_EQ(trace[c].q_cmd, without.arm_traces[a][c].q_cmd) << name << " cycle " << c;
    }
    if (!sc.arms[a].cfik) {
      EXPECT_EQ(probed.count(name), 0u) << name << " is plain IK: no track call to probe";
      continue;
    }
    const auto& calls = probed[name];
    ASSERT_EQ(calls.size(), trace.size()) << name;
    for (std::size_t c = 0; c < calls.size(); ++c) {
      EXPECT_TRUE(calls[c].reproduced) << name << " cycle " << c;
      EXPECT_EQ(calls[c].status, trace[c].status) << name << " cycle " << c;
      EXPECT_EQ(calls[c].iterations, trace[c].iterations) << name << " cycle " << c;
      full_budget += calls[c].iterations == budget;
    }
  }
  EXPECT_EQ(probed.size(), 2u);
  // The re-runs include the expensive calls, not only trivial ones.
  EXPECT_GT(full_budget, 0);
}

// With the warm start on, a call depends on the previous one; the loop passes it explicitly
// (CycleReport::previous) and the replay passes the same, so every call still re-runs exactly.
TEST(TrackReplay, ReRunsEveryWarmStartedCallExactly) {
  cfik::cell::Scenario sc = three_arms();
  sc.track_warm_start = 2;  // cfik::WarmStart::after_miss
  std::map<std::string, std::vector<Probed>> probed;
  const auto probe = [&](const std::string& arm, cfik::cell::TrackReplay& replay) {
    replay.run();
    probed[arm].push_back({replay.status(), replay.iterations(), replay.reproduced()});
  };
  const cfik::cell::RunResult warm = cfik::cell::run_cell(sc, true, {}, {}, {}, probe);
  cfik::cell::Scenario off = three_arms();
  off.track_warm_start = 0;  // cfik::WarmStart::off (the default, `always`, is a warm start too)
  const cfik::cell::RunResult cold = cfik::cell::run_cell(off, true);
  int calls = 0, changed = 0;
  for (std::size_t a = 0; a < sc.arms.size(); ++a) {
    const auto& trace = warm.arm_traces[a];
    ASSERT_EQ(trace.size(), cold.arm_traces[a].size());
    for (std::size_t c = 0; c < trace.size(); ++c) changed += trace[c].q_cmd != cold.arm_traces[a][c].q_cmd;
    if (!sc.arms[a].cfik) continue;
    const auto& p = probed[sc.arms[a].name];
    ASSERT_EQ(p.size(), trace.size());
    for (std::size_t c = 0; c < p.size(); ++c, ++calls) {
      EXPECT_TRUE(p[c].reproduced) << sc.arms[a].name << " cycle " << c;
      EXPECT_EQ(p[c].status, trace[c].status) << sc.arms[a].name << " cycle " << c;
      EXPECT_EQ(p[c].iterations, trace[c].iterations) << sc.arms[a].name << " cycle " << c;
    }
  }
  EXPECT_GT(calls, 0);
  EXPECT_GT(changed, 0) << "the warm start changed nothing in the run: the replay saw only cold calls";
}
