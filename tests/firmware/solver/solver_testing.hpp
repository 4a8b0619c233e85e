// Shared helpers of the solver tests: the arms under test (typed tests), an independent FK
// (plain 4x4 DH products from the model's DH constants, not the generated link_frames), random
// configurations, and case counts (fewer in the sanitizer build).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/scene.hpp"
#include "cfik/solver/constraints.hpp"
#include "cfik/solver/rng.hpp"
#include "cfik/solver/solver.hpp"

namespace cfik_test {

// Fewer random scenes where the tests run slowly: the sanitizer build (no NDEBUG) and qemu-user
// (CFIK_TEST_EMULATED, the ARM-Linux cross builds; docs/cross.md).
// kEvadeRuns / kEvadeCleanMin: Track.EvadesFromInsideTheMarginOfAStaticSphere (see there).
#if defined(NDEBUG) && !defined(CFIK_TEST_EMULATED)
constexpr int kSolveTargets = 500;
constexpr int kPropertyScenes = 400;
constexpr int kEvadeRuns = 48;
constexpr int kEvadeCleanMin = 8;
#else
constexpr int kSolveTargets = 500;
constexpr int kPropertyScenes = 60;
constexpr int kEvadeRuns = 24;
constexpr int kEvadeCleanMin = 2;
#endif

/// One arm under test: the generated namespace's constants and types.
template <class ChainT, class SpheresT, typename Scalar, int kConv>
struct ArmCase {
  using Chain = ChainT;
  using Spheres = SpheresT;
  using S = Scalar;
  static constexpr int kConvention = kConv;  // 0 = standard DH
};

namespace br = cfik::model::baxter_right;
namespace iw = cfik::model::iiwa7;

struct BaxterD : ArmCase<br::Chain, br::spheres_compact::Set, double, 0> {
  static constexpr const auto& kA = br::kDhA;
  static constexpr const auto& kAlpha = br::kDhAlpha;
  static constexpr const auto& kD = br::kDhD;
  static constexpr const auto& kOffset = br::kDhOffset;
  static constexpr const auto& kX_B0 = br::kX_B0;
  static constexpr const auto& kX_NE = br::kX_NE;
  static constexpr const auto& kCentre_L = br::spheres_compact::kCentre_L;  // of Spheres, in its link frame (m)
};
struct BaxterF : BaxterD {
  using S = float;
};
struct IiwaD : ArmCase<iw::Chain, iw::spheres_compact::Set, double, 0> {
  static constexpr const auto& kA = iw::kDhA;
  static constexpr const auto& kAlpha = iw::kDhAlpha;
  static constexpr const auto& kD = iw::kDhD;
  static constexpr const auto& kOffset = iw::kDhOffset;
  static constexpr const auto& kX_B0 = iw::kX_B0;
  static constexpr const auto& kX_NE = iw::kX_NE;
  static constexpr const auto& kCentre_L = iw::spheres_compact::kCentre_L;  // of Spheres, in its link frame (m)
};
struct IiwaF : IiwaD {
  using S = float;
};

inline Eigen::Matrix4d from_row_major(const std::array<double, 16>& a) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a[static_cast<std::size_t>(4 * r + c)];
  return m;
}

/// X_BL of every link frame k = 0..n (frame 0 = X_B0, frame k = X_B0 A_1 ... A_k) by standard
/// DH products, in double whatever S the solver used.
template <class Arm, class Q>
std::array<Eigen::Matrix4d, Arm::Chain::kDof + 1> independent_link_frames(const Q& q) {
  std::array<Eigen::Matrix4d, Arm::Chain::kDof + 1> X_BL;
  X_BL[0] = from_row_major(Arm::kX_B0);
  for (int i = 0; i < Arm::Chain::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double th = static_cast<double>(q[i]) + Arm::kOffset[k];
    const double ct = std::cos(th), st = std::sin(th);
    const double ca = std::cos(Arm::kAlpha[k]), sa = std::sin(Arm::kAlpha[k]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, Arm::kA[k] * ct,  //
        st, ct * ca, -ct * sa, Arm::kA[k] * st,   //
        0, sa, ca, Arm::kD[k],                    //
        0, 0, 0, 1;
    X_BL[k + 1] = X_BL[k] * A;
  }
  return X_BL;
}

/// Sphere centres of q (m, in B) from independent_link_frames and the sphere set's link
/// indices and link-frame centres (model data, not the generated centres()).
template <class Arm, class Q>
Eigen::Matrix<double, 3, Arm::Spheres::kSpheres> independent_centres(const Q& q) {
  const auto X_BL = independent_link_frames<Arm>(q);
  Eigen::Matrix<double, 3, Arm::Spheres::kSpheres> c;
  for (int k = 0; k < Arm::Spheres::kSpheres; ++k) {
    const auto u = static_cast<std::size_t>(k);
    const Eigen::Matrix4d& X = X_BL[static_cast<std::size_t>(Arm::Spheres::kLink[u])];
    const Eigen::Vector3d c_L(Arm::kCentre_L[u][0], Arm::kCentre_L[u][1], Arm::kCentre_L[u][2]);
    c.col(k) = X.topLeftCorner<3, 3>() * c_L + X.topRightCorner<3, 1>();
  }
  return c;
}

/// X_BE by standard DH products, in double whatever S the solver used.
template <class Arm, class Q>
Eigen::Matrix4d independent_fk(const Q& q) {
  return independent_link_frames<Arm>(q)[static_cast<std::size_t>(Arm::Chain::kDof)] * from_row_major(Arm::kX_NE);
}

/// ||[p_T - p_E; log(R_T R_E^T)]||_2 and its parts, in double.
struct PoseErr {
  double pos;
  double rot;
  double norm() const { return std::sqrt(pos * pos + rot * rot); }
};
inline PoseErr pose_err(const Eigen::Matrix4d& X_BT, const Eigen::Matrix4d& X_BE) {
  const Eigen::Matrix3d R = X_BT.topLeftCorner<3, 3>() * X_BE.topLeftCorner<3, 3>().transpose();
  const Eigen::AngleAxisd aa(R);
  return {(X_BT.topRightCorner<3, 1>() - X_BE.topRightCorner<3, 1>()).norm(), std::abs(aa.angle())};
}

template <class Arm>
typename cfik::Solver<typename Arm::Chain, typename Arm::Spheres, typename Arm::S>::JointVector random_q(
    cfik::Rng& rng, double shrink = 0.0) {
  using Chain = typename Arm::Chain;
  typename cfik::Solver<typename Arm::Chain, typename Arm::Spheres, typename Arm::S>::JointVector q;
  for (int i = 0; i < Chain::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double lo = Chain::kQMin[k], hi = Chain::kQMax[k], m = shrink * (hi - lo);
    q[i] = static_cast<typename Arm::S>(rng.uniform(lo + m, hi - m));
  }
  return q;
}

template <class Arm>
typename cfik::Solver<typename Arm::Chain, typename Arm::Spheres, typename Arm::S>::JointVector mid_q() {
  using Chain = typename Arm::Chain;
  typename cfik::Solver<typename Arm::Chain, typename Arm::Spheres, typename Arm::S>::JointVector q;
  for (int i = 0; i < Chain::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = static_cast<typename Arm::S>(0.5 * (Chain::kQMin[k] + Chain::kQMax[k]));
  }
  return q;
}

/// The target pose of configuration q (from the independent FK), in the solver's scalar.
template <class Arm, class Q>
cfik::Target<typename Arm::S> target_of(const Q& q) {
  using S = typename Arm::S;
  const Eigen::Matrix4d X = independent_fk<Arm>(q);
  cfik::Target<S> t;
  // Re-orthonormalise in S so that the rotation passes the 1e-6 check in float.
  const Eigen::Quaterniond qd(Eigen::Matrix3d(X.topLeftCorner<3, 3>()));
  t.X_BT.R = qd.normalized().cast<S>().toRotationMatrix();
  t.X_BT.p = X.topRightCorner<3, 1>().cast<S>();
  return t;
}

template <class Q>
bool inside_limits(const Q& q, const std::array<double, Q::RowsAtCompileTime>& lo,
                   const std::array<double, Q::RowsAtCompileTime>& hi) {
  for (int i = 0; i < Q::RowsAtCompileTime; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double v = static_cast<double>(q[i]);
    if (!(v >= lo[k] && v <= hi[k])) return false;
  }
  return true;
}

/// Sphere centres of q, in double.
template <class Arm, class Q>
Eigen::Matrix<double, 3, Arm::Spheres::kSpheres> centres_of(const Q& q) {
  using Chain = typename Arm::Chain;
  Eigen::Matrix<double, Chain::kDof, 1> qd;
  for (int i = 0; i < Chain::kDof; ++i) qd[i] = static_cast<double>(q[i]);
  typename Chain::template Frames<double> f;
  Chain::link_frames(qd, f);
  Eigen::Matrix<double, 3, Arm::Spheres::kSpheres> c;
  Arm::Spheres::centres(f, c);
  return c;
}

/// Every joint of q_cmd inside the position limits and within vmax dt of q_now.
template <class Q, class Chain>
void expect_step_ok(const Q& q_now, const Q& q_cmd, double dt) {
  for (int i = 0; i < Chain::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_LE(std::abs(static_cast<double>(q_cmd[i]) - static_cast<double>(q_now[i])), Chain::kVMax[k] * static_cast<double>(static_cast<typename Q::Scalar>(dt)) + 1e-12);
    EXPECT_GE(static_cast<double>(q_cmd[i]), Chain::kQMin[k]);
    EXPECT_LE(static_cast<double>(q_cmd[i]), Chain::kQMax[k]);
  }
}

/// How far independent_centres may lie from the generated centres (centres_of) that the solver
/// uses: the generated code's constants are rounded (measured up to 5e-9 m, 2026-12-24). The
/// brute-force checks take the independent centres and add this to their tolerance.
inline constexpr double kFkAgree_m = 1e-8;

/// Worst psi of the step q_now -> q_cmd (v_m = (p_m(q_cmd) - p_m(q_now)) / dt), every pair, in
/// double: computed here at the returned command, not taken from the solver's report. With
/// ConstraintConfig's tau (2 s) and nr_factor (5), the solver's defaults: for a solver with
/// other values, pass them here first.
template <class Arm, class Q, class SceneT>
double step_psi(const Q& q_now, const Q& q_cmd, const SceneT& scene, double dt, double margin) {
  using Chain = typename Arm::Chain;
  using S = typename Arm::S;
  cfik::ConstraintConfig<S> cfg;
  cfg.dt_s = static_cast<S>(dt);
  cfg.margin_m = static_cast<S>(margin);
  Eigen::Matrix<S, Chain::kDof, 1> g;
  return static_cast<double>(cfik::constraint_gradient<Chain, typename Arm::Spheres>(q_cmd, q_now, scene, cfg, g).psi_max);
}

/// Worst psi of the arm at q when it holds (v_m = 0), every pair, in double.
template <class Arm, class Q, class SceneT>
double hold_psi(const Q& q, const SceneT& scene, double dt, double margin) {
  return step_psi<Arm>(q, q, scene, dt, margin);
}

/// The status invariants of one track step against a single moving sphere of radius r_A that is
/// at p_A_next at the end of the step: converged / off_target leave no overlap there (c_cmd: the
/// sphere centres at q_cmd, independent_centres, up to kFkAgree_m), evading lowers the worst psi below holding's (psi_cmd:
/// step_psi at the returned command; psi_hold: hold_psi at q_now; the report's max_psi must be
/// the psi of the command it came with), hold returns q_now; any other status fails. The two
/// psi are computed by different code (the solver's evaluation, constraint_gradient here) and
/// may differ by rounding, so the drop is required up to 1e-12 m/s in double and 1e-5 in float. Fatal failures return from here only: call it under ASSERT_NO_FATAL_FAILURE.
template <class Arm, class Q>
void expect_single_sphere_step(const cfik::SolveResult<typename Arm::S>& r, const Q& q_now, const Q& q_cmd,
                               const Eigen::Matrix<double, 3, Arm::Spheres::kSpheres>& c_cmd,
                               const Eigen::Vector3d& p_A_next, double r_A, double psi_hold, double psi_cmd) {
  using Spheres = typename Arm::Spheres;
  const double tol = sizeof(typename Arm::S) == 8 ? 1e-9 : 1e-5;
  switch (r.status) {
    case cfik::Status::converged:
    case cfik::Status::off_target:
      for (int k = 0; k < Spheres::kSpheres; ++k) {
        ASSERT_GT((c_cmd.col(k) - p_A_next).norm(), Spheres::kRadius[std::size_t(k)] + r_A - kFkAgree_m) << "sphere " << k;
      }
      break;
    case cfik::Status::evading:
      EXPECT_GT(psi_hold, 0.0);
      EXPECT_NEAR(static_cast<double>(r.max_psi), psi_cmd, tol) << "the report's psi is not the command's";
      if (sizeof(typename Arm::S) == 8) {
        // 1e-12 m/s: the rounding of two code paths, far below any drop that matters.
        EXPECT_LT(psi_cmd, psi_hold + 1e-12) << "evading does not lower the worst psi";
      } else {
        EXPECT_LT(psi_cmd, psi_hold + tol) << "evading does not lower the worst psi";
      }
      break;
    case cfik::Status::hold:
      EXPECT_EQ(q_cmd, q_now);
      break;
    default:
      ADD_FAILURE() << cfik::to_string(r.status);
  }
}

/// Smallest surface gap (m) over t in [0, tau_s] between a robot sphere at p_now moving at the
/// step velocity (p_cmd - p_now) / dt_s and an obstacle sphere at p_O moving at v_O, minus the
/// radius sum R (m, margin included): min_t ||c + t w|| - R with c = p_now - p_O and
/// w = (p_cmd - p_now) / dt_s - v_O, exact (the square is a quadratic in t, minimised at
/// -c.w / w.w clamped into [0, tau_s]). Negative: the pair comes within R during the window.
inline double gap_over_tau(const Eigen::Vector3d& p_now, const Eigen::Vector3d& p_cmd, double dt_s,
                           const Eigen::Vector3d& p_O, const Eigen::Vector3d& v_O, double tau_s, double R) {
  const Eigen::Vector3d c = p_now - p_O;
  const Eigen::Vector3d w = (p_cmd - p_now) / dt_s - v_O;
  const double ww = w.squaredNorm();
  const double t = ww > 0.0 ? std::clamp(-c.dot(w) / ww, 0.0, tau_s) : 0.0;
  return (c + t * w).norm() - R;
}

/// The worst gap_over_tau over every (robot sphere, single sphere obstacle) pair of the step
/// q_now -> q_cmd, robot centres from independent_centres, R = r_k + r_A + margin_m.
template <class Arm, class Q>
double worst_gap_over_tau(const Q& q_now, const Q& q_cmd, double dt_s, const Eigen::Vector3d& p_A,
                          const Eigen::Vector3d& v_A, double r_A, double tau_s, double margin_m) {
  const auto c_now = independent_centres<Arm>(q_now), c_cmd = independent_centres<Arm>(q_cmd);
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < Arm::Spheres::kSpheres; ++k) {
    const double R = Arm::Spheres::kRadius[std::size_t(k)] + r_A + margin_m;
    worst = std::min(worst, gap_over_tau(c_now.col(k), c_cmd.col(k), dt_s, p_A, v_A, tau_s, R));
  }
  return worst;
}

/// The step q_now -> q_cmd (status r.status) against one sphere obstacle (p_A, v_A, radius r_A)
/// judged by brute force over the whole window tau, without psi (worst_gap_over_tau, the
/// independent FK): (a) psi_hold (hold_psi, the solver's prediction for holding) is > 0
/// exactly when holding comes within R of the obstacle during tau, up to fp; (b) an evading
/// step has holding collide within tau, and per pair no deeper contact (no margin) than holding
/// over the step [0, dt], up to evade_tol_m (float: the solver's 64 epsilon plus FK rounding); (c) a converged /
/// off_target step's worst gap is >= 0 up to |v_A| dt + fp: the solver's VO starts from the
/// centres at q_cmd against the obstacle where it is at the call (and the step itself is
/// checked swept over [0, dt]), while this motion model has the obstacle dt further on by then,
/// and the gap is 1-Lipschitz in that shift. fp: float FK and psi rounding, and kFkAgree_m
/// (psi comes from the generated FK, the gaps from the independent one). Returns 1 for an
/// evading step (whose check (b) then ran), else 0, for a caller that counts them. Fatal
/// failures return from here only.
template <class Arm, class Q>
int expect_step_over_tau(cfik::Status status, const Q& q_now, const Q& q_cmd, double dt_s, const Eigen::Vector3d& p_A,
                         const Eigen::Vector3d& v_A, double r_A, double tau_s, double margin_m, double psi_hold) {
  using S = typename Arm::S;
  const double fp = (sizeof(S) == 8 ? 1e-9 : 2e-5) + kFkAgree_m;
  const double evade_tol_m = (sizeof(S) == 8 ? 1e-9 : 1e-5) + 2 * kFkAgree_m;
  const double gap_hold = worst_gap_over_tau<Arm>(q_now, q_now, dt_s, p_A, v_A, r_A, tau_s, margin_m);
  if (psi_hold > 0) {
    EXPECT_LT(gap_hold, fp) << "psi predicts a collision when holding, brute force does not";
  }
  if (gap_hold < -fp) {
    EXPECT_GT(psi_hold, 0.0) << "holding comes within " << -gap_hold << " m, psi says clear";
  }
  const double gap_step = worst_gap_over_tau<Arm>(q_now, q_cmd, dt_s, p_A, v_A, r_A, tau_s, margin_m);
  switch (status) {
    case cfik::Status::converged:
    case cfik::Status::off_target:
      EXPECT_GE(gap_step, -(v_A.norm() * dt_s + fp)) << cfik::to_string(status);
      break;
    case cfik::Status::evading: {
      EXPECT_LT(gap_hold, fp) << "evading although holding is clear over tau";
      // Over the step itself, per pair, in real contact (no margin): a step that touches does
      // not touch deeper than holding would (gap_over_tau with tau = dt). Not over the whole
      // window tau: a lower worst psi does not mean a larger closest approach over tau (psi is a
      // distance in velocity space; slowing down lowers it at the same miss distance), and the
      // evading contract is the psi drop plus this no-worse contact over the step.
      const auto c_now = independent_centres<Arm>(q_now), c_cmd = independent_centres<Arm>(q_cmd);
      for (int k = 0; k < Arm::Spheres::kSpheres; ++k) {
        const double R = Arm::Spheres::kRadius[std::size_t(k)] + r_A;
        const double step = gap_over_tau(c_now.col(k), c_cmd.col(k), dt_s, p_A, v_A, dt_s, R);
        const double hold = gap_over_tau(c_now.col(k), c_now.col(k), dt_s, p_A, v_A, dt_s, R);
        // No contact where holding has none, and none deeper where it has.
        EXPECT_GE(step, std::min(hold, 0.0) - evade_tol_m) << "sphere " << k << ": evading touches deeper than holding";
      }
      return 1;
    }
    default:
      break;
  }
  return 0;
}

/// A scene of one sphere obstacle at p_B moving at v_B (m, m/s) with radius r_m.
template <typename S>
cfik::Scene<S> one_sphere_scene(const Eigen::Vector3d& p_B, const Eigen::Vector3d& v_B, double r_m) {
  cfik::Scene<S> scene;
  cfik::SphereObstacle<S> o;
  o.p_B = p_B.cast<S>();
  o.v_B = v_B.cast<S>();
  o.radius_m = static_cast<S>(r_m);
  EXPECT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
  return scene;
}

/// Convergence tolerance the tests ask for: 1e-6 in double, 2e-5 in float (float FK resolves
/// about 1e-7 m on a 1 m arm; 1e-6 is at its noise floor).
template <typename S>
constexpr double tol() {
  return sizeof(S) == sizeof(double) ? 1e-6 : 2e-5;
}

}  // namespace cfik_test
