// The random draws of cfik_sweep: one draw per (seed, run, attempt), from the scenario's
// `sweep:` ranges (docs/scenario-format.md), and the scenario they make. Same draws on every
// platform and standard library (splitmix64, no <random> distributions). Not real-time code.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cfik_cell/scenario.hpp"

namespace cfik::sweep {

/// splitmix64.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

/// The generator of one attempt at run `run`'s draw. Attempt 0 keeps the state the sweeps have
/// always used; a redraw (attempt > 0) starts from a state passed through splitmix64's mixer, so
/// its numbers are not the rejected draw's stream moved along by one (which adding a multiple of
/// the generator's own increment would give).
inline Rng attempt_rng(std::uint64_t seed, std::uint64_t run, std::uint64_t attempt) {
  const std::uint64_t base = seed * 0x100000001B3ull + run;
  if (attempt == 0) return Rng{base};
  Rng mixer{base ^ (attempt * 0xD1B54A32D192ED03ull)};
  return Rng{mixer.next()};
}

struct Draw {
  double dx_m = 0, dy_m = 0, speed = 1, shift_s = 0, scale = 1, arm_time_scale = 1, arm_shift_s = 0;
};

inline Draw draw_once(Rng& rng, const cell::SweepSpec& sp) {
  const auto in = [&](const cell::Range& r) { return rng.uniform(r.lo, r.hi); };
  Draw d;
  d.dx_m = in(sp.dx_m);
  d.dy_m = in(sp.dy_m);
  d.speed = in(sp.speed);
  d.shift_s = in(sp.shift_s);
  d.scale = in(sp.scale);
  d.arm_time_scale = in(sp.arm_time_scale);
  d.arm_shift_s = in(sp.arm_shift_s);
  return d;
}

/// The scenario of one draw at rate_hz: the people's paths offset, re-timed and scaled, the
/// plain-IK arms re-timed (never starting before t = 0); the CFIK arms keep their task.
inline cell::Scenario randomized(const cell::Scenario& base, const Draw& d, double rate_hz) {
  cell::Scenario s = base;
  s.rate_hz = rate_hz;
  for (auto& h : s.humans) {
    h.scale = d.scale;
    for (auto& w : h.path) {
      w.x_m += d.dx_m;
      w.y_m += d.dy_m;
      w.t_s = w.t_s / d.speed + d.shift_s;
    }
  }
  for (auto& a : s.arms) {
    if (a.cfik) continue;
    for (auto& w : a.path) w.t_s = w.t_s * d.arm_time_scale + d.arm_shift_s;
    if (!a.path.empty() && a.path.front().t_s < 0) {
      const double lead = -a.path.front().t_s;
      for (auto& w : a.path) w.t_s += lead;
    }
  }
  return s;
}

/// The value at rank round(p (n - 1)) of the sorted values (p in [0, 1]: 0 the smallest, 1 the
/// largest; for an even n, p = 0.5 is the upper of the two middle values); NaN when empty.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::round(p * static_cast<double>(v.size() - 1)));
  return v[i];
}

}  // namespace cfik::sweep
