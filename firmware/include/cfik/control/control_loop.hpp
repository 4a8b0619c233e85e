// cfik::ControlLoop: one arm's fixed-rate cycle on the HAL: read joint states, run the CFIK
// tracking step toward the current end-effector target, write joint commands. It owns the
// solver and every buffer; a cycle allocates nothing, throws nothing and calls no OS function
// itself (the bus and the stopwatch are HAL interfaces; their backends may).
//
// Safety rules of a cycle (docs/control-loop.md):
// - The bus reports retry or error, or a joint is unhealthy: no new target. The last command
//   the bus accepted is sent again (the hold position); the cycle counts a hold and names the
//   joint. Without such a command nothing is written (there is no trusted position to hold).
// - The solver reports hold or invalid_input: the arm is commanded to stay where it is.
// - Measured positions at most limit_tolerance_rad outside the limits (encoder quantisation,
//   lag) are clamped into the limits before the solver sees them. A non-finite measurement, or
//   one further outside, is refused: a bus error (a command computed from it could jump).
// - Every command written is within v_max dt of the reading itself (in double), and inside the
//   limits whenever that allows: a reading beyond a limit by more than v_max dt is commanded
//   back towards it by v_max dt.
// - A write the bus refuses is a hold: the hold position stays the last accepted command.
// - A bus configured for another period than the loop's is a bus error on every cycle.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"
#include "cfik/status.hpp"
#include "cfik_hal/clock.hpp"
#include "cfik_hal/joint_bus.hpp"

namespace cfik {

template <typename S>
struct ControlLoopConfig {
  std::uint32_t period_us = 10000;  ///< control period; dt of the tracking step
  SolverParams<S> solver{};
  bool avoidance = true;  ///< false: plain closed-loop IK (Algorithm 1), the scene is ignored
  /// A measured position at most this far outside its limit (rad) is clamped onto it for the
  /// solver; further outside it is refused (a bus error). The command is still within v_max dt
  /// of the reading (the loop bounds it again), and inside the limits unless the reading is
  /// further outside than v_max dt.
  double limit_tolerance_rad = 1e-3;
};

struct ControlLoopCounters {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;  ///< cycles whose own work took longer than the period
  std::uint64_t holds = 0;     ///< cycles that held (sent no fresh target)
  std::uint64_t bus_retries = 0;
  std::uint64_t bus_errors = 0;  ///< read errors, refused readings and period mismatches included
  std::uint64_t write_errors = 0;  ///< writes the bus refused (counted as holds too)
  std::uint64_t invalid_inputs = 0;
};

template <class Chain, class Spheres, typename S = double>
class ControlLoop {
 public:
  static constexpr int kDof = Chain::kDof;
  using Scalar = S;
  using SolverType = Solver<Chain, Spheres, S>;
  using JointVector = typename SolverType::JointVector;
  using Previous = typename SolverType::Previous;

  /// What one cycle did.
  struct CycleReport {
    Status status = Status::hold;
    hal::Result bus = hal::Result::ok;
    SolveResult<S> solve{};
    JointVector q_measured = JointVector::Zero();
    JointVector q_command = JointVector::Zero();
    /// What the track call was told about the loop's previous one (its warm start input;
    /// status invalid_input when there was none). A replay of the call needs it.
    Previous previous{};
    std::uint32_t step_us = 0;  ///< the cycle's own work, measured with the stopwatch (saturated)
    /// The cycle's own work took longer than the period. Its command was already written; it is
    /// as safe as any (within v_max dt of this cycle's reading) and reaches the drives late.
    bool overrun = false;
    int faulty_joint = -1;      ///< first joint whose health is not ok, -1 if none
    hal::JointHealth health = hal::JointHealth::ok;
    /// First joint whose reading was refused (not finite, or beyond a limit by more than
    /// limit_tolerance_rad), -1 if none. The read is then an error.
    int refused_joint = -1;
    /// The bus's cycle_period_us is not the loop's period_us; the cycle is then a bus error.
    bool period_mismatch = false;
    /// q_command went to the bus and the bus accepted it (it is now the hold position).
    bool sent = false;
    hal::Result write = hal::Result::ok;  ///< the bus's answer when a write was attempted
  };

  /// `bus` must be configured for kDof joints and active before the first cycle; `stopwatch`
  /// measures the cycle's own duration (a monotonic clock). Real-time safe: no (constructs the
  /// solver).
  ControlLoop(hal::JointBus& bus, hal::Clock& stopwatch, const ControlLoopConfig<S>& config) noexcept
      : bus_(bus), stopwatch_(stopwatch), config_(config), solver_(config.solver) {}

  /// One control cycle at nominal time now_us toward `target`, avoiding `scene` (in the arm's
  /// base frame B). Real-time safe: yes.
  template <class SceneT>
  const CycleReport& cycle(std::uint64_t now_us, const Target<S>& target, const SceneT& scene) noexcept {
    const std::uint64_t t0 = stopwatch_.now_us();
    ++counters_.cycles;
    report_ = CycleReport{};
    report_.bus = read_states(now_us);
    // The bus was configured for one period and the loop for another: one of the two is wrong
    // about the rate the cycles come at, and v_max dt (the loop's bound on every step, and the
    // CANopen master's bound on every target step) would be computed for the wrong dt. No
    // solver call; the hold rules below apply (a bus error).
    report_.period_mismatch = bus_.state() != hal::LifecycleState::unconfigured &&
                              bus_.config().cycle_period_us != config_.period_us;
    if (report_.period_mismatch) report_.bus = hal::Result::error;
    if (report_.bus == hal::Result::ok) {
      track(target, scene);
    } else {
      report_.status = Status::hold;
      for (int j = 0; j < kDof; ++j) {
        commands_[j].position_rad = have_command_ ? last_command_rad_[j] : static_cast<double>(report_.q_measured[j]);
        report_.q_command[j] = static_cast<S>(commands_[j].position_rad);
      }
      previous_.status = Status::invalid_input;  // no solver call this cycle: nothing to continue
      if (report_.bus == hal::Result::retry) ++counters_.bus_retries; else ++counters_.bus_errors;
    }
    // Counted before the write: a refused write turns the status into hold.
    if (report_.status == Status::invalid_input) ++counters_.invalid_inputs;
    // Without an accepted command there is no position to hold (a refused reading was replaced
    // by a placeholder): nothing is written, the drives keep their own position.
    if (report_.bus == hal::Result::ok || have_command_) write_commands(now_us);
    if (report_.status == Status::hold || report_.status == Status::invalid_input) ++counters_.holds;
    const std::uint64_t t1 = stopwatch_.now_us();
    const std::uint64_t step_us = t1 > t0 ? t1 - t0 : 0;
    report_.step_us = step_us > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(step_us);
    report_.overrun = step_us > config_.period_us;
    if (report_.overrun) ++counters_.overruns;
    return report_;
  }

  /// Real-time safe: yes.
  const ControlLoopCounters& counters() const noexcept { return counters_; }
  /// Real-time safe: yes.
  const CycleReport& last_report() const noexcept { return report_; }
  /// Real-time safe: yes.
  const ControlLoopConfig<S>& config() const noexcept { return config_; }
  /// The period as the solver's dt in seconds. Real-time safe: yes.
  S dt_s() const noexcept { return static_cast<S>(config_.period_us) * S(1e-6); }

 private:
  hal::Result read_states(std::uint64_t now_us) noexcept {
    // A read that fails before filling the states (an unconfigured bus) must not leave the last
    // cycle's values looking fresh.
    for (int j = 0; j < kDof; ++j) states_[j] = hal::JointState{std::numeric_limits<double>::quiet_NaN(), 0.0, hal::JointHealth::ok, 0};
    hal::Result r = bus_.read(now_us, states_, static_cast<std::size_t>(kDof));
    const double tol = config_.limit_tolerance_rad;
    for (int j = 0; j < kDof; ++j) {
      const hal::JointState& st = states_[j];
      const double lo = Chain::kQMin[static_cast<std::size_t>(j)];
      const double hi = Chain::kQMax[static_cast<std::size_t>(j)];
      // Written so that a NaN tolerance refuses every reading outside the limits.
      const bool refused = !std::isfinite(st.position_rad) || (st.position_rad < lo && !(lo - st.position_rad <= tol)) ||
                           (st.position_rad > hi && !(st.position_rad - hi <= tol));
      if (refused) {
        r = hal::Result::error;
        if (report_.refused_joint < 0) report_.refused_joint = j;
        report_.q_measured[j] = static_cast<S>(lo > 0.0 ? lo : (hi < 0.0 ? hi : 0.0));
      } else {
        const double clamped = st.position_rad < lo ? lo : (st.position_rad > hi ? hi : st.position_rad);
        report_.q_measured[j] = static_cast<S>(clamped);
      }
      if (st.health != hal::JointHealth::ok && report_.faulty_joint < 0) {
        report_.faulty_joint = j;
        report_.health = st.health;
      }
    }
    return r;
  }

  template <class SceneT>
  void track(const Target<S>& target, const SceneT& scene) noexcept {
    const JointVector& q_now = report_.q_measured;
    report_.previous = previous_;
    if (config_.avoidance) {
      report_.solve = solver_.track(target, q_now, scene, dt_s(), previous_, report_.q_command);
    } else {
      report_.solve = solver_.track(target, q_now, empty_scene_, dt_s(), previous_, report_.q_command);
    }
    report_.status = report_.solve.status;
    if (report_.status == Status::hold || report_.status == Status::invalid_input) {
      report_.q_command = q_now;
    }
    bound_by_reading();
    previous_.q_now = q_now;
    previous_.q_cmd = report_.q_command;
    previous_.status = report_.status;
  }

  // The solver's command is within v_max dt of q_measured, the reading clamped into the limits
  // and rounded to S. The drives must get one within v_max dt of the reading itself: a reading
  // 0.9 mrad beyond a limit at 1 kHz (v_max dt 1.7 mrad) otherwise got a command 1.5 v_max dt
  // away, and in float the clamped reading can round just outside the limit. So the command is
  // bounded again here, in double, into [reading -+ v_max dt] and the limits; where the two do
  // not meet (a reading beyond a limit by more than v_max dt) it is the reading moved v_max dt
  // back towards the limit. Fills commands_ and report_.q_command.
  void bound_by_reading() noexcept {
    const double dt = static_cast<double>(dt_s());
    for (int j = 0; j < kDof; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double read = states_[j].position_rad;  // finite and within the tolerance (read_states)
      const double vd = Chain::kVMax[u] * dt;
      const double lo = read - vd > Chain::kQMin[u] ? read - vd : Chain::kQMin[u];
      const double hi = read + vd < Chain::kQMax[u] ? read + vd : Chain::kQMax[u];
      double c = static_cast<double>(report_.q_command[j]);
      if (lo <= hi) {
        c = c < lo ? lo : (c > hi ? hi : c);
      } else {
        c = read > Chain::kQMax[u] ? read - vd : read + vd;
      }
      commands_[j].position_rad = c;
      report_.q_command[j] = static_cast<S>(c);
    }
  }

  void write_commands(std::uint64_t now_us) noexcept {
    // Only an active bus takes commands; the cycle still reports what it would have sent. While
    // it is not active the drives are not ours (they may be moved), so nothing sent before is a
    // position to hold after it is activated again.
    if (bus_.state() != hal::LifecycleState::active) {
      have_command_ = false;
      previous_.status = Status::invalid_input;  // the command was not carried out
      return;
    }
    report_.write = bus_.write(now_us, commands_, static_cast<std::size_t>(kDof));
    if (report_.write == hal::Result::ok) {
      report_.sent = true;
      for (int j = 0; j < kDof; ++j) last_command_rad_[j] = commands_[j].position_rad;
      have_command_ = true;
      return;
    }
    // The drives did not take it: they keep the last accepted command, which stays the hold
    // position, and the cycle is a hold.
    ++counters_.write_errors;
    report_.status = Status::hold;
    previous_.status = Status::invalid_input;
  }

  hal::JointBus& bus_;
  hal::Clock& stopwatch_;
  ControlLoopConfig<S> config_;
  SolverType solver_;
  Scene<S, 1, 1, 1> empty_scene_{};
  hal::JointState states_[static_cast<std::size_t>(kDof)]{};
  hal::JointCommand commands_[static_cast<std::size_t>(kDof)]{};
  double last_command_rad_[static_cast<std::size_t>(kDof)]{};  // the last command the bus accepted
  Previous previous_{};  // the last track call, for the next one's warm start
  bool have_command_ = false;
  ControlLoopCounters counters_{};
  CycleReport report_{};
};

/// Timing of a fixed-rate run: how late each cycle started relative to its absolute deadline.
struct LoopTiming {
  std::uint64_t cycles = 0;
  std::uint64_t late_cycles = 0;  ///< started more than one period after their deadline
  std::uint64_t max_lateness_us = 0;
  std::uint64_t sum_lateness_us = 0;
};

/// Runs `n_cycles` cycles at the loop's period on `clock` with absolute deadlines (a late
/// cycle does not shift later ones). `provider(now_us, target, scene)` fills the cycle's target
/// and scene; `after(report)` sees every report. Real-time safe: yes if provider and after are.
template <class Loop, class SceneT, class Provider, class After>
LoopTiming run_fixed_rate(hal::Clock& clock, Loop& loop, SceneT& scene, std::uint64_t n_cycles,
                          Provider&& provider, After&& after) noexcept {
  LoopTiming timing{};
  const std::uint64_t period = loop.config().period_us;
  std::uint64_t deadline = clock.now_us();
  Target<typename Loop::Scalar> target{};
  for (std::uint64_t k = 0; k < n_cycles; ++k) {
    clock.sleep_until_us(deadline);
    const std::uint64_t start = clock.now_us();
    const std::uint64_t late = start > deadline ? start - deadline : 0;
    timing.max_lateness_us = late > timing.max_lateness_us ? late : timing.max_lateness_us;
    timing.sum_lateness_us += late;
    if (late > period) ++timing.late_cycles;
    provider(deadline, target, scene);
    after(loop.cycle(deadline, target, scene));
    ++timing.cycles;
    deadline += period;
  }
  return timing;
}

}  // namespace cfik
