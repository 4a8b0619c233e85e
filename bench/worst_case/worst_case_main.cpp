// cfik_worst_case: runs every call of the worst-case corpus (corpus.hpp) once, for iiwa7 and
// baxter_right, and prints one CSV row per call (iterations, restarts, status, the contract).
//
//   cfik_worst_case [--callgrind] [--csv FILE] [--arm iiwa7|baxter_right] [--track-steps N]
//                   [--solves N] [--filter SUBSTRING] [--track-iterations N]
//                   [--fallback-iterations M] [--scalar double|float]
//
// --scalar float: every entry with its inputs rounded to float, through the float solver
// (float_corpus.hpp); the arm is labelled "<arm>_float" (iiwa7_float/track/...), and the
// contract is float_corpus.hpp's.
// --track-iterations N: every track call runs with SolverParams::track_iterations and
// track_fallback_iterations = N (both passes) instead of the corpus's own (8 and 8, the
// defaults): how the cost of track scales with its iteration budget (docs/timing.md, "The
// iteration budget of track"). --fallback-iterations M then sets the second pass's alone. The
// contract is checked against the budgets the call ran with.
// --callgrind: each solver call, and nothing else, is a callgrind dump labelled
// "<arm>/<entry point>/<case>" (callgrind_region.hpp; bench/worst_case/callgrind_report.py runs
// and reads them), so the corpus building, the scene updates and the CSV output are never
// counted. host_ns is one steady_clock reading around the call: informative only
// (cfik_bench_worst_case is the host timing), meaningless under valgrind.
// Bounds: --track-iterations 1..1000 and --fallback-iterations 0..1000 (the scenario loader's
// ranges of solver.track_iterations / track_fallback_iterations), --track-steps 0..10000 and
// --solves 0..10000 (the case names normal_walk_NNNN / normal_random_NNNN have four digits).
// Exit status 1 when any call breaks the contract (the row's `contract` column says how); 2 for
// a bad argument (with the reason), a --filter that selects no call, or a CSV file that cannot
// be written.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "callgrind_region.hpp"
#include "cfik_args/parse_number.hpp"
#include "corpus.hpp"
#include "float_corpus.hpp"

namespace {

using namespace cfik::bench::worst_case;
using cfik::bench::BaxterRight;
using cfik::bench::Iiwa7;

struct Options {
  bool callgrind = false;
  const char* csv = nullptr;
  const char* arm = nullptr;  // null: both
  const char* filter = nullptr;
  int track_iterations = 0;      // > 0: overrides every track entry's budget of both passes
  int fallback_iterations = -1;  // >= 0: then overrides the second pass's
  bool float_scalar = false;     // --scalar float
  CorpusSize size{};
};

// The bounds of the arguments (see the top of the file).
constexpr std::uint64_t kMaxTrackIterations = 1000;     // the loader's solver.track_iterations range 1..1000
constexpr std::uint64_t kMaxFallbackIterations = 1000;  // and solver.track_fallback_iterations 0..1000
constexpr std::uint64_t kMaxCorpusSteps = 10000;        // --track-steps, --solves: four-digit case names

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "cfik_worst_case: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: cfik_worst_case [--callgrind] [--csv FILE] [--arm iiwa7|baxter_right] "
               "[--track-steps N] [--solves N] [--filter SUBSTRING] [--track-iterations N] "
               "[--fallback-iterations M] [--scalar double|float]\n"
               "  --track-steps, --solves 0..%llu (default 500, 200); --track-iterations 1..%llu, "
               "--fallback-iterations 0..%llu (default: the corpus's own, 8 and 8)\n",
               static_cast<unsigned long long>(kMaxCorpusSteps), static_cast<unsigned long long>(kMaxTrackIterations),
               static_cast<unsigned long long>(kMaxFallbackIterations));
  return 2;
}

// The solver, scene and call of one scalar: double runs the entry as it is, float rounds it
// first (float_corpus.hpp). Both keep the preparation outside the measured call.
template <class R>
struct DoubleRunner {
  SolverFor<R> solver;
  SceneT scene;
  typename R::Q q_out;
  const Entry<R>* e = nullptr;
  static std::string arm(const Corpus<R>& c) { return c.arm; }
  void prepare_call(const Entry<R>& entry) {
    e = &entry;
    prepare<R>(solver, entry, scene);
    q_out.setConstant(-1e300);  // a value no call may leave behind
  }
  cfik::SolveResult<double> run() noexcept { return call<R>(solver, *e, scene, q_out); }
  std::string contract(const cfik::SolveResult<double>& r) const { return contract_violation<R>(*e, r, q_out); }
  const SceneT& counted_scene() const { return scene; }
};

template <class R>
struct FloatRunner {
  SolverForF<R> solver;
  SceneT scene_d;
  SceneF scene;
  QF<R> q_out;
  FloatEntry<R> f{};
  const Entry<R>* e = nullptr;
  static std::string arm(const Corpus<R>& c) { return c.arm + "_float"; }
  void prepare_call(const Entry<R>& entry) {
    e = &entry;
    f = prepare_f<R>(solver, entry, scene_d, scene);
    q_out.setConstant(-3e38f);
  }
  cfik::SolveResult<float> run() noexcept { return call_f<R>(solver, *e, f, scene, q_out); }
  std::string contract(const cfik::SolveResult<float>& r) const { return contract_violation_f<R>(*e, f, r, q_out); }
  const SceneF& counted_scene() const { return scene; }
};

template <class R, class Runner>
int run_arm(const Options& opt, std::FILE* csv, int& calls) {
  const Corpus<R> corpus = make_corpus<R>(opt.size);
  static Runner runner;  // static: the float and double solvers are large, and main's stack is not
  const std::string arm = Runner::arm(corpus);
  int violations = 0;
  for (Entry<R> e : corpus.entries) {
    if (e.entry == EntryPoint::track) {
      if (opt.track_iterations > 0) {
        e.params.track_iterations = opt.track_iterations;
        e.params.track_fallback_iterations = opt.track_iterations;
      }
      if (opt.fallback_iterations >= 0) e.params.track_fallback_iterations = opt.fallback_iterations;
    }
    const std::string label = arm + "/" + to_string(e.entry) + "/" + e.name;
    if (opt.filter && label.find(opt.filter) == std::string::npos) continue;
    runner.prepare_call(e);
    const auto t0 = std::chrono::steady_clock::now();
    decltype(runner.run()) r;
    if (opt.callgrind) {
      CALLGRIND_ZERO_STATS;
      CALLGRIND_TOGGLE_COLLECT;
      r = runner.run();
      CALLGRIND_TOGGLE_COLLECT;
      CALLGRIND_DUMP_STATS_AT(label.c_str());
    } else {
      r = runner.run();
    }
    const auto t1 = std::chrono::steady_clock::now();
    const long long ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    const std::string broken = runner.contract(r);
    violations += !broken.empty();
    ++calls;
    if (!broken.empty()) std::fprintf(stderr, "CONTRACT BROKEN %s: %s\n", label.c_str(), broken.c_str());
    if (csv) {
      const auto& scene = runner.counted_scene();
      std::fprintf(csv, "%s,%s,%s,%s,%s,%s,%s,%d,%d,%.3e,%.3e,%d,%d,%d,%d,%lld,%s\n", label.c_str(), arm.c_str(),
                   to_string(e.entry), e.name.c_str(), e.family.c_str(), to_string(e.group),
                   cfik::to_string(r.status), r.iterations, r.restarts, static_cast<double>(r.pos_err_m),
                   static_cast<double>(r.max_psi), r.pairs_in_region, scene.sphere_count(), scene.box_count(),
                   scene.cylinder_count(), ns,
                   broken.empty() ? "ok" : broken.c_str());
    }
  }
  return violations;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--callgrind") {
      opt.callgrind = true;
      continue;
    }
    const bool has_value = i + 1 < argc;
    const std::string v = has_value ? argv[i + 1] : "";
    std::uint64_t n = 0;
    bool ok = has_value;
    if (a == "--csv") {
      ok = ok && !v.empty();
      opt.csv = argv[i + 1];
    } else if (a == "--arm") {
      ok = ok && (v == Iiwa7::kLabel || v == BaxterRight::kLabel);
      opt.arm = argv[i + 1];
    } else if (a == "--filter") {
      opt.filter = argv[i + 1];
    } else if (a == "--track-steps") {
      ok = ok && cfik::args::parse_count(v, 0, kMaxCorpusSteps, &n);
      opt.size.track_steps = static_cast<int>(n);
    } else if (a == "--solves") {
      ok = ok && cfik::args::parse_count(v, 0, kMaxCorpusSteps, &n);
      opt.size.solves = static_cast<int>(n);
    } else if (a == "--track-iterations") {
      ok = ok && cfik::args::parse_count(v, 1, kMaxTrackIterations, &n);
      opt.track_iterations = static_cast<int>(n);
    } else if (a == "--scalar") {
      ok = ok && (v == "double" || v == "float");
      opt.float_scalar = v == "float";
    } else if (a == "--fallback-iterations") {
      ok = ok && cfik::args::parse_count(v, 0, kMaxFallbackIterations, &n);
      opt.fallback_iterations = static_cast<int>(n);
    } else {
      return usage("unknown argument '" + a + "'");
    }
    if (!ok) return usage(has_value ? "bad value '" + v + "' for " + a : a + " needs a value");
    ++i;
  }
  if (opt.callgrind && !cfik::bench::kHaveCallgrind) {
    std::fprintf(stderr, "cfik_worst_case: built without valgrind/callgrind.h; --callgrind dumps nothing\n");
  }
  std::FILE* csv = nullptr;
  if (opt.csv) {
    csv = !std::strcmp(opt.csv, "-") ? stdout : std::fopen(opt.csv, "w");
    if (!csv) {
      std::perror(opt.csv);
      return 2;
    }
    std::fprintf(csv,
                 "label,arm,entry,case,family,group,status,iterations,restarts,pos_err_m,max_psi,pairs_in_region,"
                 "spheres,boxes,cylinders,host_ns,contract\n");
  }
  int violations = 0, calls = 0;
  const bool f = opt.float_scalar;
  if (!opt.arm || !std::strcmp(opt.arm, Iiwa7::kLabel)) {
    violations += f ? run_arm<Iiwa7, FloatRunner<Iiwa7>>(opt, csv, calls) : run_arm<Iiwa7, DoubleRunner<Iiwa7>>(opt, csv, calls);
  }
  if (!opt.arm || !std::strcmp(opt.arm, BaxterRight::kLabel)) {
    violations += f ? run_arm<BaxterRight, FloatRunner<BaxterRight>>(opt, csv, calls)
                    : run_arm<BaxterRight, DoubleRunner<BaxterRight>>(opt, csv, calls);
  }
  if (csv && csv != stdout) std::fclose(csv);
  std::fprintf(stderr, "cfik_worst_case: %d calls, %d contract violations\n", calls, violations);
  if (calls == 0) {  // only a --filter can leave out every call
    std::fprintf(stderr, "cfik_worst_case: --filter '%s' selects no call (labels are <arm>/<entry point>/<case>)\n",
                 opt.filter ? opt.filter : "");
    return 2;
  }
  return violations ? 1 : 0;
}
