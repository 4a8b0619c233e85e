// The generated functions are templates on the scalar; float and double must both compile (this
// file is built with the firmware's strict warnings as errors) and agree: end-effector position
// to 1e-4 m, orientation to 1e-4 rad, Jacobians to 1e-3, sphere centres to 1e-4 m and their
// Jacobians to 1e-3, for every arm and every sphere set, at random configurations.
#include <array>
#include <cstddef>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cfik/model/baxter_left.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/baxter_right_modified.hpp"
#include "cfik/model/iiwa14.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/model/iiwa7_modified.hpp"
#include "cfik/model/iiwa7_urdf.hpp"
#include "kinematics_testing.hpp"

namespace {

constexpr double kPosTol = 1e-4;  // m
constexpr double kRotTol = 1e-4;  // rad
constexpr double kJacTol = 1e-3;
constexpr int kConfigs = 200;

template <typename Chain>
void check_chain() {
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < kConfigs; ++n) {
    // Double is evaluated at the float-rounded q, so only the arithmetic differs.
    const cfik::test::JointVec<Chain, float> qf = cfik::test::random_q<Chain, float>(rng);
    const cfik::test::JointVec<Chain, double> qd = qf.template cast<double>();
    typename Chain::template Frames<double> fd;
    typename Chain::template Frames<float> ff;
    Chain::link_frames(qd, fd);
    Chain::link_frames(qf, ff);
    const std::string at = std::string(Chain::kName) + " config " + std::to_string(n);
    EXPECT_LE((ff.p_BE.template cast<double>() - fd.p_BE).cwiseAbs().maxCoeff(), kPosTol) << at;
    EXPECT_LE(cfik::test::rotation_distance(ff.R_BE.template cast<double>(), fd.R_BE), kRotTol) << at;
    for (std::size_t k = 0; k <= static_cast<std::size_t>(Chain::kDof); ++k) {
      EXPECT_LE((ff.p_BL[k].template cast<double>() - fd.p_BL[k]).cwiseAbs().maxCoeff(), kPosTol) << at << " link " << k;
      EXPECT_LE(cfik::test::rotation_distance(ff.R_BL[k].template cast<double>(), fd.R_BL[k]), kRotTol)
          << at << " link " << k;
    }
    Eigen::Matrix<double, 6, Chain::kDof> Jd;
    Eigen::Matrix<float, 6, Chain::kDof> Jf;
    Chain::jacobian(fd, Jd);
    Chain::jacobian(ff, Jf);
    EXPECT_LE((Jf.template cast<double>() - Jd).cwiseAbs().maxCoeff(), kJacTol) << at;
    if (::testing::Test::HasFailure()) return;
  }
}

template <typename Chain, typename Set>
void check_set() {
  constexpr int kS = Set::kSpheres;
  std::mt19937_64 rng(cfik::test::kSeed + 5);
  for (int n = 0; n < kConfigs; ++n) {
    const cfik::test::JointVec<Chain, float> qf = cfik::test::random_q<Chain, float>(rng);
    const cfik::test::JointVec<Chain, double> qd = qf.template cast<double>();
    typename Chain::template Frames<double> fd;
    typename Chain::template Frames<float> ff;
    Chain::link_frames(qd, fd);
    Chain::link_frames(qf, ff);
    Eigen::Matrix<double, 3, kS> pd;
    Eigen::Matrix<float, 3, kS> pf;
    std::array<Eigen::Matrix<double, 3, Chain::kDof>, static_cast<std::size_t>(kS)> Jd;
    std::array<Eigen::Matrix<float, 3, Chain::kDof>, static_cast<std::size_t>(kS)> Jf;
    Set::centres(fd, pd);
    Set::centres(ff, pf);
    Set::jacobians(fd, pd, Jd);
    Set::jacobians(ff, pf, Jf);
    const std::string at = std::string(Chain::kName) + " " + Set::kName + " config " + std::to_string(n);
    EXPECT_LE((pf.template cast<double>() - pd).cwiseAbs().maxCoeff(), kPosTol) << at;
    for (std::size_t s = 0; s < static_cast<std::size_t>(kS); ++s) {
      EXPECT_LE((Jf[s].template cast<double>() - Jd[s]).cwiseAbs().maxCoeff(), kJacTol) << at << " sphere " << s;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(FloatVsDouble, EveryArm) {
  check_chain<cfik::model::baxter_right::Chain>();
  check_chain<cfik::model::baxter_left::Chain>();
  check_chain<cfik::model::iiwa7::Chain>();
  check_chain<cfik::model::iiwa14::Chain>();
  check_chain<cfik::model::baxter_right_modified::Chain>();
  check_chain<cfik::model::iiwa7_modified::Chain>();
  check_chain<cfik::model::iiwa7_urdf::Chain>();
}

TEST(FloatVsDouble, EverySphereSet) {
  namespace br = cfik::model::baxter_right;
  namespace bl = cfik::model::baxter_left;
  check_set<br::Chain, br::spheres_compact::Set>();
  check_set<br::Chain, br::spheres_compact_gripper::Set>();
  check_set<br::Chain, br::spheres_dense_gripper::Set>();
  check_set<bl::Chain, bl::spheres_compact_gripper::Set>();
  check_set<bl::Chain, bl::spheres_dense_gripper::Set>();
  check_set<cfik::model::iiwa7::Chain, cfik::model::iiwa7::spheres_compact::Set>();
  check_set<cfik::model::iiwa7::Chain, cfik::model::iiwa7::spheres_dense::Set>();
  check_set<cfik::model::iiwa14::Chain, cfik::model::iiwa14::spheres_dense::Set>();
}

TEST(FloatVsDouble, EePoseAndNamedPointsInFloat) {
  // The non-Chain entry points compile and work for float too.
  namespace m = cfik::model::iiwa7;
  m::JointVector<float> q;
  q << 0.3f, -0.5f, 0.2f, 1.0f, -0.4f, 0.8f, 0.1f;
  Eigen::Matrix<float, 4, 4> X_BE;
  m::ee_pose(q, X_BE);
  // robots.md §2.4, iiwa7 q_test flange.
  EXPECT_NEAR(static_cast<double>(X_BE(0, 3)), -0.598788, kPosTol);
  EXPECT_NEAR(static_cast<double>(X_BE(1, 3)), -0.297340, kPosTol);
  EXPECT_NEAR(static_cast<double>(X_BE(2, 3)), 0.815426, kPosTol);
  m::Frames<float> f;
  m::link_frames(q, f);
  Eigen::Matrix<float, 3, 1> p;
  m::points::position(f, m::points::k_elbow, p);
  EXPECT_NEAR(static_cast<double>(p(0)), -0.183205, kPosTol);
  m::PositionJacobian<float> J;
  m::point_jacobian(f, m::points::kLink[m::points::k_elbow], p, J);
  EXPECT_TRUE(J.allFinite());
  m::Jacobian<float> Jq;
  m::jacobian(q, Jq);
  EXPECT_TRUE(Jq.allFinite());
}

}  // namespace
