// The worst-case timing corpus ("worst-case timing evidence"): every kind of step the solver
// can be asked to do, adversarial ones and normal ones, for iiwa7 and baxter_right (compact
// sphere sets, double). Each entry is self-contained (entry point, seed / current q, target,
// dt, parameters, a scene builder), so a runner can replay any single call: cfik_worst_case
// (instruction counts under callgrind), cfik_bench_worst_case (host time) and
// tests/firmware/solver/worst_case_test.cpp (the budget contract) all run this same list.
//
// Case names encode the group, so that a label "<arm>/<entry point>/<case>" alone tells it:
//   normal_*  normal steps: a 1 kHz track sequence following a moving target while a person
//             walks past, and solve calls on random reachable targets from the mid seed;
//   bound_*   solve with the stall restart switched off, so every attempt spends its whole
//             max_iterations budget: the configured bound itself (max_iterations x
//             (1 + max_restarts) iterations) on an empty and on a full scene;
//   anything else: the adversarial corpus, with the shipped default parameters.
//
// Real-time safe: no, for everything here that builds inputs (std::vector, std::string,
// std::function, random draws); yes for the measured part, PoisonedView and call() (noexcept,
// no allocation), which say so where they are declared.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cases.hpp"      // bench/ik_protocol: make_cases (random reachable targets, mid seeds)
#include "rng.hpp"        // bench/ik_protocol: the fixed-seed xoshiro256**
#include "robots.hpp"     // bench/ik_protocol: the Iiwa7 / BaxterRight traits
#include "scenarios.hpp"  // bench/track: the walking person (fill_scene) and Baxter's posture
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"

namespace cfik::bench::worst_case {

/// The scene type of every entry: the default capacities (128 spheres, 16 boxes, 16 cylinders),
/// which the capacity_full cases fill exactly.
using SceneT = cfik::Scene<double>;

enum class EntryPoint : std::uint8_t { solve, track };
inline const char* to_string(EntryPoint e) noexcept { return e == EntryPoint::solve ? "solve" : "track"; }

enum class Group : std::uint8_t { adversarial, normal, bound };
inline const char* to_string(Group g) noexcept {
  return g == Group::normal ? "normal" : (g == Group::bound ? "bound" : "adversarial");
}

/// A non-finite obstacle field. cfik::Scene refuses such entries at add time (AddResult::
/// invalid_input), so a scene holding one can only come from another scene type (the solver's
/// scene parameter is duck-typed): PoisonedView below replaces entry 0 of one kind.
enum class Poison : std::uint8_t { none, sphere_p, sphere_v, sphere_r, box_p, box_R, cylinder_p, cylinder_r };

/// The 1 kHz control period of the product loop: dt of every track entry.
inline constexpr double kDt_s = 1e-3;
/// The speed of the fast_obstacle cases (m/s): a thrown object, well above a person's 1-2 m/s.
inline constexpr double kFastObstacle_mps = 10.0;

template <class R>
struct Entry {
  using Q = typename R::Q;
  std::string name;    ///< unique per arm and entry point; its prefix gives the group (see top)
  std::string family;  ///< the case family (one Google Benchmark per arm x entry x family)
  Group group = Group::adversarial;
  EntryPoint entry = EntryPoint::solve;
  Q q = Q::Zero();  ///< solve: q_seed; track: q_now
  Target<double> target{};
  double dt_s = kDt_s;  ///< track only
  SolverParams<double> params{};
  std::function<void(SceneT&)> build_scene;  ///< fills a cleared scene (frame B)
  Poison poison = Poison::none;
  bool expect_invalid = false;  ///< the contract says Status::invalid_input
};

template <class R>
struct Corpus {
  std::string arm;
  std::vector<Entry<R>> entries;
};

/// How many normal steps, and whether the most expensive call is in (the full-capacity bound
/// case: 6,100 iterations over 1,120 pairs each). The test under sanitizers asks for less.
struct CorpusSize {
  int track_steps = 500;
  int solves = 200;
  bool bound_capacity_full = true;
};

// ---------------------------------------------------------------------------------------------
// The scene view that hands a NaN to the solver (see Poison). Every member is real-time safe
// (copies of one entry each, no allocation).

/// S: the scalar of the inner scene (the float runs of float_corpus.hpp use it too).
template <class Inner, typename S = double>
class PoisonedView {
 public:
  PoisonedView(const Inner& inner, Poison poison) noexcept : inner_(inner), poison_(poison) {
    const S nan = std::numeric_limits<S>::quiet_NaN();
    if (inner.sphere_count() > 0) sphere_ = inner.sphere(0);
    if (inner.box_count() > 0) box_ = inner.box(0);
    if (inner.cylinder_count() > 0) cylinder_ = inner.cylinder(0);
    switch (poison) {
      case Poison::sphere_p: sphere_.p_B.x() = nan; break;
      case Poison::sphere_v: sphere_.v_B.y() = nan; break;
      case Poison::sphere_r: sphere_.radius_m = nan; break;
      case Poison::box_p: box_.X_BO.p.z() = nan; break;
      case Poison::box_R: box_.X_BO.R(1, 1) = nan; break;
      case Poison::cylinder_p: cylinder_.X_BO.p.x() = nan; break;
      case Poison::cylinder_r: cylinder_.radius_m = nan; break;
      case Poison::none: break;
    }
  }
  int sphere_count() const noexcept { return inner_.sphere_count(); }
  int box_count() const noexcept { return inner_.box_count(); }
  int cylinder_count() const noexcept { return inner_.cylinder_count(); }
  const SphereObstacle<S>& sphere(int i) const noexcept {
    const bool p = poison_ == Poison::sphere_p || poison_ == Poison::sphere_v || poison_ == Poison::sphere_r;
    return (i == 0 && p) ? sphere_ : inner_.sphere(i);
  }
  const BoxObstacle<S>& box(int i) const noexcept {
    const bool p = poison_ == Poison::box_p || poison_ == Poison::box_R;
    return (i == 0 && p) ? box_ : inner_.box(i);
  }
  const CylinderObstacle<S>& cylinder(int i) const noexcept {
    const bool p = poison_ == Poison::cylinder_p || poison_ == Poison::cylinder_r;
    return (i == 0 && p) ? cylinder_ : inner_.cylinder(i);
  }

 private:
  const Inner& inner_;
  Poison poison_;
  SphereObstacle<S> sphere_{};
  BoxObstacle<S> box_{};
  CylinderObstacle<S> cylinder_{};
};

/// The entry's scene, from empty. Real-time safe: no (it runs the entry's std::function).
template <class R>
void build_scene(const Entry<R>& e, SceneT& scene) {
  scene.clear();
  if (e.build_scene) e.build_scene(scene);
}

/// Prepares a call outside any measurement: the entry's parameters and its scene. Real-time
/// safe: no (as build_scene).
template <class R, class SolverT>
void prepare(SolverT& solver, const Entry<R>& e, SceneT& scene) {
  solver.set_params(e.params);
  build_scene<R>(e, scene);
}

/// One solver call of an entry point on the given inputs, of any scalar S, the scene seen
/// through a PoisonedView when `poison` says so: what call() and float_corpus.hpp's call_f() run.
/// Real-time safe: yes (as Solver::solve / track).
template <typename S, class SolverT, class SceneV, class QIn, class QOut>
SolveResult<S> call_inputs(SolverT& solver, EntryPoint entry, Poison poison, const Target<S>& target, const QIn& q, S dt_s,
                           const SceneV& scene, QOut& q_out) noexcept {
  if (poison == Poison::none) {
    return entry == EntryPoint::solve ? solver.solve(target, q, scene, q_out) : solver.track(target, q, scene, dt_s, q_out);
  }
  const PoisonedView<SceneV, S> view(scene, poison);
  return entry == EntryPoint::solve ? solver.solve(target, q, view, q_out) : solver.track(target, q, view, dt_s, q_out);
}

/// Exactly one solver call of the entry (what the callgrind window and the timers wrap).
/// Real-time safe: yes (as Solver::solve / track).
template <class R, class SolverT>
SolveResult<double> call(SolverT& solver, const Entry<R>& e, const SceneT& scene, typename R::Q& q_out) noexcept {
  return call_inputs<double>(solver, e.entry, e.poison, e.target, e.q, e.dt_s, scene, q_out);
}

template <class R>
using SolverFor = cfik::Solver<typename R::Chain, typename R::Compact, double>;

/// The contract of one call of the entry on the inputs it ran with (the entry's own, or rounded
/// to S): empty when it holds, else the first broken rule. Iteration budgets; output finite and
/// inside the position limits; track output within vmax dt (+ vmax_slack_rad) of q_in; invalid
/// inputs: invalid_input and the input made safe (every finite in-limit joint unchanged).
/// Positions are compared in double with the model's limits. Real-time safe: no.
template <class R, typename S, class QIn, class QOut>
std::string contract_violation_of(const Entry<R>& e, const SolverParams<S>& p, const QIn& q_in, double dt_s,
                                  const SolveResult<S>& r, const QOut& q_out, double vmax_slack_rad) {
  if (e.entry == EntryPoint::solve && r.iterations > p.max_iterations * (1 + p.max_restarts)) return "solve iterations over budget";
  if (e.entry == EntryPoint::track && r.iterations > p.track_iterations + p.track_fallback_iterations) return "track iterations over budget";
  if (r.restarts > p.max_restarts) return "restarts over budget";
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const double q = static_cast<double>(q_out[j]);
    if (!std::isfinite(q)) return "output not finite";
    if (q < R::kQMin[u] || q > R::kQMax[u]) return "output outside the position limits";
  }
  if (e.expect_invalid != (r.status == Status::invalid_input)) return e.expect_invalid ? "not invalid_input" : "unexpected invalid_input";
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const double q0 = static_cast<double>(q_in[j]);
    const bool usable = std::isfinite(q0) && q0 >= R::kQMin[u] && q0 <= R::kQMax[u];
    if (e.expect_invalid && usable && q_out[j] != q_in[j]) return "invalid input: output is not the input";
    if (!e.expect_invalid && e.entry == EntryPoint::track &&
        std::abs(static_cast<double>(q_out[j]) - q0) > R::Chain::kVMax[u] * dt_s + vmax_slack_rad)
      return "track output beyond vmax dt";
  }
  return {};
}

/// The contract of one call of the entry as it is (double; 1e-12 rad of slack on vmax dt).
template <class R>
std::string contract_violation(const Entry<R>& e, const SolveResult<double>& r, const typename R::Q& q_out) {
  return contract_violation_of<R>(e, e.params, e.q, e.dt_s, r, q_out, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Geometry helpers (frame B).

namespace detail {

template <class R>
using Centres = Eigen::Matrix<double, 3, R::Compact::kSpheres>;
template <class R>
using Frames = typename R::Chain::template Frames<double>;

template <class R>
Target<double> target_of(const typename R::Q& q) {
  Eigen::Matrix4d X_BE;
  R::fk(q, X_BE);
  Target<double> t;
  t.X_BT.R = X_BE.topLeftCorner<3, 3>();
  t.X_BT.p = X_BE.topRightCorner<3, 1>();
  return t;
}

template <class R>
Centres<R> centres_of(const typename R::Q& q, Frames<R>* frames_out = nullptr) {
  Frames<R> f;
  R::Chain::link_frames(q, f);
  Centres<R> p_BS;
  R::Compact::centres(f, p_BS);
  if (frames_out) *frames_out = f;
  return p_BS;
}

template <class R>
typename R::Q mid_q() {
  typename R::Q q;
  for (int j = 0; j < R::kDof; ++j) q[j] = 0.5 * (R::kQMin[std::size_t(j)] + R::kQMax[std::size_t(j)]);
  return q;
}

/// Joint j at its lower (false) or upper (true) limit, per the bit pattern.
template <class R>
typename R::Q corner_q(unsigned upper_bits) {
  typename R::Q q;
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    q[j] = (upper_bits >> j) & 1u ? R::kQMax[u] : R::kQMin[u];
  }
  return q;
}

/// Moves q toward the middle of the limits by step_rad per joint (stays inside).
template <class R>
typename R::Q inward(typename R::Q q, double step_rad) {
  const typename R::Q m = mid_q<R>();
  for (int j = 0; j < R::kDof; ++j) q[j] += q[j] > m[j] ? -step_rad : (q[j] < m[j] ? step_rad : 0.0);
  return q;
}

/// A unit vector perpendicular to u.
inline Vec3<double> perpendicular(const Vec3<double>& u) {
  const Vec3<double> a = std::abs(u.x()) < 0.9 ? Vec3<double>::UnitX() : Vec3<double>::UnitY();
  return u.cross(a).normalized();
}

/// The direction pointing away from the arm at sphere m: from the mean of the other centres
/// through centre m (an obstacle placed along it is farther from every other sphere).
template <class R>
Vec3<double> away_from_arm(const Centres<R>& p_BS, int m) {
  Vec3<double> mean = Vec3<double>::Zero();
  for (int k = 0; k < R::Compact::kSpheres; ++k)
    if (k != m) mean += p_BS.col(k);
  mean /= double(R::Compact::kSpheres - 1);
  const Vec3<double> d = p_BS.col(m) - mean;
  return d.norm() > 1e-9 ? Vec3<double>(d.normalized()) : Vec3<double>(Vec3<double>::UnitX());
}

/// The speed bound track uses for sphere m's neighbour region at q_now (the same formula as
/// SolverBase::sphere_speed_bounds: sum over the joints before the sphere's link of its
/// distance to the joint axis point times vmax_j), in m/s.
template <class R>
double track_speed_bound(const typename R::Q& q_now, int m) {
  Frames<R> f;
  const Centres<R> p_BS = centres_of<R>(q_now, &f);
  const int link = R::Compact::kLink[static_cast<std::size_t>(m)];
  double b = 0.0;
  for (int j = 0; j < link && j < R::kDof; ++j)
    b += (p_BS.col(m) - f.p_BJ[static_cast<std::size_t>(j)]).norm() * R::Chain::kVMax[static_cast<std::size_t>(j)];
  return b;
}

/// The farthest |p_BE| over random configurations (m): a reach estimate from below.
template <class R>
double sampled_reach_m(int samples) {
  Rng rng(0x5EAC4ull);
  double best = 0.0;
  for (int i = 0; i < samples; ++i) {
    const typename R::Q q = random_q<R>(rng);
    Eigen::Matrix4d X;
    R::fk(q, X);
    best = std::max(best, X.topRightCorner<3, 1>().norm());
  }
  return best;
}

inline Mat3<double> random_rotation(Rng& rng) {
  Eigen::Quaterniond qr(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  if (qr.norm() < 1e-3) qr = Eigen::Quaterniond::Identity();
  return qr.normalized().toRotationMatrix();
}

inline Vec3<double> random_unit(Rng& rng) {
  for (;;) {
    const Vec3<double> v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double n = v.norm();
    if (n > 1e-3 && n <= 1.0) return v / n;
  }
}

inline SphereObstacle<double> sphere(const Vec3<double>& p_B, double r_m, const Vec3<double>& v_B = Vec3<double>::Zero()) {
  SphereObstacle<double> s;
  s.p_B = p_B;
  s.radius_m = r_m;
  s.v_B = v_B;
  return s;
}

/// Every capacity of the scene filled (128 spheres, 16 boxes, 16 cylinders) around the arm at
/// q. `clear`: every obstacle at a surface gap in [5 cm, nr_factor r_m] from some arm sphere
/// (inside its static neighbour region, so every pair is evaluated) and >= 5 cm from every arm
/// sphere, the moving spheres receding from their nearest arm sphere (no overlap, few active
/// pairs; a receding sphere can still approach another arm sphere, so "clear" is geometric,
/// not psi <= 0); otherwise placed at gaps in [-r, 0.3 m], many overlapping the arm, moving
/// in random directions. Half the spheres move at 0.5 m/s (people, other arms), boxes and
/// cylinders are static. `all_fast` (the bound case): every sphere moves, at 3 m/s, which widens
/// its neighbour region to at least (3 m/s) tau = 6 m, so every sphere pair is evaluated. The
/// static shapes' pairs are only as many as the geometry allows: a box or cylinder within
/// nr_factor r_m of one arm sphere is beyond that of most others.
template <class R>
void fill_capacity(const typename R::Q& q, bool clear, std::uint64_t seed, SceneT& scene, bool all_fast = false) {
  Rng rng(seed);
  const Centres<R> p_BS = centres_of<R>(q);
  constexpr int M = R::Compact::kSpheres;
  const double nr = SolverParams<double>{}.nr_factor;
  // A centre for an obstacle of bounding radius r_obs: near arm sphere m, and (clear) not
  // nearer than 5 cm to any arm sphere.
  auto place = [&](double r_obs) {
    for (int attempt = 0;; ++attempt) {
      const int m = static_cast<int>(rng.uniform(0, M)) % M;
      const double r_m = R::Compact::kRadius[static_cast<std::size_t>(m)];
      const double gap = clear ? rng.uniform(0.05, std::max(0.06, nr * r_m)) : rng.uniform(-r_obs, 0.3);
      const Vec3<double> p = p_BS.col(m) + random_unit(rng) * (r_m + r_obs + gap);
      if (!clear || attempt > 1000) return p;
      bool ok = true;
      for (int k = 0; k < M && ok; ++k)
        ok = (p - p_BS.col(k)).norm() - R::Compact::kRadius[static_cast<std::size_t>(k)] - r_obs >= 0.05;
      if (ok) return p;
    }
  };
  for (int i = 0; i < SceneT::kMaxSpheres; ++i) {
    const double r = rng.uniform(0.03, 0.1);
    const Vec3<double> p = place(r);
    Vec3<double> v = Vec3<double>::Zero();
    if (all_fast || i % 2) {
      int nearest = 0;
      for (int k = 1; k < M; ++k)
        if ((p - p_BS.col(k)).norm() < (p - p_BS.col(nearest)).norm()) nearest = k;
      v = (all_fast ? 3.0 : 0.5) * (clear ? Vec3<double>((p - p_BS.col(nearest)).normalized()) : random_unit(rng));
    }
    scene.add_sphere(sphere(p, r, v));
  }
  for (int i = 0; i < SceneT::kMaxBoxes; ++i) {
    BoxObstacle<double> b;
    b.half_extents_m = Vec3<double>(rng.uniform(0.02, 0.08), rng.uniform(0.02, 0.08), rng.uniform(0.02, 0.08));
    b.X_BO.R = random_rotation(rng);
    b.X_BO.p = place(b.half_extents_m.norm());
    scene.add_box(b);
  }
  for (int i = 0; i < SceneT::kMaxCylinders; ++i) {
    CylinderObstacle<double> c;
    c.radius_m = rng.uniform(0.02, 0.06);
    c.half_length_m = rng.uniform(0.05, 0.15);
    c.X_BO.R = random_rotation(rng);
    c.X_BO.p = place(std::hypot(c.radius_m, c.half_length_m));
    scene.add_cylinder(c);
  }
}

/// The moving target of the normal track sequence: the end-effector pose of the working posture,
/// its position moved on a circle of radius 8 cm in the y-z plane at 0.2 m/s, orientation fixed
/// (bench/track's MovingTarget, for any arm).
template <class R>
Target<double> circle_target(const typename R::Q& q_work, double t_s) {
  constexpr double kRadius_m = 0.08, kSpeed_mps = 0.2;
  Target<double> x = target_of<R>(q_work);
  const double a = kSpeed_mps / kRadius_m * t_s;
  x.X_BT.p += kRadius_m * Vec3<double>(0.0, std::cos(a) - 1.0, std::sin(a));
  return x;
}

/// When the walking person (fill_scene, human_detailed) comes closest to the arm at q (s).
template <class R>
double closest_approach_s(const typename R::Q& q, double walk_x) {
  const Centres<R> p_BS = centres_of<R>(q);
  SceneT s;
  double best_gap = std::numeric_limits<double>::infinity(), best_t = 0.0;
  const double period_s = (track::kWalkY1 - track::kWalkY0) / track::kWalkSpeed;
  for (double t = 0.0; t < period_s; t += 0.005) {
    track::fill_scene(track::Obstacles::human_detailed, walk_x, t, s);
    for (int i = 0; i < s.sphere_count(); ++i)
      for (int m = 0; m < R::Compact::kSpheres; ++m) {
        const double g = (s.sphere(i).p_B - p_BS.col(m)).norm() - s.sphere(i).radius_m -
                         R::Compact::kRadius[static_cast<std::size_t>(m)];
        if (g < best_gap) {
          best_gap = g;
          best_t = t;
        }
      }
  }
  return best_t;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Per-arm set-up: a working posture inside every limit, the person's walking line, and two
// postures where the 6 x n Jacobian loses rank (its smallest singular value is below 1e-9,
// which worst_case_test checks with an SVD): stretched_posture() and wrist_posture().

template <class R>
struct ArmSetup;

template <>
struct ArmSetup<Iiwa7> {
  /// Hand in front of the base at about (0.65, 0, 0.42) m, elbow up.
  static Iiwa7::Q working_posture() {
    Iiwa7::Q q;
    q << 0.0, 0.6, 0.0, -1.3, 0.0, 0.9, 0.0;
    return q;
  }
  /// The iiwa stands on a 0.93 m table (fill_scene's floor at z = -0.93 in B); walking 1.10 m in
  /// front of the base leaves about 10 cm between the person's spheres and the arm's.
  static constexpr double kWalkX_m = 1.10;
  /// q = 0: the arm straight up, every pitch joint at 0 and the roll axes on one line (rank 3).
  static Iiwa7::Q stretched_posture() { return Iiwa7::Q::Zero(); }
  /// The working posture with joints 2 and 6 (indices 1 and 5) at 0: the axes of joints 1 and 3,
  /// and of 5 and 7, coincide (rank 5). One aligned pair alone leaves the 7-joint arm full rank.
  static Iiwa7::Q wrist_posture() {
    Iiwa7::Q q = working_posture();
    q[1] = 0.0;
    q[5] = 0.0;
    return q;
  }
};

template <>
struct ArmSetup<BaxterRight> {
  static BaxterRight::Q working_posture() { return track::working_posture(); }
  static constexpr double kWalkX_m = track::kWalkPass;  // bench/track's "pass" line
  // Baxter's link offsets (0.069 m at the shoulder and the elbow, 0.01 m at the wrist) keep q = 0
  // and "joint 6 at 0" full rank (smallest singular values 0.024 and 0.15). These two postures
  // were found by minimising the smallest singular value over two joints from the working
  // posture (coordinate descent to 1e-16, 2026-12-18); the values are the minimisers.
  /// The elbow (e1, index 3) stretched so that shoulder, elbow and wrist line up, and the wrist
  /// (w1, index 5) at the angle that lines up the offset wrist: the arm loses the direction along
  /// itself (rank 5).
  static BaxterRight::Q stretched_posture() {
    BaxterRight::Q q = working_posture();
    q[3] = 0.1908409579579321;
    q[5] = 0.013705209332988563;
    return q;
  }
  /// The wrist (w0 = index 4, w1 = index 5) where the axes of w0 and w2 line up (rank 5).
  static BaxterRight::Q wrist_posture() {
    BaxterRight::Q q = working_posture();
    q[4] = 1.5934583552033579;
    q[5] = 0.02670968049441122;
    return q;
  }
};

// ---------------------------------------------------------------------------------------------

template <class R>
class Builder {
 public:
  using Q = typename R::Q;
  using E = Entry<R>;

  explicit Builder(Corpus<R>& c) : c_(c) {}

  /// One entry per entry point in `which` (solve uses q as the seed, track as q_now).
  void add(const std::string& family, const std::string& name, const Q& q, const Target<double>& target,
           std::function<void(SceneT&)> scene = {}, bool solve = true, bool track = true) {
    for (int k = 0; k < 2; ++k) {
      if ((k == 0 && !solve) || (k == 1 && !track)) continue;
      E e;
      e.name = name;
      e.family = family;
      e.entry = k == 0 ? EntryPoint::solve : EntryPoint::track;
      e.q = q;
      e.target = target;
      e.build_scene = scene;
      c_.entries.push_back(std::move(e));
    }
  }
  E& last() { return c_.entries.back(); }

 private:
  Corpus<R>& c_;
};

/// The whole corpus of one arm. Deterministic (fixed seeds). The normal track sequence is
/// recorded once in closed loop (q_now of step k = the command of step k - 1, as on a loopback
/// bus), so each of its steps can be replayed alone and gives the same command again.
template <class R>
Corpus<R> make_corpus(const CorpusSize& size = CorpusSize{}) {
  using Q = typename R::Q;
  using namespace detail;
  Corpus<R> c;
  c.arm = R::kLabel;
  Builder<R> b(c);
  const Q q_work = ArmSetup<R>::working_posture();
  const Q q_mid = mid_q<R>();
  const Target<double> x_work = target_of<R>(q_work);
  const SolverParams<double> defaults{};
  const auto none = std::function<void(SceneT&)>{};

  // --- unreachable targets (far outside the reach) -------------------------------------------
  {
    const double reach_m = sampled_reach_m<R>(5000);
    Target<double> far = x_work;
    far.X_BT.p = Vec3<double>(10.0, 0.0, 0.0);
    b.add("unreachable", "unreachable_10m_x", q_work, far);
    far.X_BT.p = Vec3<double>(0.0, 0.0, 10.0);
    b.add("unreachable", "unreachable_10m_up_from_q0", Q::Zero(), far);  // straight arm, straight at it
    Target<double> beyond = x_work;
    beyond.X_BT.p = (reach_m + 0.10) * x_work.X_BT.p.normalized();
    b.add("unreachable", "unreachable_just_beyond_reach", q_work, beyond);
    Target<double> pos_only = far;
    pos_only.mode = TaskMode::position;
    b.add("unreachable", "unreachable_10m_position_mode", q_mid, pos_only);
    // The target inside the base: reachable neither in position nor (with this rotation) at all.
    Target<double> inside = x_work;
    inside.X_BT.p = Vec3<double>::Zero();
    b.add("unreachable", "unreachable_at_base_origin", q_work, inside);
  }

  // --- singular configurations --------------------------------------------------------------
  {
    const Q qs = ArmSetup<R>::stretched_posture();
    Frames<R> f;
    centres_of<R>(qs, &f);
    const Target<double> xs = target_of<R>(qs);
    const Vec3<double> u = (xs.X_BT.p - f.p_BJ[1]).normalized();  // shoulder -> hand
    b.add("singular", "singular_stretched_at_target", qs, xs);
    Target<double> t = xs;
    t.X_BT.p -= 0.05 * u;  // along the stretched arm: the direction the Jacobian loses
    b.add("singular", "singular_stretched_pull_along_arm", qs, t);
    // For iiwa7 the two below are just out of reach (the straight arm is the longest one: a 5 cm
    // shift or a tilt at the same height needs a longer arm); the solver must still end.
    t = xs;
    t.X_BT.p += 0.05 * perpendicular(u);
    b.add("singular", "singular_stretched_lateral_5cm", qs, t);
    t = xs;
    t.X_BT.R = Eigen::AngleAxisd(0.3, perpendicular(u)).toRotationMatrix() * xs.X_BT.R;
    b.add("singular", "singular_stretched_tilt_0p3rad", qs, t);
    const Q qw = ArmSetup<R>::wrist_posture();
    const Target<double> xw = target_of<R>(qw);
    t = xw;
    t.X_BT.R = xw.X_BT.R * Eigen::AngleAxisd(0.2, Vec3<double>::UnitX()).toRotationMatrix();
    b.add("singular", "singular_wrist_rotate_0p2rad", qw, t);
    t = xw;
    t.X_BT.p += Vec3<double>(0.0, 0.03, 0.0);
    b.add("singular", "singular_wrist_shift_3cm", qw, t);
  }

  // --- targets at joint-limit corners (FK of q at the limits) ---------------------------------
  {
    const unsigned all = (1u << R::kDof) - 1u;
    // Bit j set: joint j on its upper limit. Baxter's roll joints (0, 2, 4, 6) have symmetric
    // limits around a zero middle, so flipping all of them only mirrors the problem: the mixed
    // patterns differ in the pitch joints too.
    const std::pair<const char*, unsigned> corners[] = {
        {"all_min", 0u}, {"all_max", all}, {"mixed_0x33", 0x33u & all}, {"mixed_0x4c", 0x4Cu & all}, {"mixed_0x55", 0x55u & all}};
    for (const auto& [label, bits] : corners) {
      const Q qc = corner_q<R>(bits);
      const Target<double> xc = target_of<R>(qc);
      b.add("limits", std::string("limits_corner_") + label + "_from_mid", q_mid, xc, none, true, false);
      // track: one step from 0.05 rad inside the corner; the solution lies on every limit.
      b.add("limits", std::string("limits_corner_") + label + "_from_near", inward<R>(qc, 0.05), xc, none, false, true);
    }
    // Seed / current q exactly on every upper limit, target elsewhere (the box is one-sided).
    b.add("limits", "limits_q_on_all_max_target_work", corner_q<R>(all), x_work);
    // On the corner, target pushed further out: every joint wants past its limit.
    Target<double> t = target_of<R>(corner_q<R>(all));
    t.X_BT.p *= 1.2;
    b.add("limits", "limits_q_on_all_max_target_beyond", corner_q<R>(all), t);
  }

  // --- every scene capacity full ---------------------------------------------------------------
  {
    const Target<double> x_near = target_of<R>(inward<R>(q_work, 0.1));
    b.add("capacity_full", "capacity_full_clear", q_work, x_near,
          [q_work](SceneT& s) { fill_capacity<R>(q_work, true, 0xF011ull, s); });
    b.add("capacity_full", "capacity_full_cluttered", q_work, x_near,
          [q_work](SceneT& s) { fill_capacity<R>(q_work, false, 0xF022ull, s); });
    Target<double> far = x_work;
    far.X_BT.p = Vec3<double>(10.0, 0.0, 0.0);
    b.add("capacity_full", "capacity_full_clear_unreachable", q_work, far,
          [q_work](SceneT& s) { fill_capacity<R>(q_work, true, 0xF033ull, s); });
    b.add("capacity_full", "capacity_full_cluttered_unreachable", q_work, far,
          [q_work](SceneT& s) { fill_capacity<R>(q_work, false, 0xF044ull, s); });
    b.add("capacity_full", "capacity_full_clear_from_mid", q_mid, x_near,
          [q_work](SceneT& s) { fill_capacity<R>(q_work, true, 0xF055ull, s); });
  }

  // --- overlapping spheres (an obstacle centred inside an arm sphere) -------------------------
  {
    const Centres<R> p_BS = centres_of<R>(q_work);
    constexpr int M = R::Compact::kSpheres;
    const Target<double> x_near = target_of<R>(inward<R>(q_work, 0.05));
    const std::pair<const char*, int> at[] = {{"hand", M - 1}, {"elbow", M / 2}};
    for (const auto& [where, m] : at) {
      const Vec3<double> p = p_BS.col(m);
      const std::string w = where;
      // Exactly on the centre: the centre difference is the zero vector (no direction).
      b.add("overlap", "overlap_centred_" + w, q_work, x_near,
            [p](SceneT& s) { s.add_sphere(sphere(p, 0.05)); });
      b.add("overlap", "overlap_offset_1mm_" + w, q_work, x_near,
            [p](SceneT& s) { s.add_sphere(sphere(p + Vec3<double>(1e-3, 0, 0), 0.05)); });
      b.add("overlap", "overlap_centred_moving_1mps_" + w, q_work, x_near,
            [p](SceneT& s) { s.add_sphere(sphere(p, 0.05, Vec3<double>(0, 1.0, 0))); });
    }
    const Vec3<double> p_hand = p_BS.col(M - 1);
    b.add("overlap", "overlap_box_around_hand", q_work, x_near, [p_hand](SceneT& s) {
      BoxObstacle<double> bx;
      bx.X_BO.p = p_hand;
      bx.half_extents_m = Vec3<double>(0.1, 0.1, 0.1);
      s.add_box(bx);
    });
    const Vec3<double> p_elbow = p_BS.col(M / 2);
    b.add("overlap", "overlap_cylinder_through_elbow", q_work, x_near, [p_elbow](SceneT& s) {
      CylinderObstacle<double> cy;
      cy.X_BO.p = p_elbow;
      cy.radius_m = 0.03;
      cy.half_length_m = 0.5;
      s.add_cylinder(cy);
    });
    // Every arm sphere swallowing an obstacle at once.
    b.add("overlap", "overlap_every_sphere", q_work, x_near, [p_BS](SceneT& s) {
      for (int m = 0; m < M; ++m) s.add_sphere(sphere(p_BS.col(m), 0.04));
    });
  }

  // --- obstacles at the neighbour-region boundary ----------------------------------------------
  // The region as implemented (vo::in_neighbour_region): surface gap <= max(nr_factor r_m,
  // (|v_A| + speed bound of m) tau). For a static obstacle: solve (static check, speed 0)
  // includes it up to gap = nr_factor r_m; track widens that by the arm's own speed bound at
  // q_now. Placed at the hand sphere, along the direction away from the arm, 1 um inside /
  // outside (the surface distance, not the centre distance, is what the region compares).
  {
    constexpr int M = R::Compact::kSpheres;
    const int m = M - 1;
    const Centres<R> p_BS = centres_of<R>(q_work);
    const Vec3<double> u = away_from_arm<R>(p_BS, m);
    const double r_m = R::Compact::kRadius[static_cast<std::size_t>(m)], r_obs = 0.05;
    const Target<double> x_near = target_of<R>(inward<R>(q_work, 0.02));
    const double fixed_m = defaults.nr_factor * r_m;
    const double widened_m = std::max(fixed_m, track_speed_bound<R>(q_work, m) * defaults.tau_s);
    // Two targets: x_near (iterations start at the boundary) and x_at_q = FK(q_work) (converged
    // at iteration 0, so the result's pairs_in_region is counted exactly at the placed
    // configuration: inside = outside + 1, which worst_case_test checks).
    const Target<double> x_at_q = x_work;
    const std::pair<const char*, double> sides[] = {{"inside", -1e-6}, {"outside", +1e-6}};
    // A box of half-extent h whose bounding sphere (radius rb) touches the region boundary: the
    // box pre-filter compares that sphere's gap, so it straddles the region like a sphere does.
    const double h = 0.05, rb = std::sqrt(3.0) * h;
    auto box_at = [h](const Vec3<double>& p) {
      return [p, h](SceneT& s) {
        BoxObstacle<double> bx;
        bx.X_BO.p = p;
        bx.half_extents_m = Vec3<double>(h, h, h);
        s.add_box(bx);
      };
    };
    // Each case at the boundary of the entry point it runs on: solve's static region
    // (nr_factor r_m) and track's widened one (the arm's own speed bound x tau). Track's region
    // at nr_factor r_m would hold the obstacle on both sides, so no track case is placed there.
    for (const auto& [side, eps] : sides) {
      const Vec3<double> p_fixed = p_BS.col(m) + u * (r_m + r_obs + fixed_m + eps);
      const Vec3<double> p_wide = p_BS.col(m) + u * (r_m + r_obs + widened_m + eps);
      const Vec3<double> p_box_fixed = p_BS.col(m) + u * (r_m + rb + fixed_m + eps);
      const Vec3<double> p_box_wide = p_BS.col(m) + u * (r_m + rb + widened_m + eps);
      auto sphere_at = [r_obs](const Vec3<double>& p) { return [p, r_obs](SceneT& s) { s.add_sphere(sphere(p, r_obs)); }; };
      for (const auto& [stem, target] : {std::pair<const char*, Target<double>>{"_at_q_", x_at_q}, {"_", x_near}}) {
        const std::string suffix = std::string(stem) + side;
        b.add("neighbour_boundary", "nr_static_boundary" + suffix, q_work, target, sphere_at(p_fixed), true, false);
        b.add("neighbour_boundary", "nr_speed_widened_boundary" + suffix, q_work, target, sphere_at(p_wide), false, true);
        b.add("neighbour_boundary", "nr_box_static_boundary" + suffix, q_work, target, box_at(p_box_fixed), true, false);
        b.add("neighbour_boundary", "nr_box_widened_boundary" + suffix, q_work, target, box_at(p_box_wide), false, true);
      }
    }
  }

  // --- fast obstacles (10 m/s toward the arm) ------------------------------------------------
  {
    constexpr int M = R::Compact::kSpheres;
    const Centres<R> p_BS = centres_of<R>(q_work);
    const Vec3<double> p_hand = p_BS.col(M - 1);
    const Vec3<double> u = away_from_arm<R>(p_BS, M - 1);
    const Target<double> x_near = target_of<R>(inward<R>(q_work, 0.05));
    for (double d_m : {1.0, 0.3}) {
      const Vec3<double> p = p_hand + u * d_m;
      b.add("fast_obstacle", d_m > 0.5 ? "fast_10mps_at_hand_from_1m" : "fast_10mps_at_hand_from_0p3m", q_work,
            x_near, [p, u](SceneT& s) { s.add_sphere(sphere(p, 0.1, -kFastObstacle_mps * u)); });
    }
    // Grazing: passes 1 cm from the hand sphere's surface.
    const Vec3<double> w = perpendicular(u);
    const double r_hand = R::Compact::kRadius[static_cast<std::size_t>(M - 1)];
    const Vec3<double> p_graze = p_hand + w * (r_hand + 0.1 + 0.01) + u * 0.5;
    b.add("fast_obstacle", "fast_10mps_grazing_hand", q_work, x_near,
          [p_graze, u](SceneT& s) { s.add_sphere(sphere(p_graze, 0.1, -kFastObstacle_mps * u)); });
    // Just passed: moving away at 10 m/s.
    b.add("fast_obstacle", "fast_10mps_receding_from_hand", q_work, x_near,
          [p_hand, u](SceneT& s) { s.add_sphere(sphere(p_hand + 0.35 * u, 0.1, kFastObstacle_mps * u)); });
    // A swarm: 40 spheres 0.5 - 1.5 m out, each flying at 10 m/s at a random arm sphere.
    b.add("fast_obstacle", "fast_10mps_swarm_40", q_work, x_near, [p_BS](SceneT& s) {
      Rng rng(0xFA57ull);
      for (int i = 0; i < 40; ++i) {
        const int m = static_cast<int>(rng.uniform(0, M)) % M;
        const Vec3<double> dir = random_unit(rng);
        const Vec3<double> p = p_BS.col(m) + dir * rng.uniform(0.5, 1.5);
        s.add_sphere(sphere(p, rng.uniform(0.03, 0.1), -kFastObstacle_mps * dir));
      }
    });
  }

  // --- NaN / invalid inputs --------------------------------------------------------------------
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Target<double> x_near = target_of<R>(inward<R>(q_work, 0.05));
    // A small valid scene with one of each kind, so that a poisoned view has an entry to spoil.
    const Centres<R> p_BS = centres_of<R>(q_work);
    const Vec3<double> p_out = p_BS.col(R::Compact::kSpheres - 1) + Vec3<double>(0.0, 0.0, 0.4);
    const auto small = [p_out](SceneT& s) {
      s.add_sphere(sphere(p_out, 0.05, Vec3<double>(0.0, 0.2, 0.0)));
      BoxObstacle<double> bx;
      bx.X_BO.p = p_out + Vec3<double>(0.3, 0.0, 0.0);
      bx.half_extents_m = Vec3<double>(0.05, 0.05, 0.05);
      s.add_box(bx);
      CylinderObstacle<double> cy;
      cy.X_BO.p = p_out + Vec3<double>(-0.3, 0.0, 0.0);
      cy.radius_m = 0.04;
      cy.half_length_m = 0.1;
      s.add_cylinder(cy);
    };
    auto invalid = [&](const std::string& name, const Q& q, const Target<double>& t, Poison poison, bool solve = true,
                       bool track = true) {
      const std::size_t before = c.entries.size();
      b.add("invalid", name, q, t, small, solve, track);
      for (std::size_t i = before; i < c.entries.size(); ++i) {
        c.entries[i].poison = poison;
        c.entries[i].expect_invalid = true;
      }
    };
    Target<double> t = x_near;
    t.X_BT.p.y() = nan;
    invalid("nan_target_position", q_work, t, Poison::none);
    t = x_near;
    t.X_BT.R(2, 0) = nan;
    invalid("nan_target_rotation", q_work, t, Poison::none);
    t = x_near;
    t.X_BT.p.x() = inf;
    invalid("inf_target_position", q_work, t, Poison::none);
    Q q = q_work;
    q[3] = nan;
    invalid("nan_q_joint4", q, x_near, Poison::none);
    q = q_work;
    q.setConstant(nan);
    invalid("nan_q_every_joint", q, x_near, Poison::none);
    q = q_work;
    q[0] = -inf;
    invalid("inf_q_joint1", q, x_near, Poison::none);
    q = q_work;
    q[1] = R::kQMax[1] + 1e-3;  // 1 mrad past a limit (the tolerance is 1e-9 rad)
    invalid("q_outside_limit_1mrad", q, x_near, Poison::none);
    invalid("nan_obstacle_sphere_position", q_work, x_near, Poison::sphere_p);
    invalid("nan_obstacle_sphere_velocity", q_work, x_near, Poison::sphere_v);
    invalid("nan_obstacle_sphere_radius", q_work, x_near, Poison::sphere_r);
    invalid("nan_obstacle_box_position", q_work, x_near, Poison::box_p);
    invalid("nan_obstacle_box_rotation", q_work, x_near, Poison::box_R);
    invalid("nan_obstacle_cylinder_position", q_work, x_near, Poison::cylinder_p);
    invalid("nan_obstacle_cylinder_radius", q_work, x_near, Poison::cylinder_r);
    const std::pair<const char*, double> bad_dt[] = {{"nan_dt", nan}, {"zero_dt", 0.0}, {"negative_dt", -1e-3}};
    for (const auto& [label, dt_s] : bad_dt) {
      invalid(label, q_work, x_near, Poison::none, false, true);
      c.entries.back().dt_s = dt_s;
    }
  }

  // --- the bound itself: stall restarts off, every attempt spends max_iterations ---------------
  {
    SolverParams<double> no_stall = defaults;
    no_stall.stall_ratio = 1e150;  // V > ratio^2 * V_old never holds: no early restart
    Target<double> far = x_work;
    far.X_BT.p = Vec3<double>(10.0, 0.0, 0.0);
    b.add("bound", "bound_no_stall_unreachable_empty", q_work, far, none, true, false);
    b.last().group = Group::bound;
    b.last().params = no_stall;
    if (size.bound_capacity_full) {
      b.add("bound", "bound_no_stall_unreachable_capacity_full", q_work, far,
            [q_work](SceneT& s) { fill_capacity<R>(q_work, true, 0xB0DDull, s, true); }, true, false);
      b.last().group = Group::bound;
      b.last().params = no_stall;
    }
  }

  // --- normal steps: a 1 kHz track sequence, a person walking past ----------------------------
  {
    const double walk_x = ArmSetup<R>::kWalkX_m;
    // The 500 steps (0.5 s) centred on the person's closest approach to the posture.
    const double t0_walk_s = std::max(0.0, closest_approach_s<R>(q_work, walk_x) - 0.5e-3 * size.track_steps);
    SolverFor<R> ref(defaults);
    SceneT scene;
    Q q_now = q_work, q_cmd;
    for (int k = 0; k < size.track_steps; ++k) {
      Entry<R> e;
      char buf[32];
      std::snprintf(buf, sizeof buf, "normal_walk_%04d", k);
      e.name = buf;
      e.family = "normal";
      e.group = Group::normal;
      e.entry = EntryPoint::track;
      e.q = q_now;
      e.target = circle_target<R>(q_work, k * kDt_s);
      e.dt_s = kDt_s;
      const double t_walk_s = t0_walk_s + k * kDt_s;
      e.build_scene = [walk_x, t_walk_s](SceneT& s) {
        track::fill_scene(track::Obstacles::human_detailed, walk_x, t_walk_s, s);
      };
      prepare<R>(ref, e, scene);
      call<R>(ref, e, scene, q_cmd);
      q_now = q_cmd;
      c.entries.push_back(std::move(e));
    }
  }

  // --- normal steps: solve on random reachable targets from the mid seed (no obstacles) --------
  {
    const Cases<R> cases = make_cases<R>(size.solves);
    for (int i = 0; i < size.solves; ++i) {
      Entry<R> e;
      char buf[32];
      std::snprintf(buf, sizeof buf, "normal_random_%04d", i);
      e.name = buf;
      e.family = "normal";
      e.group = Group::normal;
      e.entry = EntryPoint::solve;
      e.q = cases.mid[static_cast<std::size_t>(i)];
      e.target.X_BT = cases.target[static_cast<std::size_t>(i)];
      c.entries.push_back(std::move(e));
    }
  }
  return c;
}

}  // namespace cfik::bench::worst_case
