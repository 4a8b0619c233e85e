// The worst-case corpus in float: every entry of corpus.hpp with its inputs rounded to float
// (q, target, dt, parameters and scene), run through Solver<Chain, Compact, float>. The float
// build has loops of its own (the inward rounding of the velocity box, which a review found
// stepping ~8e8 times in one call before 2026-12-24) that the double corpus never reaches, so
// the budget contract is checked in float as well (worst_case_test) and the instruction counts
// can be measured in float (cfik_worst_case --scalar float).
//
// The entries are the double corpus's, not re-derived in float: a case placed at a boundary in
// double (the neighbour-region cases, 1 um inside / outside) may land on either side once
// rounded; what every entry still is, in float, is a valid or an invalid call whose contract
// holds. One parameter is changed: the bound cases' stall_ratio of 1e150 is not a float, so it
// becomes 1e18 (ratio^2 = 1e36 times V is still never exceeded: no early restart either).
//
// Real-time safe: no for the conversions (they run outside the measurement); yes for call_f,
// as call().
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "corpus.hpp"

namespace cfik::bench::worst_case {

using SceneF = cfik::Scene<float>;

template <class R>
using SolverForF = cfik::Solver<typename R::Chain, typename R::Compact, float>;

template <class R>
using QF = Eigen::Matrix<float, R::kDof, 1>;

namespace float_detail {

inline Pose<float> to_float(const Pose<double>& X) {
  Pose<float> f;
  f.R = X.R.cast<float>();
  f.p = X.p.cast<float>();
  return f;
}

}  // namespace float_detail

/// The parameters rounded to float (SolverParams::cast), with the stall ratio kept finite (see
/// the top of the file). Real-time safe: no.
inline SolverParams<float> to_float(const SolverParams<double>& d) {
  SolverParams<double> clamped = d;  // before the cast: 1e150 is out of float's range
  clamped.stall_ratio = std::min(d.stall_ratio, 1e18);
  return clamped.cast<float>();
}

/// The target rounded to float. Real-time safe: no.
inline Target<float> to_float(const Target<double>& d) {
  Target<float> f;
  f.X_BT = float_detail::to_float(d.X_BT);
  f.mode = d.mode;
  f.n_tasks = d.n_tasks;
  for (std::size_t i = 0; i < d.tasks.size(); ++i) {
    f.tasks[i].point = d.tasks[i].point;
    f.tasks[i].direction_B = d.tasks[i].direction_B.cast<float>();
    f.tasks[i].target_m = static_cast<float>(d.tasks[i].target_m);
  }
  return f;
}

/// The scene rounded to float, entry by entry. An entry the float scene refuses is counted in
/// `refused` (none of the corpus's is: its values are far inside the bounds). Real-time safe: no.
inline void to_float(const SceneT& d, SceneF& f, int* refused = nullptr) {
  f.clear();
  int bad = 0;
  for (int i = 0; i < d.sphere_count(); ++i) {
    const SphereObstacle<double>& s = d.sphere(i);
    SphereObstacle<float> t;
    t.p_B = s.p_B.cast<float>();
    t.radius_m = static_cast<float>(s.radius_m);
    t.v_B = s.v_B.cast<float>();
    t.owner = s.owner;
    bad += f.add_sphere(t) != AddResult::ok;
  }
  for (int i = 0; i < d.box_count(); ++i) {
    BoxObstacle<float> t;
    t.X_BO = float_detail::to_float(d.box(i).X_BO);
    t.half_extents_m = d.box(i).half_extents_m.cast<float>();
    bad += f.add_box(t) != AddResult::ok;
  }
  for (int i = 0; i < d.cylinder_count(); ++i) {
    CylinderObstacle<float> t;
    t.X_BO = float_detail::to_float(d.cylinder(i).X_BO);
    t.radius_m = static_cast<float>(d.cylinder(i).radius_m);
    t.half_length_m = static_cast<float>(d.cylinder(i).half_length_m);
    bad += f.add_cylinder(t) != AddResult::ok;
  }
  if (refused) *refused = bad;
}

/// One entry's call in float, with every input rounded outside the call.
template <class R>
struct FloatEntry {
  QF<R> q = QF<R>::Zero();
  Target<float> target{};
  float dt_s = 0.0f;
  SolverParams<float> params{};
};

/// Rounds the entry and builds its float scene (from the entry's double scene). Real-time safe: no.
template <class R>
FloatEntry<R> prepare_f(SolverForF<R>& solver, const Entry<R>& e, SceneT& scene_d, SceneF& scene_f, int* refused = nullptr) {
  FloatEntry<R> f;
  f.q = e.q.template cast<float>();
  f.target = to_float(e.target);
  f.dt_s = static_cast<float>(e.dt_s);
  f.params = to_float(e.params);
  solver.set_params(f.params);
  build_scene<R>(e, scene_d);
  to_float(scene_d, scene_f, refused);
  return f;
}

/// Exactly one float solver call of the entry. Real-time safe: yes (as Solver::solve / track).
template <class R>
SolveResult<float> call_f(SolverForF<R>& solver, const Entry<R>& e, const FloatEntry<R>& f, const SceneF& scene, QF<R>& q_out) noexcept {
  return call_inputs<float>(solver, e.entry, e.poison, f.target, f.q, f.dt_s, scene, q_out);
}

/// corpus.hpp's contract against the float inputs, with no slack on vmax dt: the solver's inward
/// rounding of the velocity box promises the bound exactly. Real-time safe: no.
template <class R>
std::string contract_violation_f(const Entry<R>& e, const FloatEntry<R>& f, const SolveResult<float>& r, const QF<R>& q_out) {
  return contract_violation_of<R>(e, f.params, f.q, static_cast<double>(f.dt_s), r, q_out, 0.0);
}

}  // namespace cfik::bench::worst_case
