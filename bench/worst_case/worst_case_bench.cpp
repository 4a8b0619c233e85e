// cfik_bench_worst_case: host timing of the worst-case corpus (corpus.hpp), Google Benchmark.
//
//   BM_WorstCase/<arm>/<entry point>/<family>   one solver call per benchmark iteration, going
//                                               round the family's entries in corpus order
//
// Every scene is built before timing starts (one per entry); only the call is in the loop
// (plus one steady_clock pair, ~40 ns, for the per-call distribution). Google Benchmark's
// time is the mean per call over the family; the counters give the distribution of single
// calls within one repetition: p50_us, p99_us, max_us (nearest rank), and iters (mean
// iterations per call). Across repetitions, the *_median / *_max aggregates.
//   cfik_bench_worst_case --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "corpus.hpp"

namespace cfik::bench::worst_case {
namespace {

/// The entries of one family with their prebuilt scenes.
template <class R>
struct Family {
  std::vector<const Entry<R>*> entries;
  std::vector<std::unique_ptr<SceneT>> scenes;
};

double nearest_rank(std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  k = k == 0 ? 0 : k - 1;
  return v[std::min(k, v.size() - 1)];
}

template <class R>
void run_family(benchmark::State& state, const Family<R>& fam) {
  SolverFor<R> solver;
  typename R::Q q_out;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0;
  long iterations = 0, calls = 0;
  const std::size_t n = fam.entries.size();
  for (auto _ : state) {
    const Entry<R>& e = *fam.entries[i];
    // set_params copies a small struct; every entry of a family except `bound` has the
    // defaults, so this is the same work for all of them.
    solver.set_params(e.params);
    const auto t0 = std::chrono::steady_clock::now();
    const SolveResult<double> r = call<R>(solver, e, *fam.scenes[i], q_out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(q_out);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iterations += r.iterations;
    ++calls;
    i = i + 1 == n ? 0 : i + 1;
  }
  state.counters["iters"] = static_cast<double>(iterations) / static_cast<double>(calls ? calls : 1);
  state.counters["calls_per_family"] = static_cast<double>(n);
  state.counters["p50_us"] = nearest_rank(us, 0.5);
  state.counters["p99_us"] = nearest_rank(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0.0 : us.back();  // sorted by nearest_rank
}

template <class R>
void register_arm() {
  // The corpus and the scenes live for the whole program (benchmarks run after main's setup).
  static const Corpus<R> corpus = make_corpus<R>();
  static std::map<std::string, Family<R>> families;
  for (const Entry<R>& e : corpus.entries) {
    const std::string key = std::string(to_string(e.entry)) + "/" + e.family;
    Family<R>& f = families[key];
    f.entries.push_back(&e);
    auto s = std::make_unique<SceneT>();
    build_scene<R>(e, *s);
    f.scenes.push_back(std::move(s));
  }
  for (auto& [key, fam] : families) {
    const Family<R>* fp = &fam;
    benchmark::RegisterBenchmark(("BM_WorstCase/" + corpus.arm + "/" + key).c_str(),
                                 [fp](benchmark::State& st) { run_family<R>(st, *fp); })
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("max", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); })
        ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
  }
}

}  // namespace
}  // namespace cfik::bench::worst_case

int main(int argc, char** argv) {
  cfik::bench::worst_case::register_arm<cfik::bench::Iiwa7>();
  cfik::bench::worst_case::register_arm<cfik::bench::BaxterRight>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
