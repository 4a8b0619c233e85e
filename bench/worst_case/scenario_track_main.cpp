// cfik_scenario_track: runs a scenario (tools/scenarios/*.yaml) in the simulated cell and runs
// every CFIK arm's track call of every control cycle a second time on its own, so that the
// instructions of exactly those calls can be counted: the paper's scenarios as the "normal
// scenario steps" of docs/timing.md.
//
//   cfik_scenario_track SCENARIO.yaml [--rate HZ] [--track-iterations N] [--fallback-iterations M]
//                       [--callgrind] [--csv FILE]
//
// --track-iterations N sets both passes' budgets of every CFIK arm (the scenario's
// `track_iterations`), --fallback-iterations M then the second pass's alone.
// --callgrind: each re-run call, and nothing else, is a callgrind dump labelled
// "<scenario>/<arm>/<cycle>" (callgrind_region.hpp; bench/worst_case/scenario_report.py runs
// valgrind and reads them). The re-run is on a second solver with the loop's parameters and the
// cycle's inputs; the CSV's `reproduced` column says that it gave the loop's status, iterations
// and command bit for bit.
// Bounds: the scenario loader's (tools/cell/src/scenario_loader.cpp): --rate 1..10000 (rate_hz),
// --track-iterations 1..1000, --fallback-iterations 0..1000 (solver.track_iterations /
// track_fallback_iterations).
// Exit status: 0 ok, 1 some re-run did not reproduce the loop's call, 2 bad arguments (with the
// reason), scenario file or a CSV file that cannot be written.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "callgrind_region.hpp"
#include "cfik_args/parse_number.hpp"
#include "cfik_cell/cell.hpp"
#include "cfik_cell/scenario.hpp"

namespace {

// The scenario loader's ranges of rate_hz, solver.track_iterations and track_fallback_iterations.
using cfik::cell::kMaxRateHz;
using cfik::cell::kMinRateHz;
constexpr auto kMaxTrackIterations = static_cast<std::uint64_t>(cfik::cell::kMaxTrackIterations);
constexpr auto kMaxFallbackIterations = static_cast<std::uint64_t>(cfik::cell::kMaxTrackFallbackIterations);

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "cfik_scenario_track: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: cfik_scenario_track SCENARIO.yaml [--rate HZ] [--track-iterations N] "
               "[--fallback-iterations M] [--callgrind] [--csv FILE]\n"
               "  HZ %g..%g, N 1..%llu, M 0..%llu (default: the scenario's)\n",
               kMinRateHz, kMaxRateHz, static_cast<unsigned long long>(kMaxTrackIterations),
               static_cast<unsigned long long>(kMaxFallbackIterations));
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const char* path = nullptr;
  const char* csv_path = nullptr;
  bool callgrind = false;
  double rate_hz = 0.0;
  int track_iterations = 0;
  int fallback_iterations = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--callgrind") {
      callgrind = true;
      continue;
    }
    if (!a.empty() && a[0] != '-') {
      if (path) return usage("a second SCENARIO '" + a + "'");
      path = argv[i];
      continue;
    }
    const bool has_value = i + 1 < argc;
    const std::string v = has_value ? argv[i + 1] : "";
    std::uint64_t n = 0;
    bool ok = has_value;
    if (a == "--csv") {
      ok = ok && !v.empty();
      csv_path = argv[i + 1];
    } else if (a == "--rate") {
      ok = ok && cfik::args::parse_finite(v, &rate_hz) && rate_hz >= kMinRateHz && rate_hz <= kMaxRateHz;
    } else if (a == "--track-iterations") {
      ok = ok && cfik::args::parse_count(v, 1, kMaxTrackIterations, &n);
      track_iterations = static_cast<int>(n);
    } else if (a == "--fallback-iterations") {
      ok = ok && cfik::args::parse_count(v, 0, kMaxFallbackIterations, &n);
      fallback_iterations = static_cast<int>(n);
    } else {
      return usage("unknown argument '" + a + "'");
    }
    if (!ok) return usage(has_value ? "bad value '" + v + "' for " + a : a + " needs a value");
    ++i;
  }
  if (!path) return usage("SCENARIO is required");
  if (callgrind && !cfik::bench::kHaveCallgrind) {
    std::fprintf(stderr, "cfik_scenario_track: built without valgrind/callgrind.h; --callgrind dumps nothing\n");
  }
  std::string error;
  auto scenario = cfik::cell::load_scenario(path, error);
  if (!scenario) {
    std::fprintf(stderr, "cfik_scenario_track: %s\n", error.c_str());
    return 2;
  }
  if (rate_hz > 0.0) scenario->rate_hz = rate_hz;
  if (!(cfik::cell::cell_cycles(scenario->duration_s, scenario->rate_hz) <= cfik::cell::kMaxCellCycles)) {
    std::fprintf(stderr, "cfik_scenario_track: duration_s x --rate is more than the 360001 cycles a run records (one hour at 100 Hz)\n");
    return 2;
  }
  if (track_iterations > 0) scenario->track_iterations = track_iterations;
  if (fallback_iterations >= 0) scenario->track_fallback_iterations = fallback_iterations;
  std::FILE* csv = nullptr;
  if (csv_path) {
    csv = !std::strcmp(csv_path, "-") ? stdout : std::fopen(csv_path, "w");
    if (!csv) {
      std::perror(csv_path);
      return 2;
    }
    std::fprintf(csv, "label,scenario,rate_hz,arm,cycle,status,iterations,pairs_in_region,reproduced\n");
  }
  std::map<std::string, int> cycle_of;  // per arm
  int calls = 0, mismatches = 0;
  char label[256];
  const auto probe = [&](const std::string& arm, cfik::cell::TrackReplay& replay) {
    const int cycle = cycle_of[arm]++;
    std::snprintf(label, sizeof label, "%s/%s/%05d", scenario->name.c_str(), arm.c_str(), cycle);
    if (callgrind) {
      CALLGRIND_ZERO_STATS;
      CALLGRIND_TOGGLE_COLLECT;
      replay.run();
      CALLGRIND_TOGGLE_COLLECT;
      CALLGRIND_DUMP_STATS_AT(label);
    } else {
      replay.run();
    }
    const bool same = replay.reproduced();
    ++calls;
    mismatches += !same;
    if (!same) std::fprintf(stderr, "NOT REPRODUCED %s\n", label);
    if (csv) {
      std::fprintf(csv, "%s,%s,%g,%s,%d,%s,%d,%d,%d\n", label, scenario->name.c_str(), scenario->rate_hz, arm.c_str(),
                   cycle, replay.status(), replay.iterations(), replay.pairs_in_region(), same ? 1 : 0);
    }
  };
  const cfik::cell::RunResult run = cfik::cell::run_cell(*scenario, true, {}, {}, {}, probe);
  if (csv && csv != stdout) std::fclose(csv);
  std::fprintf(stderr, "cfik_scenario_track: %s at %g Hz: %d track calls, %d not reproduced, %d collisions\n",
               scenario->name.c_str(), scenario->rate_hz, calls, mismatches, run.collisions);
  return mismatches ? 1 : 0;
}
