// cfik_ik_protocol: the TRAC-IK protocol (Beeson & Ames 2015) for cfik and two KDL peers on
// the same targets. See docs/benchmarks.md ("Solver") for what is measured and how.
//
//   cfik_ik_protocol [--n N] [--csv] [--solvers cfik,kdl_nr_jl,kdl_lma] [--robots iiwa7,...]
//
// N random joint vectors uniform inside the limits (fixed seed, xoshiro256**), FK gives the
// targets; every solver is asked for 6-D pose IK; success = the returned q is inside the limits
// and ||[p_T - p_E; log(R_T R_E^T)]||_2 <= 1e-5 by the generated FK (never the solver's own
// verdict), within the 5 ms timeout (steady_clock). Times are wall clock per query, failures
// included at their measured time. Seeds: mid (middle of the limits) and near (truth + U(+-0.1)
// per joint, clamped into the limits).
// Bounds: N 1..1000000 (already hours with the KDL peers' 5 ms timeouts); --solvers and --robots
// are comma-separated lists of the names above, each name known. Exit status 2 for a bad
// argument (with the reason and, for a list, the valid names).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cases.hpp"
#include "cfik_args/parse_number.hpp"
#include "cfik_args/split_commas.hpp"
#include "cfik_peer.hpp"
#include "kdl_peers.hpp"

namespace cfik::bench {
namespace {

constexpr double kTolerance = 1e-5;
constexpr auto kTimeout = std::chrono::microseconds(5000);
constexpr int kWarmup = 50;
constexpr std::uint64_t kMaxN = 1000000;
constexpr const char* kSolverNames[] = {"cfik", "kdl_nr_jl", "kdl_lma"};
constexpr const char* kRobotNames[] = {Iiwa7::kLabel, BaxterRight::kLabel};

struct Options {
  int n = 10000;
  bool csv = false;
  std::string solvers = "cfik,kdl_nr_jl,kdl_lma";
  std::string robots = "iiwa7,baxter_right";
};

bool listed(const std::string& list, const char* name) {
  for (const std::string& item : cfik::args::split_commas(list)) {
    if (item == name) return true;
  }
  return false;
}

struct Row {
  std::string robot, seed, solver;
  Stats stats;
};

/// Times `solve(i, q_out)` on every case and judges q_out independently.
template <class R, class SolveFn>
Stats run_cases(const Cases<R>& cases, SolveFn&& solve) {
  const int n = static_cast<int>(cases.truth.size());
  typename R::Q q_out;
  for (int i = 0; i < std::min(n, kWarmup); ++i) solve(i, q_out);  // warm caches, not timed
  std::vector<double> us(static_cast<std::size_t>(n));
  int ok = 0, late = 0;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    solve(i, q_out);
    const auto t1 = Clock::now();
    const auto dt = t1 - t0;
    us[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(dt).count();
    if (strict_success<R>(q_out, cases.X_BT[static_cast<std::size_t>(i)], kTolerance)) {
      if (dt <= kTimeout) {
        ++ok;
      } else {
        ++late;
      }
    }
  }
  Stats s = summarize(us, ok);
  s.late = late;
  return s;
}

/// The startup check: KDL's chain must reproduce the generated FK.
template <class R>
void check_kdl_chain() {
  const KDL::Chain chain = make_kdl_chain<R>();
  if (chain.getNrOfJoints() != static_cast<unsigned>(R::kDof) || std::strcmp(R::kConvention, "standard") != 0) {
    std::fprintf(stderr, "cfik_ik_protocol: %s: KDL chain not buildable (convention %s)\n", R::kLabel, R::kConvention);
    std::exit(2);
  }
  Rng rng(7);
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const typename R::Q q = random_q<R>(rng);
    Eigen::Matrix4d X_gen;
    R::fk(q, X_gen);
    worst = std::max(worst, (X_gen - kdl_fk<R>(chain, q)).cwiseAbs().maxCoeff());
  }
  if (!(worst < 1e-12)) {
    std::fprintf(stderr, "cfik_ik_protocol: %s: KDL FK differs from the generated FK by %.3g; aborting\n",
                 R::kLabel, worst);
    std::exit(2);
  }
  std::fprintf(stderr, "# %s: KDL FK == generated FK (max |diff| %.2g over 20 q)\n", R::kLabel, worst);
}

/// maxiter for LMA so that one call lasts about the timeout: seconds per iteration measured here.
template <class R>
int calibrate_lma_maxiter(const Cases<R>& cases) {
  KdlLma<R> lma(kTolerance, 100000);
  KDL::JntArray q_out(static_cast<unsigned>(R::kDof));
  long iters = 0;
  const auto t0 = Clock::now();
  const int m = std::min<int>(200, static_cast<int>(cases.truth.size()));
  for (int i = 0; i < m; ++i) {
    lma.solve(to_jnt<R>(cases.mid[static_cast<std::size_t>(i)]), to_kdl(cases.X_BT[static_cast<std::size_t>(i)]), q_out);
    iters += std::max(1, lma.last_iterations());
  }
  const double s_per_iter = std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(iters);
  const int maxiter = std::max(10, static_cast<int>(std::chrono::duration<double>(kTimeout).count() / s_per_iter));
  std::fprintf(stderr, "# %s: kdl_lma %.2f us/iteration -> maxiter %d (about 5 ms)\n", R::kLabel,
               s_per_iter * 1e6, maxiter);
  return maxiter;
}

template <class R>
void run_robot(const Options& opt, std::vector<Row>& rows) {
  if (!listed(opt.robots, R::kLabel)) return;
  check_kdl_chain<R>();
  const Cases<R> cases = make_cases<R>(opt.n);
  const std::vector<KDL::Frame> X_kdl = [&] {
    std::vector<KDL::Frame> v;
    for (const auto& X : cases.X_BT) v.push_back(to_kdl(X));
    return v;
  }();
  const int lma_maxiter = listed(opt.solvers, "kdl_lma") ? calibrate_lma_maxiter<R>(cases) : 0;

  for (const char* seed_name : {"mid", "near"}) {
    const auto& seeds = std::strcmp(seed_name, "mid") == 0 ? cases.mid : cases.near;
    std::vector<KDL::JntArray> seeds_kdl;
    for (const auto& q : seeds) seeds_kdl.push_back(to_jnt<R>(q));

    if (listed(opt.solvers, "cfik")) {
      CfikPeer<R> peer(kTolerance);
      rows.push_back({R::kLabel, seed_name, "cfik", run_cases<R>(cases, [&](int i, typename R::Q& q_out) {
                        const auto u = static_cast<std::size_t>(i);
                        peer.solve(seeds[u], cases.target[u], q_out);
                      })});
    }
    if (listed(opt.solvers, "kdl_nr_jl")) {
      KdlNrJl<R> nr(kTolerance / std::sqrt(6.0));
      KDL::JntArray out(static_cast<unsigned>(R::kDof));
      rows.push_back({R::kLabel, seed_name, "kdl_nr_jl", run_cases<R>(cases, [&](int i, typename R::Q& q_out) {
                        const auto u = static_cast<std::size_t>(i);
                        const auto deadline = Clock::now() + kTimeout;
                        nr.solve(seeds_kdl[u], X_kdl[u], out, deadline);
                        q_out = from_jnt<R>(out);
                      })});
    }
    if (listed(opt.solvers, "kdl_lma")) {
      KdlLma<R> lma(kTolerance, lma_maxiter);
      KDL::JntArray out(static_cast<unsigned>(R::kDof));
      rows.push_back({R::kLabel, seed_name, "kdl_lma", run_cases<R>(cases, [&](int i, typename R::Q& q_out) {
                        const auto u = static_cast<std::size_t>(i);
                        lma.solve(seeds_kdl[u], X_kdl[u], out);
                        q_out = from_jnt<R>(out);
                      })});
    }
  }
}

[[noreturn]] void usage(const std::string& why, int status = 2) {
  if (!why.empty()) std::fprintf(stderr, "cfik_ik_protocol: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: cfik_ik_protocol [--n N] [--csv] [--solvers cfik,kdl_nr_jl,kdl_lma] "
               "[--robots iiwa7,baxter_right]\n"
               "  N 1..%llu (default 10000); the lists: one or more of the names shown, comma-separated\n",
               static_cast<unsigned long long>(kMaxN));
  std::exit(status);
}

/// Every comma-separated item of `list` is one of `names`: empty when so, else the reason.
template <std::size_t K>
std::string check_list(const std::string& option, const std::string& list, const char* const (&names)[K]) {
  std::string valid;
  for (const char* n : names) valid += (valid.empty() ? "" : ", ") + std::string(n);
  for (const std::string& item : cfik::args::split_commas(list)) {
    bool known = false;
    for (const char* n : names) known = known || item == n;
    if (!known) return "unknown name '" + item + "' in " + option + " '" + list + "' (valid: " + valid + ")";
  }
  return {};
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv") {
      o.csv = true;
      continue;
    }
    if (a == "--help" || a == "-h") usage("", 0);
    if (a != "--n" && a != "--solvers" && a != "--robots") usage("unknown argument '" + a + "'");
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[i + 1];
    if (a == "--n") {
      std::uint64_t n = 0;
      if (!cfik::args::parse_count(v, 1, kMaxN, &n)) usage("bad value '" + v + "' for --n");
      o.n = static_cast<int>(n);
    } else if (a == "--solvers") {
      const std::string why = check_list(a, v, kSolverNames);
      if (!why.empty()) usage(why);
      o.solvers = v;
    } else if (a == "--robots") {
      const std::string why = check_list(a, v, kRobotNames);
      if (!why.empty()) usage(why);
      o.robots = v;
    }
    ++i;
  }
  return o;
}

}  // namespace
}  // namespace cfik::bench

int main(int argc, char** argv) {
  using namespace cfik::bench;
  const Options opt = parse(argc, argv);
  std::vector<Row> rows;
  run_robot<Iiwa7>(opt, rows);
  run_robot<BaxterRight>(opt, rows);
  for (const auto& r : rows)  // diagnostics on stderr: failures by cause
    std::fprintf(stderr, "# %s %s %s: %d accurate but later than 5 ms; %.0f not accurate\n", r.robot.c_str(),
                 r.seed.c_str(), r.solver.c_str(), r.stats.late,
                 opt.n * (100.0 - r.stats.rate_pct) / 100.0 - r.stats.late);
  if (opt.csv) {
    std::printf("robot,seed,solver,rate_pct,mean_us,median_us,max_us\n");
    for (const auto& r : rows)
      std::printf("%s,%s,%s,%.2f,%.2f,%.2f,%.2f\n", r.robot.c_str(), r.seed.c_str(), r.solver.c_str(),
                  r.stats.rate_pct, r.stats.mean_us, r.stats.median_us, r.stats.max_us);
  } else {
    std::printf("TRAC-IK protocol: N = %d per case, ||e||_2 <= 1e-5, 5 ms timeout, one thread\n\n", opt.n);
    std::printf("%-13s %-5s %-10s %9s %10s %10s %10s\n", "robot", "seed", "solver", "rate %", "mean us",
                "median us", "max us");
    for (const auto& r : rows)
      std::printf("%-13s %-5s %-10s %9.2f %10.2f %10.2f %10.2f\n", r.robot.c_str(), r.seed.c_str(),
                  r.solver.c_str(), r.stats.rate_pct, r.stats.mean_us, r.stats.median_us, r.stats.max_us);
  }
  return 0;
}
