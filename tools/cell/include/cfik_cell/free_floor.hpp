// Whether the people of a scenario walk on free floor: a person's clearance-set spheres must not
// overlap a static obstacle (box, cylinder, rigid body such as Baxter's torso) at any time. A
// person cannot walk through a table, so a path that does is not a test of the arms; cfik_sweep
// redraws such randomisations and the paper scenarios are tested to be on free floor.
// Not real-time code.
#pragma once

#include <string>

#include "cfik_cell/scenario.hpp"

namespace cfik::cell {

/// The smallest gap (m, negative = overlap depth) between any person's clearance spheres and any
/// static obstacle, sampled every `dt_s` over [0, duration_s], and where it occurs. A scenario
/// without people or without static obstacles gives +infinity.
struct FreeFloorCheck {
  double min_gap_m = 0.0;
  double t_s = 0.0;
  std::string human, obstacle;
};
FreeFloorCheck free_floor_gap(const Scenario& scenario, double dt_s);

}  // namespace cfik::cell
