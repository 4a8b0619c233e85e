#include "cfik_cell/cell.hpp"
#include "cfik_cell/free_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cfik_cell/geometry.hpp"
#include "cfik_cell/limit_check.hpp"

namespace cfik::cell {
namespace {

struct ArmRuntime {
  const ArmSpec* spec = nullptr;
  const ArmModelInfo* info = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::unique_ptr<ArmController> ctl;
  std::unique_ptr<ArmPath> path;
  const SphereSetView* avoid = nullptr;
  const SphereSetView* clear = nullptr;
  std::vector<Sphere> published_W;  ///< avoidance spheres with velocities, for the other arms
  std::vector<double> q_prev;
};

struct BodyRuntime {
  const BodySpec* spec = nullptr;
  std::vector<Sphere> spheres_W;
};

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

void spheres_at(const ArmRuntime& a, const SphereSetView& set, const std::vector<double>& q, std::vector<Sphere>& out_W) {
  std::vector<Eigen::Isometry3d> X_BL;
  Eigen::Isometry3d X_BE;
  a.info->fk(q, X_BL, X_BE);
  for (auto& X : X_BL) X = a.X_WB * X;
  sphere_centres(set, X_BL, out_W);
}

// The links of `arm` the report does not compare with `body` (-1: none).
int ignored_links_upto(const BodySpec& body, const std::string& arm) {
  if (body.ignore_arms.empty()) return body.ignore_arm_links_upto;
  for (const auto& a : body.ignore_arms) {
    if (a == arm) return body.ignore_arm_links_upto;
  }
  return -1;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

RunResult run_cell(const Scenario& sc, bool avoidance, const std::function<void(double)>& progress,
                   const BusFactory& bus_factory, const std::function<void(double)>& after_cycle,
                   const CellTrackProbe& track_probe) {
  RunResult res;
  res.scenario = sc.name;
  res.avoidance = avoidance;
  res.rate_hz = sc.rate_hz;
  res.duration_s = sc.duration_s;
  // The loop and the bus run on whole microseconds, so the cell's own time (people, targets,
  // the limit check) follows the rounded period: 1 / rate_hz would drift from them at rates
  // such as 600 Hz (1667 us). Exact for every rate whose period is whole microseconds.
  const auto period_us = static_cast<std::uint32_t>(std::lround(1e6 / sc.rate_hz));
  const double dt = static_cast<double>(period_us) / 1e6;
  const double cycles = cell_cycles(sc.duration_s, sc.rate_hz);
  // The programs check this before they call (a scenario from the loader always passes); the
  // cast below is undefined for a count beyond size_t, so it is not left to chance.
  if (!(cycles >= 1.0 && cycles <= kMaxCellCycles)) throw std::invalid_argument("run_cell: duration_s x rate_hz is out of range");
  const auto n_cycles = static_cast<std::size_t>(cycles);

  std::vector<ArmRuntime> arms(sc.arms.size());
  for (std::size_t i = 0; i < sc.arms.size(); ++i) {
    ArmRuntime& a = arms[i];
    a.spec = &sc.arms[i];
    a.info = find_arm_model(a.spec->model);
    a.X_WB = a.spec->base.isometry();
    ControllerConfig cc;
    cc.period_us = period_us;
    cc.avoidance = avoidance && a.spec->cfik;
    cc.lag_s = a.spec->lag_s;
    cc.tau_s = sc.tau_s;
    cc.gamma = sc.gamma;
    cc.margin_m = sc.margin_m;
    cc.track_iterations = sc.track_iterations;
    cc.track_fallback_iterations = sc.track_fallback_iterations;
    cc.track_warm_start = sc.track_warm_start;
    cc.track_warm_beta = sc.track_warm_beta;
    cc.start_q = a.spec->start_q;
    if (bus_factory) {
      const ArmSpec* spec = a.spec;
      cc.make_bus = [&bus_factory, spec](const hal::BusConfig& bc) { return bus_factory(*spec, bc); };
    }
    if (track_probe) {
      const std::string name = a.spec->name;
      cc.track_probe = [&track_probe, name](TrackReplay& r) { track_probe(name, r); };
    }
    a.ctl = a.info->make_controller(a.spec->avoidance_set, cc);
    if (!a.ctl) throw std::runtime_error("no controller for " + a.spec->model + "/" + a.spec->avoidance_set);
    a.path = std::make_unique<ArmPath>(*a.spec, *a.info, a.X_WB);
    a.avoid = a.info->find_sphere_set(a.spec->avoidance_set);
    a.clear = a.info->find_sphere_set(a.spec->clearance_set);
    a.q_prev = a.spec->start_q;
    spheres_at(a, *a.avoid, a.q_prev, a.published_W);
    res.arm_names.push_back(a.spec->name);
    res.clearance_sets.push_back(a.spec->name + ": " + a.spec->clearance_set);
  }
  res.arm_traces.resize(arms.size());

  std::vector<HumanPath> humans;
  for (const auto& h : sc.humans) {
    humans.emplace_back(h, *find_body_set("human", h.avoidance_set), *find_body_set("human", h.clearance_set));
    res.human_names.push_back(h.name);
    res.clearance_sets.push_back(h.name + ": " + h.clearance_set);
  }
  res.human_placements.resize(humans.size());

  std::vector<BodyRuntime> bodies(sc.bodies.size());
  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    bodies[b].spec = &sc.bodies[b];
    const SphereSetView* set = find_body_set(sc.bodies[b].model, sc.bodies[b].set);
    std::vector<Eigen::Isometry3d> X(1, sc.bodies[b].pose.isometry());
    sphere_centres(*set, X, bodies[b].spheres_W);
    res.clearance_sets.push_back(sc.bodies[b].name + ": " + sc.bodies[b].set);
    for (const auto& arm : sc.arms) {
      const int upto = ignored_links_upto(sc.bodies[b], arm.name);
      if (upto >= 0) res.clearance_ignored.push_back(arm.name + " links <= " + std::to_string(upto) + " against " + sc.bodies[b].name);
    }
  }

  for (const auto& b : sc.boxes) {
    StaticOutline o{b.name, "box", {}};
    const Eigen::Isometry3d X = b.pose.isometry();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      const Eigen::Vector3d p = X * corner.cwiseProduct(b.half_extents_m);
      o.xyr.emplace_back(p.x(), p.y(), 0.0);
    }
    res.statics.push_back(o);
  }
  for (const auto& c : sc.cylinders) {
    StaticOutline o{c.name, "cylinder", {}};
    const Eigen::Isometry3d X = c.pose.isometry();
    for (double end : {-1.0, 1.0}) {
      const Eigen::Vector3d p = X * Eigen::Vector3d(0, 0, end * c.half_length_m);
      o.xyr.emplace_back(p.x(), p.y(), c.radius_m);
    }
    res.statics.push_back(o);
  }
  for (const auto& b : bodies) {
    StaticOutline o{b.spec->name, "body", {}};
    for (const auto& s : b.spheres_W) o.xyr.emplace_back(s.p.x(), s.p.y(), s.r);
    res.statics.push_back(o);
  }

  // Body pairs tracked by the report.
  for (std::size_t i = 0; i < arms.size(); ++i) {
    for (std::size_t j = i + 1; j < arms.size(); ++j) res.pairs.push_back({sc.arms[i].name + "-" + sc.arms[j].name});
    for (const auto& h : sc.humans) res.pairs.push_back({sc.arms[i].name + "-" + h.name});
    for (const auto& b : sc.boxes) res.pairs.push_back({sc.arms[i].name + "-" + b.name});
    for (const auto& c : sc.cylinders) res.pairs.push_back({sc.arms[i].name + "-" + c.name});
    for (const auto& b : sc.bodies) res.pairs.push_back({sc.arms[i].name + "-" + b.name});
  }

  std::vector<std::vector<Sphere>> human_avoid(humans.size()), human_clear(humans.size());
  std::vector<std::vector<Sphere>> arm_clear(arms.size());
  std::vector<double> step_times;
  std::vector<bool> overflow_noted(arms.size(), false);

  for (std::size_t k = 0; k < n_cycles; ++k) {
    const double t = static_cast<double>(k) * dt;
    const auto now_us = static_cast<std::uint64_t>(k) * period_us;
    if (progress && k % static_cast<std::size_t>(std::max(1.0, sc.rate_hz)) == 0) progress(t);
    for (std::size_t h = 0; h < humans.size(); ++h) {
      humans[h].spheres_W(t, false, human_avoid[h]);
      humans[h].spheres_W(t, true, human_clear[h]);
      res.human_placements[h].push_back(humans[h].placement(t));
    }
    for (std::size_t i = 0; i < arms.size(); ++i) {
      ArmRuntime& a = arms[i];
      const Eigen::Isometry3d X_BW = a.X_WB.inverse();
      const Eigen::Matrix3d R_BW = X_BW.linear();
      a.ctl->clear_scene();
      bool ok = true;
      auto add_W = [&](const Sphere& s_W, int owner) {
        Sphere s_B = s_W;
        s_B.p = X_BW * s_W.p;
        s_B.v = R_BW * s_W.v;
        ok = a.ctl->add_sphere(s_B, owner) && ok;
      };
      for (const auto& hs : human_avoid) {
        for (const auto& s : hs) add_W(s, -1);
      }
      for (std::size_t j = 0; j < arms.size(); ++j) {
        if (j == i) continue;
        for (const auto& s : arms[j].published_W) add_W(s, static_cast<int>(j));
      }
      // The body's spheres are static obstacles; the arm's avoidance set must not contain spheres
      // that touch them by construction (docs/scenario-format.md, "Bodies").
      for (const auto& b : bodies) {
        for (const auto& s : b.spheres_W) add_W(s, -1);
      }
      for (const auto& b : sc.boxes) ok = a.ctl->add_box(X_BW * b.pose.isometry(), b.half_extents_m) && ok;
      for (const auto& c : sc.cylinders) ok = a.ctl->add_cylinder(X_BW * c.pose.isometry(), c.radius_m, c.half_length_m) && ok;
      if (!ok && !overflow_noted[i]) {
        res.notes.push_back("the scene of arm " + a.spec->name + " refused obstacles (capacity or invalid input): its solver did not see all of them");
        overflow_noted[i] = true;
      }
      // The target is where the path wants the end-effector at the end of this step.
      const Eigen::Isometry3d X_BT = X_BW * a.path->pose_W(t + dt);
      const CycleOutput out = a.ctl->cycle(now_us, X_BT);
      if (a.spec->cfik) step_times.push_back(out.step_us);  // the same arms in the CFIK-off run
      if (out.hold) ++res.holds;

      // Ground truth: the simulated joints now sit at the configuration of time t.
      const std::vector<double> q = a.ctl->actual_q();
      ArmTraceRow row;
      row.t_s = t;
      row.q = q;
      row.q_cmd = out.q_command;
      row.status = out.status;
      row.iterations = out.iterations;
      row.step_us = out.step_us;
      row.max_psi = out.max_psi;
      std::vector<Eigen::Isometry3d> X_BL;
      Eigen::Isometry3d X_BE;
      a.info->fk(q, X_BL, X_BE);
      const Eigen::Isometry3d X_WE = a.X_WB * X_BE;
      const Eigen::Isometry3d X_WT = a.path->pose_W(t);
      row.p_ee_W = X_WE.translation();
      row.p_target_W = X_WT.translation();
      row.ee_error_m = (row.p_target_W - row.p_ee_W).norm();
      row.ee_rot_error_rad = rotation_vector(X_WT.linear() * X_WE.linear().transpose()).norm();
      res.max_ee_error_m = std::max(res.max_ee_error_m, row.ee_error_m);
      for (int j = 0; j < a.info->dof; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        const double res_rad = uj < a.spec->position_resolution_rad.size() ? a.spec->position_resolution_rad[uj] : 0.0;
        const JointCycle jc{q[uj], a.q_prev[uj], out.q_command[uj], out.hold};
        const JointBounds jb{a.info->q_min[uj], a.info->q_max[uj], a.info->v_max[uj], res_rad};
        if (violates_limits(jc, jb, dt)) ++res.limit_violations;
      }
      a.q_prev = q;
      res.arm_traces[i].push_back(std::move(row));

      // Publish this arm's spheres for the others: where the command takes them, at what speed.
      std::vector<Sphere> now_W, next_W;
      spheres_at(a, *a.avoid, q, now_W);
      spheres_at(a, *a.avoid, out.q_command, next_W);
      for (std::size_t s = 0; s < now_W.size(); ++s) next_W[s].v = (next_W[s].p - now_W[s].p) / dt;
      a.published_W = next_W;
      spheres_at(a, *a.clear, q, arm_clear[i]);
    }

    // Exact clearance of every tracked pair at time t, with the dense sets.
    std::vector<double> row;
    std::size_t pi = 0;
    auto record = [&](double c) {
      BodyPair& p = res.pairs[pi++];
      if (c < p.min_clearance_m) {
        p.min_clearance_m = c;
        p.t_min_s = t;
      }
      // A clearance that is not a number proves nothing: it counts as a collision (the loader's
      // bounds should make it impossible; this keeps it from ever reading as safe).
      const bool colliding = !(c >= 0.0);
      if (std::isnan(c) && !p.nan_noted) {
        res.notes.push_back("the clearance of " + p.name + " is not a number at t = " + std::to_string(t) + " s: counted as a collision");
        p.nan_noted = true;
      }
      if (colliding) {
        ++p.collision_cycles;
        if (!p.in_collision) ++p.collision_events;
      }
      p.in_collision = colliding;
      row.push_back(c);
    };
    // The smallest of the gaps, NaN if any is NaN (std::min would drop it, and a pair whose
    // every gap is NaN would read +inf: "no sphere compared", safe).
    auto lower = [](double m, double gap) { return std::isnan(m) ? m : (!(gap >= m) ? gap : m); };
    auto min_sets = [&lower](const std::vector<Sphere>& a, const std::vector<Sphere>& b, int ignore_a_upto) {
      double m = std::numeric_limits<double>::infinity();
      for (const auto& x : a) {
        if (x.link >= 0 && x.link <= ignore_a_upto) continue;
        for (const auto& y : b) m = lower(m, sphere_gap(x.p, x.r, y.p, y.r));
      }
      return m;
    };
    for (std::size_t i = 0; i < arms.size(); ++i) {
      for (std::size_t j = i + 1; j < arms.size(); ++j) record(min_sets(arm_clear[i], arm_clear[j], -1));
      for (std::size_t h = 0; h < humans.size(); ++h) record(min_sets(arm_clear[i], human_clear[h], -1));
      for (const auto& b : sc.boxes) {
        double m = std::numeric_limits<double>::infinity();
        for (const auto& x : arm_clear[i]) m = lower(m, point_box_signed_distance(x.p, b.pose.isometry(), b.half_extents_m) - x.r);
        record(m);
      }
      for (const auto& c : sc.cylinders) {
        double m = std::numeric_limits<double>::infinity();
        for (const auto& x : arm_clear[i]) {
          m = lower(m, point_cylinder_signed_distance(x.p, c.pose.isometry(), c.radius_m, c.half_length_m) - x.r);
        }
        record(m);
      }
      for (const auto& b : bodies) record(min_sets(arm_clear[i], b.spheres_W, ignored_links_upto(*b.spec, sc.arms[i].name)));
    }
    res.times.push_back(t);
    res.clearance.push_back(std::move(row));
    if (after_cycle) after_cycle(t);
  }

  for (const auto& p : res.pairs) {
    res.collisions += p.collision_events;
    res.min_clearance_m = std::min(res.min_clearance_m, p.min_clearance_m);
  }
  // A person walking through a table or the robot is not a physical test of the arms.
  const FreeFloorCheck floor = free_floor_gap(sc, dt);
  if (floor.min_gap_m < 0.0) {
    res.notes.push_back(floor.human + " walks through " + floor.obstacle + " (overlap " + std::to_string(-floor.min_gap_m) + " m at t = " +
                        std::to_string(floor.t_s) + " s): the path is not on free floor");
  }
  res.step_us_median = median(step_times);
  if (!step_times.empty()) res.step_us_max = *std::max_element(step_times.begin(), step_times.end());
  return res;
}

}  // namespace cfik::cell
