// cfik_loop_jitter: how punctually a fixed-rate cfik::ControlLoop runs on this host.
//
//   cfik_loop_jitter [--seconds N] [--rate HZ] [--mlockall] [--warm-start off|always|after_miss]
//                                                     (defaults: 10 s at 1000 Hz, the solver's warm start)
//
// iiwa7 (compact set) on a hal::LoopbackBus, driven by cfik::run_fixed_rate on
// hal::MonotonicClock (absolute deadlines, clock_nanosleep TIMER_ABSTIME), tracking a target
// that moves on an 8 cm circle at 0.2 m/s while two obstacle spheres move near the arm (one
// sweeping past the hand at up to 0.6 m/s, one circling above the elbow at 0.5 m/s).
//
// Printed: the loop's counters (cycles, overruns = cycles whose own work exceeded the period,
// holds), run_fixed_rate's timing (late_cycles = started more than one period late, max and
// mean lateness), the wake-up lateness of every cycle (start - deadline, the value
// run_fixed_rate computes: recorded by a clock adapter into an array sized before the run) as
// a histogram with p50 / p99 / p99.9 / max, and the cycle's own work (step_us) median / p99 /
// max. Nothing is allocated while the loop runs.
//
// This measures the host as configured: for figures that hold on a real target run it on an
// isolated core under SCHED_FIFO (docs/timing.md): taskset -c 3 chrt -f 80 cfik_loop_jitter
// --mlockall. The scheduling policy in effect is printed.
//
// Bounds: --rate 1..100000 Hz; --seconds any finite value > 0 that makes 1 to 10^7 cycles,
// round(seconds x rate) (10^7 cycles, 2.8 h at 1 kHz, keep the two per-cycle arrays sized before
// the run at 120 MB). Exit status 0 after the run, 1 when the loopback bus refuses the
// configuration, 2 for a bad argument (with the reason).
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cfik/control/control_loop.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik_args/parse_number.hpp"
#include "cfik_hal/clock.hpp"
#include "cfik_hal/loopback/loopback_bus.hpp"
#include "cfik_hal/posix/monotonic_clock.hpp"

namespace {

namespace iw = cfik::model::iiwa7;
namespace hal = cfik::hal;
using Loop = cfik::ControlLoop<iw::Chain, iw::spheres_compact::Set, double>;
using Q = Loop::JointVector;
using SceneT = cfik::Scene<double, 8, 1, 1>;
using V3 = Eigen::Vector3d;

/// hal::Clock over MonotonicClock that records, for every cycle, how late the loop woke up:
/// the first now_us() after each sleep_until_us(deadline) is run_fixed_rate's start stamp, and
/// start - deadline its lateness (us). The array is sized before the run (no allocation in it).
class LatenessRecorder final : public hal::Clock {
 public:
  explicit LatenessRecorder(std::size_t capacity) : lateness_us_(capacity, 0) {}

  std::uint64_t now_us() noexcept override {
    const std::uint64_t t = clock_.now_us();
    if (armed_) {
      armed_ = false;
      if (n_ < lateness_us_.size()) lateness_us_[n_++] = t > deadline_us_ ? t - deadline_us_ : 0;
    }
    return t;
  }
  void sleep_until_us(std::uint64_t deadline_us) noexcept override {
    clock_.sleep_until_us(deadline_us);
    deadline_us_ = deadline_us;
    armed_ = true;
  }
  std::vector<std::uint64_t>& samples() noexcept {
    lateness_us_.resize(n_);
    return lateness_us_;
  }

 private:
  hal::MonotonicClock clock_;
  std::vector<std::uint64_t> lateness_us_;
  std::size_t n_ = 0;
  std::uint64_t deadline_us_ = 0;
  bool armed_ = false;
};

/// A bent iiwa posture with the hand in front of the base (as in bench/worst_case).
Q working_posture() {
  Q q;
  q << 0.0, 0.6, 0.0, -1.3, 0.0, 0.9, 0.0;
  return q;
}

/// The cycle's inputs at time t_s: the target on its circle and the two moving spheres
/// (positions and their exact velocities, frame B). Real-time safe: yes.
class Inputs {
 public:
  Inputs() {
    Eigen::Matrix4d X_BE;
    iw::ee_pose(working_posture(), X_BE);
    target_.X_BT.R = X_BE.topLeftCorner<3, 3>();
    p_BE0_ = X_BE.topRightCorner<3, 1>();
  }
  void fill(double t_s, cfik::Target<double>& target, SceneT& scene) noexcept {
    constexpr double kRadius_m = 0.08, kSpeed_mps = 0.2;
    const double a = kSpeed_mps / kRadius_m * t_s;
    target = target_;
    target.X_BT.p = p_BE0_ + kRadius_m * V3(0.0, std::cos(a) - 1.0, std::sin(a));
    // Sphere 0: sweeps along y 25 cm in front of the hand, amplitude 0.4 m, period 4 s.
    const double w0 = 2.0 * M_PI / 4.0;
    cfik::SphereObstacle<double> s0;
    s0.p_B = p_BE0_ + V3(0.25, 0.4 * std::sin(w0 * t_s), 0.05);
    s0.v_B = V3(0.0, 0.4 * w0 * std::cos(w0 * t_s), 0.0);
    s0.radius_m = 0.08;
    // Sphere 1: circles 0.35 m above the base's elbow height at 0.5 m/s, radius 0.3 m.
    const double w1 = 0.5 / 0.3;
    cfik::SphereObstacle<double> s1;
    s1.p_B = V3(0.25 + 0.3 * std::cos(w1 * t_s), 0.3 * std::sin(w1 * t_s), 1.05);
    s1.v_B = V3(-0.5 * std::sin(w1 * t_s), 0.5 * std::cos(w1 * t_s), 0.0);
    s1.radius_m = 0.1;
    if (scene.sphere_count() < 2) {
      scene.clear();
      scene.add_sphere(s0);
      scene.add_sphere(s1);
    } else {
      scene.set_sphere(0, s0);
      scene.set_sphere(1, s1);
    }
  }

 private:
  cfik::Target<double> target_;
  V3 p_BE0_ = V3::Zero();
};

template <class T>
T percentile(const std::vector<T>& sorted, double p) {
  if (sorted.empty()) return T(0);
  std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  k = k == 0 ? 0 : k - 1;
  return sorted[std::min(k, sorted.size() - 1)];
}

const char* policy_name(int p) {
  switch (p) {
    case SCHED_OTHER: return "SCHED_OTHER";
    case SCHED_FIFO: return "SCHED_FIFO";
    case SCHED_RR: return "SCHED_RR";
#ifdef SCHED_BATCH
    case SCHED_BATCH: return "SCHED_BATCH";
#endif
#ifdef SCHED_IDLE
    case SCHED_IDLE: return "SCHED_IDLE";
#endif
  }
  return "other";
}

constexpr double kMinRateHz = 1.0, kMaxRateHz = 1e5;
// The lateness and step_us arrays hold one entry (8 + 4 bytes) per cycle, allocated before the run.
constexpr double kMaxCycles = 1e7;

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "cfik_loop_jitter: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: cfik_loop_jitter [--seconds N] [--rate HZ] [--mlockall] [--warm-start off|always|after_miss]\n"
               "  HZ %g..%g (default 1000); N > 0 (default 10) with 1..%.0f cycles, round(N x HZ)\n",
               kMinRateHz, kMaxRateHz, kMaxCycles);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0, rate_hz = 1000.0;
  bool lock = false;
  cfik::ControlLoopConfig<double> cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mlockall") {
      lock = true;
      continue;
    }
    const bool has_value = i + 1 < argc;
    const std::string v = has_value ? argv[i + 1] : "";
    bool ok = has_value;
    if (a == "--seconds") {
      ok = ok && cfik::args::parse_finite(v, &seconds) && seconds > 0.0;
    } else if (a == "--rate") {
      ok = ok && cfik::args::parse_finite(v, &rate_hz) && rate_hz >= kMinRateHz && rate_hz <= kMaxRateHz;
    } else if (a == "--warm-start") {
      if (v == "off") cfg.solver.track_warm_start = cfik::WarmStart::off;
      else if (v == "always") cfg.solver.track_warm_start = cfik::WarmStart::always;
      else if (v == "after_miss") cfg.solver.track_warm_start = cfik::WarmStart::after_miss;
      else ok = false;
    } else {
      return usage("unknown argument '" + a + "'");
    }
    if (!ok) return usage(has_value ? "bad value '" + v + "' for " + a : a + " needs a value");
    ++i;
  }
  // round(seconds x rate) cycles (an overflow to inf is too many as well).
  const double cycles = std::round(seconds * rate_hz);
  if (!(cycles >= 1.0 && cycles <= kMaxCycles)) {
    char why[160];
    std::snprintf(why, sizeof why, "--seconds %g at %g Hz is %g cycles, not 1..%.0f", seconds, rate_hz, cycles, kMaxCycles);
    return usage(why);
  }
  const auto period_us = static_cast<std::uint32_t>(std::lround(1e6 / rate_hz));
  const auto n_cycles = static_cast<std::uint64_t>(cycles);

  // Everything the run touches exists before it starts.
  LatenessRecorder clock(static_cast<std::size_t>(n_cycles));
  std::vector<std::uint32_t> step_us(static_cast<std::size_t>(n_cycles), 0);
  std::uint64_t status_count[6] = {};
  hal::MonotonicClock stopwatch;
  hal::LoopbackBus bus;
  hal::BusConfig bc;
  bc.joint_count = static_cast<std::size_t>(Loop::kDof);
  bc.cycle_period_us = period_us;
  const Q q0 = working_posture();
  for (int j = 0; j < Loop::kDof; ++j) bc.initial_position_rad[j] = q0[j];
  if (bus.configure(bc) != hal::Result::ok || bus.activate() != hal::Result::ok) {
    std::fprintf(stderr, "cfik_loop_jitter: loopback bus refused the configuration\n");
    return 1;
  }
  cfg.period_us = period_us;
  Loop loop(bus, stopwatch, cfg);
  SceneT scene;
  Inputs inputs;
  bool locked = false;
  if (lock) locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;

  std::printf("cfik_loop_jitter: iiwa7 compact, LoopbackBus, MonotonicClock; %llu cycles at %.0f Hz (period %u us)\n",
              static_cast<unsigned long long>(n_cycles), rate_hz, period_us);
  static const char* const kWarm[] = {"off", "always", "after_miss"};
  std::printf("warm start: %s, beta %.2f\n", kWarm[static_cast<int>(cfg.solver.track_warm_start)],
              cfg.solver.track_warm_beta);
  std::printf("scheduling: %s priority %d; mlockall: %s\n", policy_name(sched_getscheduler(0)),
              [] {
                sched_param sp{};
                return sched_getparam(0, &sp) == 0 ? sp.sched_priority : -1;
              }(),
              lock ? (locked ? "yes" : "failed") : "not requested");
  std::fflush(stdout);

  std::size_t k = 0;
  std::uint64_t t_start_us = 0;
  bool first = true;
  const cfik::LoopTiming timing = cfik::run_fixed_rate(
      clock, loop, scene, n_cycles,
      [&](std::uint64_t deadline_us, cfik::Target<double>& target, SceneT& sc) noexcept {
        if (first) {
          t_start_us = deadline_us;
          first = false;
        }
        inputs.fill(static_cast<double>(deadline_us - t_start_us) * 1e-6, target, sc);
      },
      [&](const Loop::CycleReport& r) noexcept {
        if (k < step_us.size()) step_us[k++] = r.step_us;
        const auto s = static_cast<std::size_t>(r.status);
        if (s < 6) ++status_count[s];
      });

  const cfik::ControlLoopCounters& c = loop.counters();
  std::printf("\nloop counters: cycles %llu, overruns %llu, holds %llu, invalid_inputs %llu, bus_errors %llu\n",
              static_cast<unsigned long long>(c.cycles), static_cast<unsigned long long>(c.overruns),
              static_cast<unsigned long long>(c.holds), static_cast<unsigned long long>(c.invalid_inputs),
              static_cast<unsigned long long>(c.bus_errors));
  std::printf("statuses: converged %llu, off_target %llu, evading %llu, hold %llu\n",
              static_cast<unsigned long long>(status_count[0]), static_cast<unsigned long long>(status_count[1]),
              static_cast<unsigned long long>(status_count[2]), static_cast<unsigned long long>(status_count[3]));
  std::printf("run_fixed_rate: cycles %llu, late_cycles (> 1 period) %llu, max lateness %llu us, mean lateness %.2f us\n",
              static_cast<unsigned long long>(timing.cycles), static_cast<unsigned long long>(timing.late_cycles),
              static_cast<unsigned long long>(timing.max_lateness_us),
              timing.cycles ? static_cast<double>(timing.sum_lateness_us) / static_cast<double>(timing.cycles) : 0.0);

  std::vector<std::uint64_t>& late = clock.samples();
  std::sort(late.begin(), late.end());
  std::printf("\nwake-up lateness (start - deadline), %zu cycles:\n", late.size());
  std::printf("  p50 %llu us, p99 %llu us, p99.9 %llu us, max %llu us\n",
              static_cast<unsigned long long>(percentile(late, 0.5)), static_cast<unsigned long long>(percentile(late, 0.99)),
              static_cast<unsigned long long>(percentile(late, 0.999)),
              static_cast<unsigned long long>(late.empty() ? 0 : late.back()));
  const std::uint64_t edges[] = {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000};
  std::uint64_t lo = 0;
  std::size_t i = 0;
  for (std::uint64_t hi : edges) {
    std::size_t n = 0;
    while (i < late.size() && late[i] < hi) ++i, ++n;
    std::printf("  [%5llu, %5llu) us %8zu  %7.3f %%\n", static_cast<unsigned long long>(lo),
                static_cast<unsigned long long>(hi), n, late.empty() ? 0.0 : 100.0 * n / late.size());
    lo = hi;
  }
  std::printf("  [%5llu,   inf) us %8zu  %7.3f %%\n", static_cast<unsigned long long>(lo), late.size() - i,
              late.empty() ? 0.0 : 100.0 * (late.size() - i) / late.size());

  step_us.resize(k);
  std::sort(step_us.begin(), step_us.end());
  std::printf("\nstep_us (the cycle's own work: read, track, write): median %u us, p99 %u us, p99.9 %u us, max %u us\n",
              percentile(step_us, 0.5), percentile(step_us, 0.99), percentile(step_us, 0.999),
              step_us.empty() ? 0u : step_us.back());
  return 0;
}
