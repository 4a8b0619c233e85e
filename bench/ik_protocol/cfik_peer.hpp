// cfik in the protocol: Solver<Chain, compact sphere set, double>::solve without a scene, with
// the protocol's criterion as the solver's own stop test (eps_pose_norm = 1e-5). The solver has
// no wall-clock budget: its fixed iteration and restart budgets bound the time (a result after
// 5 ms would still be counted as a failure by the harness).
#pragma once

#include "cfik/solver/solver.hpp"
#include "robots.hpp"

namespace cfik::bench {

template <class R>
class CfikPeer {
 public:
  using Solver = cfik::Solver<typename R::Chain, typename R::Compact, double>;

  /// The solver's parameters with the protocol's stop test. Real-time safe: yes.
  static cfik::SolverParams<double> params(double tol) {
    cfik::SolverParams<double> p;
    p.eps_pose_norm = tol;
    return p;
  }

  /// Real-time safe: yes (the solver holds fixed-size storage only).
  explicit CfikPeer(double tol) : solver_(params(tol)) {}

  /// One protocol query: Solver::solve with no scene. Real-time safe: yes (as Solver::solve).
  cfik::SolveResult<double> solve(const typename R::Q& seed, const Pose<double>& X_BT, typename R::Q& q_out) {
    cfik::Target<double> t;
    t.X_BT = X_BT;
    t.mode = cfik::TaskMode::pose;
    return solver_.solve(t, seed, q_out);
  }

 private:
  Solver solver_;
};

}  // namespace cfik::bench
