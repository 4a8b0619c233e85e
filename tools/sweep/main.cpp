// cfik_sweep SCENARIO --runs N --seed S --out DIR [--rate HZ] [--threads T] [--report-run R]
// Runs a scenario many times with randomized people (path offset, walking speed, start time,
// body size) and randomized timing of the plain-IK arms, and reports collisions (target 0),
// safe holds and the tracking-error distribution. Every run is reproducible from (seed, index):
// DIR/runs.csv lists each run's draws and results; DIR/summary.json the totals.
// The draws come from the scenario's `sweep:` ranges (docs/scenario-format.md). A draw that puts a
// person into a static obstacle (through a table, into the robot's torso) is not physically
// possible and is redrawn (cfik_cell/free_floor.hpp); runs.csv counts the redraws per run.
// --report-run R runs only run R of that sweep and writes cfik_run's full report of it into DIR
// (traces, clearance, summary; plot it with tools/plot/plot_run.py): to look at a collision.
// Exit status: 0 no collision and no limit violation, 1 otherwise, 2 bad arguments, a scenario
// whose people are not on free floor, or an output folder that cannot be written (or, for
// --report-run, holds a sweep's runs.csv).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cfik_args/parse_number.hpp"
#include "cfik_cell/cell.hpp"
#include "cfik_cell/free_floor.hpp"
#include "cfik_cell/report.hpp"
#include "cfik_cell/scenario.hpp"
#include "cfik_sweep/draws.hpp"

namespace {

using cfik::sweep::Draw;

struct Outcome {
  Draw draw;
  int redraws = 0;  ///< draws rejected before this one because a person left the free floor
  int collisions = 0, limit_violations = 0, holds = 0;
  double min_clearance_m = 0, max_ee_error_m = 0, step_us_median = 0;
};

// Bounds of the arguments: a 1,000-run sweep of scenario A takes about 3 minutes on two cores,
// so 10^6 runs is already days; the rate is the scenario loader's range.
constexpr std::uint64_t kMaxRuns = 1000000;
constexpr std::uint64_t kMaxThreads = 1024;
using cfik::cell::kMaxRateHz;
using cfik::cell::kMinRateHz;

int usage(const std::string& why) {
  if (!why.empty()) std::cerr << "cfik_sweep: " << why << "\n";
  std::cerr << "usage: cfik_sweep SCENARIO.yaml --runs N --seed S --out DIR [--rate HZ] [--threads T] [--report-run R]\n"
               "  N 1.." << kMaxRuns << ", S 0..2^64-1 (default 1), HZ " << kMinRateHz << ".." << kMaxRateHz
            << " (default: the scenario's), T 1.." << kMaxThreads << " (default: the cores), R 0..N-1\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, out;
  std::uint64_t runs_arg = 0, seed = 1, threads_arg = 0, report_run_arg = 0;
  bool report_run_given = false;
  double rate_hz = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    const std::string v = has_value ? argv[i + 1] : "";
    bool ok = true;
    if (a == "--runs") {
      ok = has_value && cfik::args::parse_count(v, 1, kMaxRuns, &runs_arg);
    } else if (a == "--seed") {
      ok = has_value && cfik::args::parse_decimal(v, &seed);
    } else if (a == "--out") {
      ok = has_value && !v.empty();
      out = v;
    } else if (a == "--rate") {
      ok = has_value && cfik::args::parse_finite(v, &rate_hz) && rate_hz >= kMinRateHz && rate_hz <= kMaxRateHz;
    } else if (a == "--threads") {
      ok = has_value && cfik::args::parse_count(v, 1, kMaxThreads, &threads_arg);
    } else if (a == "--report-run") {
      ok = has_value && cfik::args::parse_decimal(v, &report_run_arg);
      report_run_given = true;
    } else if (!a.empty() && a[0] != '-' && scenario_path.empty()) {
      scenario_path = a;
      continue;
    } else {
      return usage("unknown argument '" + a + "'");
    }
    if (!ok) return usage(has_value ? "bad value '" + v + "' for " + a : a + " needs a value");
    ++i;
  }
  if (scenario_path.empty() || out.empty() || runs_arg == 0) return usage("SCENARIO, --runs and --out are required");
  if (report_run_given && report_run_arg >= runs_arg) return usage("--report-run must be below --runs");
  const long runs = static_cast<long>(runs_arg);
  const long report_run = report_run_given ? static_cast<long>(report_run_arg) : -1;
  const unsigned threads = threads_arg != 0 ? static_cast<unsigned>(threads_arg) : std::max(1u, std::thread::hardware_concurrency());
  std::string error;
  const auto base = cfik::cell::load_scenario(scenario_path, error);
  if (!base) {
    std::cerr << "cfik_sweep: " << error << "\n";
    return 2;
  }
  if (rate_hz <= 0) rate_hz = base->rate_hz;
  if (!(cfik::cell::cell_cycles(base->duration_s, rate_hz) <= cfik::cell::kMaxCellCycles)) {
    return usage("duration_s x --rate is more than the 360001 cycles a run records (one hour at 100 Hz)");
  }

  // The scenario's own people must be on free floor, or no draw is meaningful. The cell runs on
  // the period rounded to whole microseconds, and so does this check.
  const double check_dt_s = std::round(1e6 / rate_hz) / 1e6;
  const cfik::cell::FreeFloorCheck own = cfik::cell::free_floor_gap(*base, check_dt_s);
  if (own.min_gap_m < 0.0) {
    std::cerr << "cfik_sweep: " << scenario_path << ": " << own.human << " overlaps " << own.obstacle << " by " << -own.min_gap_m
              << " m at t = " << own.t_s << " s: people must walk on free floor\n";
    return 2;
  }
  // Each run's draw depends only on (seed, run, attempt), so every run is reproducible alone.
  constexpr int kMaxAttempts = 1000;
  std::vector<Outcome> outcomes(static_cast<std::size_t>(runs));
  for (long r = 0; r < runs; ++r) {
    Outcome& o = outcomes[static_cast<std::size_t>(r)];
    for (int attempt = 0;; ++attempt) {
      if (attempt == kMaxAttempts) {
        std::cerr << "cfik_sweep: run " << r << ": no draw of " << kMaxAttempts
                  << " keeps the people on free floor; narrow the scenario's sweep ranges\n";
        return 2;
      }
      cfik::sweep::Rng rng = cfik::sweep::attempt_rng(seed, static_cast<std::uint64_t>(r), static_cast<std::uint64_t>(attempt));
      o.draw = cfik::sweep::draw_once(rng, base->sweep);
      if (base->humans.empty() || cfik::cell::free_floor_gap(cfik::sweep::randomized(*base, o.draw, rate_hz), check_dt_s).min_gap_m >= 0.0) break;
      ++o.redraws;
    }
  }
  if (report_run >= 0) {
    // The report's summary.json would replace the sweep's and leave its runs.csv beside traces.
    if (std::filesystem::exists(out + "/runs.csv")) {
      std::cerr << "cfik_sweep: " << out << " holds a sweep's results (runs.csv); give --report-run another --out\n";
      return 2;
    }
    const Draw& d = outcomes[static_cast<std::size_t>(report_run)].draw;
    const cfik::cell::Scenario sc = cfik::sweep::randomized(*base, d, rate_hz);
    const cfik::cell::RunResult res = cfik::cell::run_cell(sc, true);
    std::string err;
    if (!cfik::cell::write_traces(res, out, err) || !cfik::cell::write_summary(res, nullptr, out, err)) {
      std::cerr << "cfik_sweep: " << err << "\n";
      return 2;
    }
    std::cout << cfik::cell::summary_markdown(res, nullptr);
    return (res.collisions == 0 && res.limit_violations == 0) ? 0 : 1;
  }
  std::atomic<long> next{0}, done{0};
  std::mutex print;
  auto worker = [&]() {
    for (long r = next++; r < runs; r = next++) {
      Outcome& o = outcomes[static_cast<std::size_t>(r)];
      const cfik::cell::RunResult res = cfik::cell::run_cell(cfik::sweep::randomized(*base, o.draw, rate_hz), true);
      o.collisions = res.collisions;
      o.limit_violations = res.limit_violations;
      o.holds = res.holds;
      o.min_clearance_m = res.min_clearance_m;
      o.max_ee_error_m = res.max_ee_error_m;
      o.step_us_median = res.step_us_median;
      const long n = ++done;
      if (n % 25 == 0 || n == runs) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "\r[%s sweep] %ld / %ld runs", base->name.c_str(), n, runs);
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::fprintf(stderr, "\n");

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "cfik_sweep: cannot create " << out << ": " << ec.message() << "\n";
    return 2;
  }
  std::ostringstream csv;
  csv << "run,redraws,dx_m,dy_m,speed,shift_s,scale,arm_time_scale,arm_shift_s,collisions,limit_violations,holds,min_clearance_m,max_ee_error_m,step_us_median\n";
  int collisions = 0, violations = 0, holds = 0, runs_with_holds = 0;
  long redraws = 0;
  std::vector<double> ee, clearance;
  std::vector<long> colliding;
  for (long r = 0; r < runs; ++r) {
    const Outcome& o = outcomes[static_cast<std::size_t>(r)];
    csv << r << "," << o.redraws << "," << o.draw.dx_m << "," << o.draw.dy_m << "," << o.draw.speed << "," << o.draw.shift_s << "," << o.draw.scale << ","
        << o.draw.arm_time_scale << "," << o.draw.arm_shift_s << "," << o.collisions << "," << o.limit_violations << "," << o.holds << ","
        << cfik::cell::json_number(o.min_clearance_m) << "," << o.max_ee_error_m << "," << cfik::cell::json_number(o.step_us_median) << "\n";
    collisions += o.collisions;
    violations += o.limit_violations;
    holds += o.holds;
    runs_with_holds += o.holds > 0 ? 1 : 0;
    redraws += o.redraws;
    ee.push_back(o.max_ee_error_m);
    clearance.push_back(o.min_clearance_m);
    if (o.collisions > 0) colliding.push_back(r);
  }
  std::ostringstream j;
  j << "{\n  \"scenario\": " << cfik::cell::json_string(base->name) << ",\n  \"runs\": " << runs << ",\n  \"seed\": " << seed << ",\n  \"rate_hz\": " << rate_hz
    << ",\n  \"collisions\": " << collisions << ",\n  \"runs_with_collision\": " << colliding.size() << ",\n  \"limit_violations\": " << violations
    << ",\n  \"redrawn_off_free_floor\": " << redraws << ",\n  \"holds\": " << holds << ",\n  \"runs_with_holds\": " << runs_with_holds << ",\n  \"min_clearance_m\": " << cfik::cell::json_number(cfik::sweep::percentile(clearance, 0.0))
    << ",\n  \"max_ee_error_m\": {\"p50\": " << cfik::cell::json_number(cfik::sweep::percentile(ee, 0.5)) << ", \"p90\": " << cfik::cell::json_number(cfik::sweep::percentile(ee, 0.9)) << ", \"p99\": " << cfik::cell::json_number(cfik::sweep::percentile(ee, 0.99))
    << ", \"max\": " << cfik::cell::json_number(cfik::sweep::percentile(ee, 1.0)) << "},\n  \"colliding_runs\": [";
  for (std::size_t i = 0; i < colliding.size() && i < 50; ++i) j << (i ? ", " : "") << colliding[i];
  j << "]\n}\n";
  if (!cfik::cell::write_text_file(out + "/runs.csv", csv.str(), error) ||
      !cfik::cell::write_text_file(out + "/summary.json", j.str(), error)) {
    std::cerr << "cfik_sweep: " << error << "\n";
    return 2;
  }
  std::cout << j.str();
  return (collisions == 0 && violations == 0) ? 0 : 1;
}
