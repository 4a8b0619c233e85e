#include "step_program.hpp"

#include <cmath>

#include <Eigen/Core>

#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/solver.hpp"
#include "cfik/status.hpp"

namespace cfik::baremetal {
namespace {

namespace arm = cfik::model::iiwa7;
namespace spheres = cfik::model::iiwa7::spheres_compact;

// The fixed scene, in the arm's base frame B (m, rad): a configuration well inside the limits
// and three obstacle spheres around the arm's workspace.
constexpr double kQ[arm::kDof] = {0.3, -0.5, 0.2, 1.2, -0.4, 0.7, 0.1};
struct Obstacle {
  double x, y, z, radius;
};
constexpr Obstacle kObstacles[] = {
    {0.45, 0.10, 0.60, 0.10},
    {0.30, -0.30, 0.90, 0.08},
    {-0.20, 0.40, 0.30, 0.12},
};
constexpr int kObstacleCount = static_cast<int>(sizeof(kObstacles) / sizeof(kObstacles[0]));

// The tracking run: control steps of kDt from kQ toward the start pose moved by
// kTargetOffset (orientation kept), beside a static box (a table under the end-effector) and a
// hand-sized sphere moving slowly away on the far side of the arm.
constexpr int kFreeCycles = 10;   // first without obstacles (Algorithm 1's step) ...
constexpr int kSceneCycles = 15;  // ... then with the scene (Algorithm 2's step)
constexpr double kDt = 0.01;
constexpr double kTargetOffset[3] = {0.05, 0.08, -0.05};
constexpr double kHandStart[3] = {0.50, 0.60, 1.10};
constexpr double kHandVelocity[3] = {-0.10, -0.05, 0.0};
constexpr double kHandRadius = 0.06;

using Scene = cfik::Scene<double, 4, 2, 2>;
using Solver = cfik::Solver<arm::Chain, spheres::Set, double>;

bool all_finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// Prints "key v..." and folds the finiteness of the numbers into ok.
void line(Console& out, const char* key, const double* v, int n, bool& ok) noexcept {
  out.text(key);
  out.reals(v, n);
  out.text("\n");
  ok = ok && all_finite(v, n);
}

}  // namespace

int run_step_program(Console& out) noexcept {
  bool ok = true;
  out.text("cfik-step 1 model iiwa7 spheres compact\n");

  arm::JointVector<double> q;
  for (int j = 0; j < arm::kDof; ++j) q[j] = kQ[j];
  line(out, "q", q.data(), arm::kDof, ok);

  arm::Frames<double> frames;
  arm::link_frames(q, frames);

  Eigen::Matrix<double, 4, 4> X_BE;
  arm::ee_pose(frames, X_BE);
  // Row by row, so the printed order does not depend on Eigen's storage order.
  for (int r = 0; r < 3; ++r) {
    const double row[4] = {X_BE(r, 0), X_BE(r, 1), X_BE(r, 2), X_BE(r, 3)};
    line(out, "X_BE", row, 4, ok);
  }

  arm::Jacobian<double> J_BE;
  arm::jacobian(frames, J_BE);
  for (int r = 0; r < 6; ++r) {
    double row[arm::kDof];
    for (int c = 0; c < arm::kDof; ++c) row[c] = J_BE(r, c);
    line(out, "J_BE", row, arm::kDof, ok);
  }

  spheres::Centres<double> p_BS;
  spheres::centres(frames, p_BS);
  for (int s = 0; s < spheres::kSpheres; ++s) {
    const double p[3] = {p_BS(0, s), p_BS(1, s), p_BS(2, s)};
    line(out, "p_BS", p, 3, ok);
  }

  // Signed clearance (m) of every obstacle to its nearest arm sphere, and that sphere's index.
  for (int k = 0; k < kObstacleCount; ++k) {
    const Obstacle& o = kObstacles[k];
    double best = 1e300;
    int best_sphere = -1;
    for (int s = 0; s < spheres::kSpheres; ++s) {
      const double dx = p_BS(0, s) - o.x;
      const double dy = p_BS(1, s) - o.y;
      const double dz = p_BS(2, s) - o.z;
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) -
                         spheres::kRadius[static_cast<unsigned>(s)] - o.radius;
      if (gap < best) {
        best = gap;
        best_sphere = s;
      }
    }
    out.text("clearance ");
    out.integer(k);
    out.text(" ");
    out.integer(best_sphere);
    line(out, "", &best, 1, ok);
  }

  // The CFIK tracking step, cycle after cycle (the command becomes the next measured state).
  Scene scene;
  cfik::SphereObstacle<double> hand;
  hand.p_B = Eigen::Vector3d(kHandStart[0], kHandStart[1], kHandStart[2]);
  hand.v_B = Eigen::Vector3d(kHandVelocity[0], kHandVelocity[1], kHandVelocity[2]);
  hand.radius_m = kHandRadius;
  cfik::BoxObstacle<double> table;
  table.X_BO.p = Eigen::Vector3d(-0.5, -0.2, 0.05);
  table.half_extents_m = Eigen::Vector3d(0.3, 0.3, 0.05);
  ok = ok && scene.add_sphere(hand) == cfik::AddResult::ok && scene.add_box(table) == cfik::AddResult::ok;

  cfik::Target<double> target;
  target.X_BT.R = X_BE.block<3, 3>(0, 0);
  target.X_BT.p = X_BE.block<3, 1>(0, 3) + Eigen::Vector3d(kTargetOffset[0], kTargetOffset[1], kTargetOffset[2]);

  Solver solver;
  Solver::JointVector q_now = q;
  Solver::JointVector q_cmd = q;
  cfik::SolveResult<double> r;
  for (int k = 0; k < kFreeCycles + kSceneCycles; ++k) {
    const bool with_scene = k >= kFreeCycles;
    r = with_scene ? solver.track(target, q_now, scene, kDt, q_cmd) : solver.track(target, q_now, kDt, q_cmd);
    out.text(with_scene ? "track_scene " : "track ");
    out.integer(k);
    out.text(" ");
    out.text(cfik::to_string(r.status));
    out.text(" ");
    out.integer(r.iterations);
    line(out, "", q_cmd.data(), arm::kDof, ok);
    // The solver's own tests judge its statuses; here only an input error is a failure.
    ok = ok && r.status != cfik::Status::invalid_input;
    q_now = q_cmd;
    hand.p_B += kDt * hand.v_B;
    ok = ok && scene.set_sphere(0, hand) == cfik::AddResult::ok;
  }
  // max_psi is -inf when no pair is in a neighbour region (printed "-big"), so it is not part of
  // the finiteness check.
  const double final_errors[2] = {r.pos_err_m, r.rot_err_rad};
  out.text("track_final ");
  out.text(cfik::to_string(r.status));
  out.text(" ");
  out.integer(r.active_pairs);
  out.text(" ");
  out.real(r.max_psi);
  line(out, "", final_errors, 2, ok);

  // Plausibility: the end-effector of an 1.266 m arm is within its reach of the base.
  const double reach = X_BE.block<3, 1>(0, 3).norm();
  ok = ok && reach > 0.0 && reach < 1.3;
  out.text(ok ? "result ok\n" : "result FAILED\n");
  return ok ? 0 : 1;
}

}  // namespace cfik::baremetal
