// Generated FK, geometric Jacobian and sphere centres + centre Jacobians vs orocos KDL, a peer
// implementation, at 1000 random configurations inside the limits (full pose, 1e-9).
//
// The KDL chain and the KDL sphere computation are those of kdl_reference.hpp, which the
// benchmark (bench/kinematics) uses too: this test also proves it compares like with like.
#include <array>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cfik/model/baxter_left.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa14.hpp"
#include "cfik/model/iiwa7.hpp"
#include "kdl_reference.hpp"
#include "kinematics_testing.hpp"

namespace {

using cfik::test::from_kdl;
using cfik::test::kdl_chain;
using cfik::test::Mat4;
using cfik::test::Vec3;

constexpr double kTol = 1e-9;

template <typename Chain>
KDL::JntArray to_kdl_q(const cfik::test::JointVec<Chain>& q) {
  KDL::JntArray jq(Chain::kDof);
  for (int i = 0; i < Chain::kDof; ++i) jq(static_cast<unsigned>(i)) = q[i];
  return jq;
}

template <typename Chain>
void compare_fk_and_jacobian(const KDL::Chain& chain) {
  ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(Chain::kDof));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::Jacobian J_kdl(chain.getNrOfJoints());
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < cfik::test::kRandomConfigs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    const auto jq = to_kdl_q<Chain>(q);
    KDL::Frame F;
    ASSERT_GE(fk.JntToCart(jq, F), 0);
    ASSERT_GE(jac_solver.JntToJac(jq, J_kdl), 0);
    const auto f = cfik::test::frames_at<Chain>(q);
    Eigen::Matrix<double, 6, Chain::kDof> J;
    Chain::jacobian(f, J);
    const Mat4 X_kdl = from_kdl(F);
    const Mat4 X = cfik::test::pose(f.R_BE, f.p_BE);
    EXPECT_LE((X - X_kdl).cwiseAbs().maxCoeff(), kTol) << Chain::kName << " config " << n << "\n" << X << "\n" << X_kdl;
    // KDL's Jacobian: reference point at the tip, expressed in the base, rows (v, omega): the
    // same definition as the generated one.
    EXPECT_LE((J - J_kdl.data).cwiseAbs().maxCoeff(), kTol) << Chain::kName << " config " << n << "\n"
                                                             << J << "\n"
                                                             << J_kdl.data;
    if (::testing::Test::HasFailure()) return;
  }
}

template <typename Chain, typename Set, std::size_t NSpheres>
void compare_spheres(const KDL::Chain& chain, const std::array<std::array<double, 3>, NSpheres>& centre_L) {
  constexpr int kS = Set::kSpheres;
  static_assert(static_cast<std::size_t>(kS) == NSpheres);
  cfik::test::KdlSpheres<kS> kdl(chain, Set::kLink, centre_L);
  std::mt19937_64 rng(cfik::test::kSeed + 7);
  // Fewer configurations than for the pose: every set of every arm runs, and the sphere frames
  // are the link frames already compared at 1000 configurations.
  for (int n = 0; n < 300; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    kdl.compute(to_kdl_q<Chain>(q));
    const auto f = cfik::test::frames_at<Chain>(q);
    Eigen::Matrix<double, 3, kS> p_BS;
    std::array<Eigen::Matrix<double, 3, Chain::kDof>, NSpheres> J_BS;
    Set::centres(f, p_BS);
    Set::jacobians(f, p_BS, J_BS);
    for (std::size_t s = 0; s < NSpheres; ++s) {
      const KDL::Vector& p = kdl.centres()[s];
      EXPECT_LE((p_BS.col(static_cast<int>(s)) - Vec3(p.x(), p.y(), p.z())).cwiseAbs().maxCoeff(), kTol)
          << Chain::kName << " " << Set::kName << " sphere " << s << " config " << n;
      const auto& J_kdl = kdl.jacobians()[s].data;
      EXPECT_LE((J_BS[s] - J_kdl.template topRows<3>()).cwiseAbs().maxCoeff(), kTol)
          << Chain::kName << " " << Set::kName << " sphere " << s << " config " << n << "\n"
          << J_BS[s] << "\n"
          << J_kdl;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(FkVsKdl, BaxterRight) {
  namespace m = cfik::model::baxter_right;
  compare_fk_and_jacobian<m::Chain>(CFIK_KDL_CHAIN(m));
}

TEST(FkVsKdl, BaxterLeft) {
  namespace m = cfik::model::baxter_left;
  compare_fk_and_jacobian<m::Chain>(CFIK_KDL_CHAIN(m));
}

TEST(FkVsKdl, Iiwa7) {
  namespace m = cfik::model::iiwa7;
  compare_fk_and_jacobian<m::Chain>(CFIK_KDL_CHAIN(m));
}

TEST(FkVsKdl, Iiwa14) {
  namespace m = cfik::model::iiwa14;
  compare_fk_and_jacobian<m::Chain>(CFIK_KDL_CHAIN(m));
}

TEST(FkVsKdl, ToolFramesAreAppendedAfterTheLastLink) {
  // The generated header carries every tool of the model file; with KDL's chain ending in the
  // electric-gripper tool, the tip is the hand frame times that tool.
  namespace m = cfik::model::baxter_right;
  const KDL::Chain chain =
      kdl_chain(m::kDhA, m::kDhAlpha, m::kDhD, m::kDhOffset, m::kX_B0, m::tools::kX_N_electric_gripper);
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < 100; ++n) {
    const auto q = cfik::test::random_q<m::Chain>(rng);
    KDL::Frame F;
    fk.JntToCart(to_kdl_q<m::Chain>(q), F);
    const auto f = cfik::test::frames_at<m::Chain>(q);
    const Mat4 X = cfik::test::pose(f.R_BL[7], f.p_BL[7]) * cfik::test::from_row_major(m::tools::kX_N_electric_gripper);
    EXPECT_LE((X - from_kdl(F)).cwiseAbs().maxCoeff(), kTol);
  }
}

TEST(SpheresVsKdl, BaxterRightEverySet) {
  namespace m = cfik::model::baxter_right;
  const KDL::Chain chain = CFIK_KDL_CHAIN(m);
  compare_spheres<m::Chain, m::spheres_compact::Set>(chain, m::spheres_compact::kCentre_L);
  compare_spheres<m::Chain, m::spheres_gripper::Set>(chain, m::spheres_gripper::kCentre_L);
  compare_spheres<m::Chain, m::spheres_compact_gripper::Set>(chain, m::spheres_compact_gripper::kCentre_L);
  compare_spheres<m::Chain, m::spheres_dense::Set>(chain, m::spheres_dense::kCentre_L);
  compare_spheres<m::Chain, m::spheres_dense_gripper::Set>(chain, m::spheres_dense_gripper::kCentre_L);
}

TEST(SpheresVsKdl, Iiwa7EverySet) {
  namespace m = cfik::model::iiwa7;
  const KDL::Chain chain = CFIK_KDL_CHAIN(m);
  compare_spheres<m::Chain, m::spheres_compact::Set>(chain, m::spheres_compact::kCentre_L);
  compare_spheres<m::Chain, m::spheres_dense::Set>(chain, m::spheres_dense::kCentre_L);
}

TEST(SpheresVsKdl, Iiwa14Dense) {
  namespace m = cfik::model::iiwa14;
  compare_spheres<m::Chain, m::spheres_dense::Set>(CFIK_KDL_CHAIN(m), m::spheres_dense::kCentre_L);
}

}  // namespace
