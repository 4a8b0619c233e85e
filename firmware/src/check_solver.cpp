// Compiles the solver for concrete arms with the strict warnings (-Werror -Wconversion ...),
// -fno-exceptions and -fno-rtti: baxter_right and iiwa7 with their compact sphere sets, float
// and double, with and without a scene (default capacities); and the control loop on each of
// these solvers (here, so that the solvers it wraps are compiled once).
#include "cfik/control/control_loop.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"

namespace br = cfik::model::baxter_right;
namespace iw = cfik::model::iiwa7;

#define CFIK_INSTANTIATE_SOLVER(CHAIN, SPHERES, S)                                                 \
  template class cfik::Solver<CHAIN, SPHERES, S>;                                                 \
  template cfik::SolveResult<S> cfik::Solver<CHAIN, SPHERES, S>::solve<cfik::Scene<S>>(             \
      const cfik::Target<S>&, const cfik::Solver<CHAIN, SPHERES, S>::JointVector&,                \
      const cfik::Scene<S>&, cfik::Solver<CHAIN, SPHERES, S>::JointVector&) noexcept;              \
  template cfik::SolveResult<S> cfik::Solver<CHAIN, SPHERES, S>::track<cfik::Scene<S>>(             \
      const cfik::Target<S>&, const cfik::Solver<CHAIN, SPHERES, S>::JointVector&,                \
      const cfik::Scene<S>&, S, cfik::Solver<CHAIN, SPHERES, S>::JointVector&) noexcept;

CFIK_INSTANTIATE_SOLVER(br::Chain, br::spheres_compact::Set, double)
CFIK_INSTANTIATE_SOLVER(br::Chain, br::spheres_compact::Set, float)
CFIK_INSTANTIATE_SOLVER(iw::Chain, iw::spheres_compact::Set, double)
CFIK_INSTANTIATE_SOLVER(iw::Chain, iw::spheres_compact::Set, float)

#define CFIK_INSTANTIATE_CONTROL_LOOP(CHAIN, SPHERES, S)                                           \
  template class cfik::ControlLoop<CHAIN, SPHERES, S>;                                            \
  template const cfik::ControlLoop<CHAIN, SPHERES, S>::CycleReport&                               \
  cfik::ControlLoop<CHAIN, SPHERES, S>::cycle<cfik::Scene<S>>(std::uint64_t, const cfik::Target<S>&, \
                                                             const cfik::Scene<S>&) noexcept;

CFIK_INSTANTIATE_CONTROL_LOOP(br::Chain, br::spheres_compact::Set, double)
CFIK_INSTANTIATE_CONTROL_LOOP(br::Chain, br::spheres_compact::Set, float)
CFIK_INSTANTIATE_CONTROL_LOOP(iw::Chain, iw::spheres_compact::Set, double)
CFIK_INSTANTIATE_CONTROL_LOOP(iw::Chain, iw::spheres_compact::Set, float)
