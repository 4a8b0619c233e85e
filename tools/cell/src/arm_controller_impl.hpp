// The one template behind every ArmController and ArmModelInfo: a ControlLoop over a generated
// Chain and sphere Set, on a LoopbackBus. Included only by src/models_*.cpp.
#pragma once

#include <chrono>
#include <stdexcept>

#include "cfik/control/control_loop.hpp"
#include "cfik/scene.hpp"
#include "cfik_cell/arm_registry.hpp"
#include "cfik_hal/loopback/loopback_bus.hpp"
#include "cfik_hal/posix/monotonic_clock.hpp"

namespace cfik::cell {

inline constexpr int kCellMaxSpheres = 256;

template <class Chain, class Set>
class ArmControllerImpl final : public ArmController {
 public:
  using Loop = ControlLoop<Chain, Set, double>;

  explicit ArmControllerImpl(const ControllerConfig& c)
      : bus_(make_bus(c)), loop_(*bus_, stopwatch_, loop_config(c)), probe_(c.track_probe) {
    if (probe_) replay_ = std::make_unique<Replay>(loop_config(c).solver);
  }

  void clear_scene() override { scene_.clear(); }

  bool add_sphere(const Sphere& s, int owner) override {
    SphereObstacle<double> o{};
    o.p_B = s.p;
    o.radius_m = s.r;
    o.v_B = s.v;
    o.owner = static_cast<std::int16_t>(owner);
    return scene_.add_sphere(o) == AddResult::ok;
  }

  bool add_box(const Eigen::Isometry3d& X_BO, const Eigen::Vector3d& h) override {
    BoxObstacle<double> b{};
    b.X_BO.R = X_BO.linear();
    b.X_BO.p = X_BO.translation();
    b.half_extents_m = h;
    return scene_.add_box(b) == AddResult::ok;
  }

  bool add_cylinder(const Eigen::Isometry3d& X_BO, double radius_m, double half_length_m) override {
    CylinderObstacle<double> c{};
    c.X_BO.R = X_BO.linear();
    c.X_BO.p = X_BO.translation();
    c.radius_m = radius_m;
    c.half_length_m = half_length_m;
    return scene_.add_cylinder(c) == AddResult::ok;
  }

  CycleOutput cycle(std::uint64_t now_us, const Eigen::Isometry3d& X_BT) override {
    Target<double> target;
    target.X_BT.R = X_BT.linear();
    target.X_BT.p = X_BT.translation();
    const auto& rep = loop_.cycle(now_us, target, scene_);
    if (probe_ && loop_.config().avoidance && rep.bus == hal::Result::ok) {
      replay_->load(target, rep, scene_, loop_.dt_s());
      probe_(*replay_);
    }
    CycleOutput out;
    out.status = to_string(rep.status);
    out.q_measured.assign(rep.q_measured.data(), rep.q_measured.data() + Chain::kDof);
    out.q_command.assign(rep.q_command.data(), rep.q_command.data() + Chain::kDof);
    out.iterations = rep.solve.iterations;
    out.step_us = static_cast<double>(rep.step_us);
    out.max_psi = rep.solve.max_psi;
    out.active_pairs = rep.solve.active_pairs;
    out.hold = rep.status == Status::hold || rep.status == Status::invalid_input;
    return out;
  }

  std::vector<double> actual_q() const override {
    std::vector<double> q(static_cast<std::size_t>(Chain::kDof));
    const auto* loopback = dynamic_cast<const hal::LoopbackBus*>(bus_.get());
    for (int j = 0; j < Chain::kDof; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      q[uj] = loopback ? loopback->actual_position_rad(uj) : static_cast<double>(loop_.last_report().q_measured[j]);
    }
    return q;
  }

 private:
  using Report = typename Loop::CycleReport;
  using SceneT = Scene<double, kCellMaxSpheres, 16, 16>;

  // The loop's track call of one cycle, on a solver of its own (the loop's is private to it).
  class Replay final : public TrackReplay {
   public:
    explicit Replay(const SolverParams<double>& params) : solver_(params) {}

    void load(const Target<double>& target, const Report& rep, const SceneT& scene, double dt_s) {
      target_ = target;
      rep_ = &rep;
      scene_ = &scene;
      dt_s_ = dt_s;
    }
    void run() override { result_ = solver_.track(target_, rep_->q_measured, *scene_, dt_s_, rep_->previous, q_cmd_); }
    bool reproduced() const override {
      const bool same = result_.status == rep_->solve.status && result_.iterations == rep_->solve.iterations;
      // On hold / invalid_input the loop sends q_measured, not the solver's command.
      const bool moved = rep_->status != Status::hold && rep_->status != Status::invalid_input;
      return same && (!moved || q_cmd_ == rep_->q_command);
    }
    const char* status() const override { return to_string(result_.status); }
    int iterations() const override { return result_.iterations; }
    int pairs_in_region() const override { return result_.pairs_in_region; }

   private:
    typename Loop::SolverType solver_;
    Target<double> target_{};
    const Report* rep_ = nullptr;
    const SceneT* scene_ = nullptr;
    double dt_s_ = 0.0;
    SolveResult<double> result_{};
    typename Loop::JointVector q_cmd_ = Loop::JointVector::Zero();
  };

  static std::unique_ptr<hal::JointBus> make_bus(const ControllerConfig& c) {
    hal::BusConfig bc;
    bc.joint_count = static_cast<std::size_t>(Chain::kDof);
    bc.cycle_period_us = c.period_us;
    for (int j = 0; j < Chain::kDof; ++j) bc.initial_position_rad[j] = c.start_q.at(static_cast<std::size_t>(j));
    if (c.make_bus) {
      if (auto bus = c.make_bus(bc)) {
        if (bus->state() != hal::LifecycleState::active) throw std::runtime_error("the joint bus factory gave an inactive bus");
        return bus;
      }
    }
    auto bus = std::make_unique<hal::LoopbackBus>();
    if (bus->set_lag_time_constant(c.lag_s) != hal::Result::ok || bus->configure(bc) != hal::Result::ok ||
        bus->activate() != hal::Result::ok) {
      throw std::runtime_error("loopback bus refused the configuration");
    }
    return bus;
  }

  static ControlLoopConfig<double> loop_config(const ControllerConfig& c) {
    ControlLoopConfig<double> lc;
    lc.period_us = c.period_us;
    lc.avoidance = c.avoidance;
    lc.solver.tau_s = c.tau_s;
    lc.solver.gamma = c.gamma;
    lc.solver.margin_m = c.margin_m;
    if (c.track_iterations > 0) {
      lc.solver.track_iterations = c.track_iterations;
      lc.solver.track_fallback_iterations = c.track_iterations;
    }
    if (c.track_fallback_iterations >= 0) lc.solver.track_fallback_iterations = c.track_fallback_iterations;
    if (c.track_warm_start >= 0) lc.solver.track_warm_start = static_cast<WarmStart>(c.track_warm_start);
    if (c.track_warm_beta > 0.0) lc.solver.track_warm_beta = c.track_warm_beta;
    return lc;
  }

  std::unique_ptr<hal::JointBus> bus_;
  hal::MonotonicClock stopwatch_;
  Loop loop_;
  SceneT scene_;
  TrackProbe probe_;
  std::unique_ptr<Replay> replay_;
};

template <class Chain, class Frames>
void fill_frames(const Frames& f, std::vector<Eigen::Isometry3d>& X_BL, Eigen::Isometry3d& X_BE) {
  X_BL.resize(static_cast<std::size_t>(Chain::kDof + 1));
  for (int k = 0; k <= Chain::kDof; ++k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = f.R_BL[static_cast<std::size_t>(k)];
    X.translation() = f.p_BL[static_cast<std::size_t>(k)];
    X_BL[static_cast<std::size_t>(k)] = X;
  }
  X_BE = Eigen::Isometry3d::Identity();
  X_BE.linear() = f.R_BE;
  X_BE.translation() = f.p_BE;
}

}  // namespace cfik::cell
