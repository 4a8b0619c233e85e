// cfik_bench_track: the per-call cost of Solver::track and Solver::solve (Google Benchmark).
//
//   BM_Track/<n>       track() per call, Baxter right arm (compact set), a target moving at
//                      0.2 m/s, dt = 1 ms (a 1 kHz loop), the arm following its own commands;
//                      n obstacle spheres: 0, 5 (3 still + 2 balls at 1 m/s), 14 (the coarse
//                      human walking past at 1 m/s, 1.35 m in front of the torso: inside the
//                      neighbour region, clear of the arm), 38 (the detailed human, same walk).
//   BM_TrackCross/<n>  the same, but the person / balls cross the arm's reach (walking line
//                      0.95 m): avoidance active, the arm evades or holds (the expensive path).
//   BM_SolveWarm/<n>   solve() per call on the BM_Track scenes and target, seeded from the
//                      previous solution (solve used as a tracker).
//   BM_SolveNear_*     the protocol's tracking variant: random targets inside the limits, seed =
//                      truth + U(+-0.1 rad), no obstacles (docs/benchmarks.md, "Solver").
//   BM_SolveMid_*      the protocol's cold solve: seed at the middle of the limits.
// The scene update (set_sphere for every moving sphere) is inside the timed loop; it costs
// tens of nanoseconds. Counters: iterations per call and the share of converged calls.
// The moving benchmarks run a fixed number of calls: exactly one walk of the person (2,600 calls
// of 1 ms), from t = 0 and the working posture, after one untimed walk that warms the caches, so
// every run and repetition times the same sequence. With Google Benchmark's own iteration count,
// the share of calls with the person near the arm depended on how many calls its ramp-up chose
// (before 2026-12-18).
// Report medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "cases.hpp"
#include "cfik/solver/solver.hpp"
#include "scenarios.hpp"

namespace cfik::bench::track {
namespace {

constexpr double kDt = 1e-3;
/// Calls in one walk of the person (fill_scene repeats with this period).
constexpr benchmark::IterationCount kWalkCalls =
    static_cast<benchmark::IterationCount>((kWalkY1 - kWalkY0) / kWalkSpeed / kDt + 0.5);

template <bool kUseSolve>
void run_moving(benchmark::State& state, double walk_x) {
  const auto which = static_cast<Obstacles>(state.range(0));
  SolverParams<double> p;
  p.solve_dt_s = kDt;
  Solver solver(p);
  SceneT scene;
  MovingTarget target;
  Q q, q_cmd;
  double t = 0;
  auto step = [&]() {
    t += kDt;
    fill_scene(which, walk_x, t, scene);
    const Target<double>& x = target.at(t);
    SolveResult<double> r;
    if constexpr (kUseSolve) {
      r = solver.solve(x, q, scene, q_cmd);
    } else {
      r = solver.track(x, q, scene, kDt, q_cmd);
    }
    benchmark::DoNotOptimize(q_cmd);
    q = q_cmd;
    return r;
  };
  // One untimed walk first: the timed walk then runs with warm caches and branch predictors, as
  // in a long run. (Timed from cold, one walk cost up to 50% more per call for BM_Track/0.)
  q = working_posture();
  for (benchmark::IterationCount i = 0; i < kWalkCalls; ++i) step();
  q = working_posture();
  t = 0;
  long iterations = 0, converged = 0, holds = 0, calls = 0;
  for (auto _ : state) {
    const SolveResult<double> r = step();
    iterations += r.iterations;
    converged += r.status == Status::converged;
    holds += r.status == Status::hold;
    ++calls;
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(calls);
  state.counters["conv_pct"] = 100.0 * static_cast<double>(converged) / static_cast<double>(calls);
  state.counters["hold_pct"] = 100.0 * static_cast<double>(holds) / static_cast<double>(calls);
}

void BM_Track(benchmark::State& state) { run_moving<false>(state, kWalkPass); }
void BM_TrackCross(benchmark::State& state) { run_moving<false>(state, kWalkCross); }
void BM_SolveWarm(benchmark::State& state) { run_moving<true>(state, kWalkPass); }

BENCHMARK(BM_Track)->Arg(0)->Arg(5)->Arg(14)->Arg(38)->Iterations(kWalkCalls);
BENCHMARK(BM_TrackCross)->Arg(5)->Arg(14)->Arg(38)->Iterations(kWalkCalls);
BENCHMARK(BM_SolveWarm)->Arg(0)->Arg(5)->Arg(14)->Arg(38)->Iterations(kWalkCalls);

template <class R, bool kNear>
void run_protocol(benchmark::State& state) {
  static const Cases<R> cases = make_cases<R>(4096);
  SolverParams<double> p;
  p.eps_pose_norm = 1e-5;
  cfik::Solver<typename R::Chain, typename R::Compact, double> solver(p);
  typename R::Q q_out;
  std::size_t i = 0;
  long iterations = 0, converged = 0, calls = 0;
  for (auto _ : state) {
    Target<double> x;
    x.X_BT = cases.target[i];
    const auto r = solver.solve(x, kNear ? cases.near[i] : cases.mid[i], q_out);
    benchmark::DoNotOptimize(q_out);
    iterations += r.iterations;
    converged += r.status == Status::converged;
    ++calls;
    i = (i + 1) % cases.target.size();
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(calls);
  state.counters["conv_pct"] = 100.0 * static_cast<double>(converged) / static_cast<double>(calls);
}

void BM_SolveNear_iiwa7(benchmark::State& s) { run_protocol<Iiwa7, true>(s); }
void BM_SolveNear_baxter_right(benchmark::State& s) { run_protocol<BaxterRight, true>(s); }
void BM_SolveMid_iiwa7(benchmark::State& s) { run_protocol<Iiwa7, false>(s); }
void BM_SolveMid_baxter_right(benchmark::State& s) { run_protocol<BaxterRight, false>(s); }
BENCHMARK(BM_SolveNear_iiwa7);
BENCHMARK(BM_SolveNear_baxter_right);
BENCHMARK(BM_SolveMid_iiwa7);
BENCHMARK(BM_SolveMid_baxter_right);

}  // namespace
}  // namespace cfik::bench::track

BENCHMARK_MAIN();
