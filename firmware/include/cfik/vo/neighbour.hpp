// The neighbour region of ERRATA.md ("Neighbour region"): which obstacles a sphere must consider
// within the time window. Speed-aware, so a fast obstacle is never dropped.
#pragma once

#include <Eigen/Core>

namespace cfik::vo {

/// True when an obstacle must be taken into account for sphere S_m:
///   gap_m <= max(nr_factor * r_m, (speed_A_mps + vmax_m_mps) * tau_s).
/// gap_m (m) is the surface gap, ||p_A - p_m|| - r_m - r_A - margin (negative when overlapping;
/// for a static shape the gap to its bounding sphere, which never overstates the distance to the
/// shape; the solver's callers in constraints.hpp); r_m (m) the sphere's radius; nr_factor
/// (1) the paper's neighbour factor (5); speed_A_mps (m/s) the obstacle's speed, 0 for static
/// shapes; vmax_m_mps (m/s) a bound on the sphere's own speed; tau_s (s) the time window. The
/// second term is the farthest the gap can close within tau, so an obstacle outside the region
/// cannot reach the sphere within tau. Never unsafe: any NaN input includes the obstacle.
/// Frame-free (distances and speeds only).
///
/// Real-time safe: yes.
template <typename S>
bool in_neighbour_region(S gap_m, S r_m, S nr_factor, S speed_A_mps, S vmax_m_mps,
                         S tau_s) noexcept {
  const S fixed_m = nr_factor * r_m;
  const S reach_m = (speed_A_mps + vmax_m_mps) * tau_s;
  // gap <= max(fixed, reach), written as "not farther than either" so that a NaN anywhere
  // includes the obstacle.
  return !(gap_m > fixed_m) || !(gap_m > reach_m);
}

}  // namespace cfik::vo
