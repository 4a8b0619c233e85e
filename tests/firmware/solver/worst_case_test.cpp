// The budget contract over the whole worst-case corpus (bench/worst_case/corpus.hpp): every
// adversarial, bound and normal call of iiwa7 and baxter_right (compact sets, double) stays
// within its fixed iteration budget and returns a safe output. Never a wall-clock assertion:
// the timing evidence is docs/timing.md (callgrind instruction counts), this is the bound.
//   solve: iterations <= max_iterations (1 + max_restarts), restarts <= max_restarts
//   track: iterations <= track_iterations + track_fallback_iterations (two passes), |q_cmd - q_now| <= vmax dt
//   both:  output finite and inside the position limits; invalid inputs (NaN / Inf in the
//          target, in q, in an obstacle; bad dt; q past a limit) return invalid_input with the
//          input made safe (every finite in-limit joint unchanged: q_cmd == q_now for track)
// Plus the corpus's own claims: the capacity cases are full, the neighbour-boundary cases
// straddle the region, a normal track step replayed alone gives the same command (no state
// between calls). And the same corpus in float (bench/worst_case/float_corpus.hpp: every input
// rounded to float, through the float solver), which has loops of its own (the box rounding).
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "corpus.hpp"
#include "float_corpus.hpp"

namespace {

namespace wc = cfik::bench::worst_case;
using cfik::bench::BaxterRight;
using cfik::bench::Iiwa7;

/// Under the sanitizers (about 300 times slower here): fewer normal steps, and without the
/// full-capacity bound case (1.5 min alone); every adversarial case and the empty-scene bound
/// case are kept. Under qemu-user (CFIK_TEST_EMULATED, the ARM-Linux cross builds, 30-90 times
/// slower; docs/cross.md): the same fewer normal steps, every bound case kept.
wc::CorpusSize test_size() {
  wc::CorpusSize n;
#if !defined(NDEBUG) || defined(CFIK_TEST_EMULATED)
  n.track_steps = 60;
  n.solves = 30;
#endif
#ifndef NDEBUG
  n.bound_capacity_full = false;
#endif
  return n;
}

/// Every call of the corpus, run once per arm (the tests below inspect the results).
template <class R>
struct Run {
  wc::Corpus<R> corpus;
  std::vector<cfik::SolveResult<double>> result;
  std::vector<typename R::Q> q_out;
  std::vector<std::array<int, 3>> counts;  // spheres, boxes, cylinders of the entry's scene

  static const Run& get() {
    static const Run run = make();
    return run;
  }

  static std::string label(const wc::Entry<R>& e) { return std::string(R::kLabel) + "/" + wc::to_string(e.entry) + "/" + e.name; }

 private:
  static Run make() {
    Run r;
    r.corpus = wc::make_corpus<R>(test_size());
    wc::SolverFor<R> solver;
    wc::SceneT scene;
    for (const auto& e : r.corpus.entries) {
      wc::prepare<R>(solver, e, scene);
      typename R::Q q_out = R::Q::Constant(std::numeric_limits<double>::quiet_NaN());
      r.result.push_back(wc::call<R>(solver, e, scene, q_out));
      r.q_out.push_back(q_out);
      r.counts.push_back({scene.sphere_count(), scene.box_count(), scene.cylinder_count()});
    }
    return r;
  }
};

/// The smallest singular value of the 6 x n end-effector Jacobian at q.
template <class R>
double smallest_singular_value(const typename R::Q& q) {
  typename R::Chain::template Frames<double> f;
  R::Chain::link_frames(q, f);
  Eigen::Matrix<double, 6, R::kDof> J;
  R::Chain::jacobian(f, J);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
}

template <class R>
class WorstCase : public ::testing::Test {};
using WorstCaseArms = ::testing::Types<Iiwa7, BaxterRight>;
TYPED_TEST_SUITE(WorstCase, WorstCaseArms);

TYPED_TEST(WorstCase, EveryCallStaysWithinItsIterationBudget) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& e = run.corpus.entries[i];
    const auto& r = run.result[i];
    const auto& p = e.params;
    if (e.entry == wc::EntryPoint::solve) {
      EXPECT_LE(r.iterations, p.max_iterations * (1 + p.max_restarts)) << Run<R>::label(e);
    } else {
      EXPECT_LE(r.iterations, p.track_iterations + p.track_fallback_iterations) << Run<R>::label(e) << " (status " << cfik::to_string(r.status) << ")";
      EXPECT_EQ(r.restarts, 0) << Run<R>::label(e);
    }
    EXPECT_GE(r.iterations, 0) << Run<R>::label(e);
    EXPECT_GE(r.restarts, 0) << Run<R>::label(e);
    EXPECT_LE(r.restarts, p.max_restarts) << Run<R>::label(e);
  }
}

TYPED_TEST(WorstCase, TheBoundCasesSpendTheWholeSolveBudget) {
  // With the stall restart off, an unreachable target uses every iteration of every attempt:
  // the bound is reached, not exceeded.
  using R = TypeParam;
  const auto& run = Run<R>::get();
  int bound_cases = 0;
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& e = run.corpus.entries[i];
    if (e.group != wc::Group::bound) continue;
    ++bound_cases;
    EXPECT_EQ(run.result[i].iterations, e.params.max_iterations * (1 + e.params.max_restarts)) << Run<R>::label(e);
    EXPECT_EQ(run.result[i].restarts, e.params.max_restarts) << Run<R>::label(e);
  }
  EXPECT_EQ(bound_cases, test_size().bound_capacity_full ? 2 : 1);
}

TYPED_TEST(WorstCase, EveryOutputIsFiniteAndInsideThePositionLimits) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& q = run.q_out[i];
    for (int j = 0; j < R::kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      ASSERT_TRUE(std::isfinite(q[j])) << Run<R>::label(run.corpus.entries[i]) << " joint " << j;
      EXPECT_GE(q[j], R::kQMin[u]) << Run<R>::label(run.corpus.entries[i]) << " joint " << j;
      EXPECT_LE(q[j], R::kQMax[u]) << Run<R>::label(run.corpus.entries[i]) << " joint " << j;
    }
  }
}

TYPED_TEST(WorstCase, EveryTrackOutputIsWithinVmaxDtOfQNow) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& e = run.corpus.entries[i];
    if (e.entry != wc::EntryPoint::track || e.expect_invalid) continue;
    for (int j = 0; j < R::kDof; ++j) {
      const double step_rad = std::abs(run.q_out[i][j] - e.q[j]);
      EXPECT_LE(step_rad, R::Chain::kVMax[static_cast<std::size_t>(j)] * e.dt_s + 1e-12)
          << Run<R>::label(e) << " joint " << j;
    }
  }
}

TYPED_TEST(WorstCase, InvalidInputsReturnInvalidInputWithTheInputMadeSafe) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  int invalid = 0;
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& e = run.corpus.entries[i];
    const auto& r = run.result[i];
    if (!e.expect_invalid) {
      EXPECT_NE(r.status, cfik::Status::invalid_input) << Run<R>::label(e);
      continue;
    }
    ++invalid;
    EXPECT_EQ(r.status, cfik::Status::invalid_input) << Run<R>::label(e);
    EXPECT_EQ(r.iterations, 0) << Run<R>::label(e);
    for (int j = 0; j < R::kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const bool usable = std::isfinite(e.q[j]) && e.q[j] >= R::kQMin[u] && e.q[j] <= R::kQMax[u];
      // q_cmd == q_now (track) and q_out == q_seed (solve) wherever the input is usable.
      if (usable) {
        EXPECT_EQ(run.q_out[i][j], e.q[j]) << Run<R>::label(e) << " joint " << j;
      }
    }
  }
  EXPECT_EQ(invalid, 14 * 2 + 3);  // 14 bad inputs x 2 entry points + 3 bad dt (track)
}

TYPED_TEST(WorstCase, NanObstaclesAreRefusedByTheSceneItself) {
  // Why the NaN-obstacle cases need PoisonedView: cfik::Scene never stores a NaN.
  using R = TypeParam;
  (void)sizeof(R);
  wc::SceneT scene;
  cfik::SphereObstacle<double> s;
  s.radius_m = 0.1;
  s.p_B.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(scene.add_sphere(s), cfik::AddResult::invalid_input);
  EXPECT_EQ(scene.sphere_count(), 0);
}

TYPED_TEST(WorstCase, CapacityCasesFillEveryCapacity) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  int full = 0;
  for (std::size_t i = 0; i < run.corpus.entries.size(); ++i) {
    const auto& e = run.corpus.entries[i];
    if (e.family != "capacity_full" && e.name != "bound_no_stall_unreachable_capacity_full") continue;
    ++full;
    EXPECT_EQ(run.counts[i][0], wc::SceneT::kMaxSpheres) << Run<R>::label(e);
    EXPECT_EQ(run.counts[i][1], wc::SceneT::kMaxBoxes) << Run<R>::label(e);
    EXPECT_EQ(run.counts[i][2], wc::SceneT::kMaxCylinders) << Run<R>::label(e);
    // One more of each kind is refused and leaves the scene full.
    wc::SceneT scene;
    wc::build_scene<R>(e, scene);
    cfik::SphereObstacle<double> s;
    s.radius_m = 0.1;
    EXPECT_EQ(scene.add_sphere(s), cfik::AddResult::capacity_exceeded);
    cfik::BoxObstacle<double> b;
    b.half_extents_m.setConstant(0.1);
    EXPECT_EQ(scene.add_box(b), cfik::AddResult::capacity_exceeded);
    cfik::CylinderObstacle<double> c;
    c.radius_m = c.half_length_m = 0.1;
    EXPECT_EQ(scene.add_cylinder(c), cfik::AddResult::capacity_exceeded);
    EXPECT_EQ(scene.sphere_count(), wc::SceneT::kMaxSpheres);
    // The bound case's spheres all move fast, so every sphere pair is inside the neighbour
    // region (surface gap <= max(nr_factor r_m, (|v| + the arm's speed bound) tau)) wherever the
    // arm goes: each gap at e.q is below |v| tau by more than any arm sphere can move (2.6 m,
    // twice the longer arm's reach). The static shapes' pairs only where the geometry allows.
    if (e.group == wc::Group::bound) {
      const auto p_BS = wc::detail::centres_of<R>(e.q);
      const double tau_s = e.params.tau_s;
      for (int k = 0; k < scene.sphere_count(); ++k) {
        const auto& o = scene.sphere(k);
        for (int m = 0; m < R::Compact::kSpheres; ++m) {
          const double gap = (o.p_B - p_BS.col(m)).norm() - o.radius_m - R::Compact::kRadius[static_cast<std::size_t>(m)];
          EXPECT_LT(gap, o.v_B.norm() * tau_s - 2.6) << Run<R>::label(e) << " sphere " << k << " arm sphere " << m;
        }
      }
    }
  }
  EXPECT_EQ(full, 2 * 5 + (test_size().bound_capacity_full ? 1 : 0));  // 5 cases x 2 entry points + bound
}

TYPED_TEST(WorstCase, NeighbourBoundaryCasesStraddleTheRegion) {
  // The *_at_q_* cases converge at iteration 0, so pairs_in_region is counted at the placed
  // configuration: the obstacle 1 um inside the region adds exactly one pair.
  using R = TypeParam;
  const auto& run = Run<R>::get();
  auto find = [&](wc::EntryPoint ep, const std::string& name) -> std::size_t {
    for (std::size_t i = 0; i < run.corpus.entries.size(); ++i)
      if (run.corpus.entries[i].entry == ep && run.corpus.entries[i].name == name) return i;
    ADD_FAILURE() << "no case " << name;
    return 0;
  };
  const std::pair<wc::EntryPoint, std::string> pairs[] = {{wc::EntryPoint::solve, "nr_static_boundary_at_q_"},
                                                          {wc::EntryPoint::track, "nr_speed_widened_boundary_at_q_"},
                                                          {wc::EntryPoint::solve, "nr_box_static_boundary_at_q_"},
                                                          {wc::EntryPoint::track, "nr_box_widened_boundary_at_q_"}};
  for (const auto& [ep, stem] : pairs) {
    const auto& in = run.result[find(ep, stem + "inside")];
    const auto& out = run.result[find(ep, stem + "outside")];
    EXPECT_EQ(in.status, cfik::Status::converged) << stem;
    EXPECT_EQ(in.iterations, 0) << stem;
    EXPECT_EQ(in.pairs_in_region, out.pairs_in_region + 1) << stem;
  }
}

TYPED_TEST(WorstCase, SingularCasesAreSingular) {
  // The Jacobian at every singular case's q loses rank: its smallest singular value (an SVD of
  // the generated Jacobian, which tests/model_gen checks against finite differences) is below
  // 1e-9, where a generic posture has about 0.1 to 0.2.
  using R = TypeParam;
  const auto& run = Run<R>::get();
  int cases = 0;
  for (const auto& e : run.corpus.entries) {
    if (e.family != "singular") continue;
    ++cases;
    EXPECT_LT(smallest_singular_value<R>(e.q), 1e-9) << Run<R>::label(e);
  }
  EXPECT_EQ(cases, 2 * 6);  // 6 cases x 2 entry points
  EXPECT_GT(smallest_singular_value<R>(wc::ArmSetup<R>::working_posture()), 0.05);  // the check can fail
}

TYPED_TEST(WorstCase, NormalTrackStepsAreStatelessOnReplay) {
  // A statelessness / replay check, not a reference check: the corpus records the normal track
  // sequence at test time with this same solver (bench/worst_case/corpus.hpp, make_corpus: q_now
  // of step k+1 = the command of step k, from one solver in closed loop), and here every step is
  // replayed alone on another solver. Equal commands show that a cold track call depends only on
  // its inputs (no state carried between calls); they say nothing about whether the commands are
  // right, which the other tests judge.
  using R = TypeParam;
  const auto& run = Run<R>::get();
  const auto& es = run.corpus.entries;
  int steps = 0;
  for (std::size_t i = 0; i + 1 < es.size(); ++i) {
    if (es[i].family != "normal" || es[i].entry != wc::EntryPoint::track) continue;
    if (es[i + 1].family != "normal" || es[i + 1].entry != wc::EntryPoint::track) continue;
    ++steps;
    EXPECT_EQ(run.q_out[i], es[i + 1].q) << Run<R>::label(es[i]);
    EXPECT_NE(run.result[i].status, cfik::Status::hold) << Run<R>::label(es[i]);
  }
  EXPECT_EQ(steps, test_size().track_steps - 1);
}

TYPED_TEST(WorstCase, TheCorpusCoversEveryFamilyForBothEntryPoints) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  std::set<std::string> names;
  std::set<std::pair<std::string, int>> seen;
  for (const auto& e : run.corpus.entries) {
    EXPECT_TRUE(names.insert(std::string(wc::to_string(e.entry)) + "/" + e.name).second) << "duplicate " << e.name;
    seen.insert({e.family, static_cast<int>(e.entry)});
  }
  for (const char* f : {"unreachable", "singular", "limits", "capacity_full", "overlap", "neighbour_boundary",
                        "fast_obstacle", "invalid", "normal"}) {
    EXPECT_TRUE(seen.count({f, static_cast<int>(wc::EntryPoint::solve)})) << f;
    EXPECT_TRUE(seen.count({f, static_cast<int>(wc::EntryPoint::track)})) << f;
  }
}

// The float build has loops the double corpus never reaches (the velocity box's inward rounding
// stepped ~8e8 times in one call before 2026-12-24). Every entry again, rounded to float: the
// budgets, finite outputs inside the model's limits, track outputs within vmax dt of the
// (float) q_now, invalid inputs refused with the input kept. Checked here rule by rule, and
// float_corpus.hpp's contract (what cfik_worst_case --scalar float reports) must agree.
TYPED_TEST(WorstCase, EveryFloatCallKeepsTheContract) {
  using R = TypeParam;
  const auto& run = Run<R>::get();
  static wc::SolverForF<R> solver;
  static wc::SceneT scene_d;
  static wc::SceneF scene_f;
  int calls = 0, invalid = 0, bound = 0;
  for (const auto& e : run.corpus.entries) {
    int refused = -1;
    const wc::FloatEntry<R> f = wc::prepare_f<R>(solver, e, scene_d, scene_f, &refused);
    EXPECT_EQ(refused, 0) << Run<R>::label(e) << ": the float scene refused an entry";
    wc::QF<R> q_out = wc::QF<R>::Constant(std::numeric_limits<float>::quiet_NaN());
    const cfik::SolveResult<float> r = wc::call_f<R>(solver, e, f, scene_f, q_out);
    ++calls;
    const auto& p = f.params;
    const std::string at = Run<R>::label(e) + " (float, " + cfik::to_string(r.status) + ")";
    if (e.entry == wc::EntryPoint::solve) {
      EXPECT_LE(r.iterations, p.max_iterations * (1 + p.max_restarts)) << at;
    } else {
      EXPECT_LE(r.iterations, p.track_iterations + p.track_fallback_iterations) << at;
    }
    EXPECT_LE(r.restarts, p.max_restarts) << at;
    if (e.group == wc::Group::bound) {
      ++bound;
      EXPECT_EQ(r.iterations, p.max_iterations * (1 + p.max_restarts)) << at << ": the bound case must spend the whole budget";
    }
    EXPECT_EQ(r.status == cfik::Status::invalid_input, e.expect_invalid) << at;
    invalid += e.expect_invalid;
    for (int j = 0; j < R::kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double q = static_cast<double>(q_out[j]);
      const double q_in = static_cast<double>(f.q[j]);
      ASSERT_TRUE(std::isfinite(q)) << at << " joint " << j;
      EXPECT_GE(q, R::kQMin[u]) << at << " joint " << j;
      EXPECT_LE(q, R::kQMax[u]) << at << " joint " << j;
      const bool usable = std::isfinite(q_in) && q_in >= R::kQMin[u] && q_in <= R::kQMax[u];
      if (e.expect_invalid && usable) {
        EXPECT_EQ(q_out[j], f.q[j]) << at << " joint " << j;
      }
      if (!e.expect_invalid && e.entry == wc::EntryPoint::track) {
        EXPECT_LE(std::abs(q - q_in), R::Chain::kVMax[u] * static_cast<double>(f.dt_s)) << at << " joint " << j;
      }
    }
    EXPECT_EQ(wc::contract_violation_f<R>(e, f, r, q_out), "") << at;
  }
  EXPECT_EQ(calls, static_cast<int>(run.corpus.entries.size()));
  EXPECT_GT(invalid, 0);
  EXPECT_EQ(bound, test_size().bound_capacity_full ? 2 : 1);
}

}  // namespace
