// Jacobians vs central finite differences of the generated FK, for every arm (the product models
// and the test models: modified DH and the URDF chain):
//  * the 6 x n geometric Jacobian of E (rows: linear velocity of E's origin, then angular
//    velocity; the angular part from log(R(q + h) R(q - h)^T) / (2h)),
//  * point_jacobian of the named points and of arbitrary points fixed to every link,
//  * the centre Jacobians of every sphere of every set; the columns of joints beyond a sphere's
//    link must be exactly zero.
// Every output is NaN-poisoned first, so an entry the generated code forgets to write fails.
#include <array>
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

using cfik::test::Vec3;

// Central differences with h = 1e-6 are accurate to ~1e-10 here (see kFdStep); 1e-7 leaves a
// wide margin while still catching any wrong column (entries are O(0.1 .. 1)).
constexpr double kFdTol = 1e-7;
constexpr int kConfigs = 40;

template <typename Chain>
void check_geometric_jacobian() {
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < kConfigs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    const auto f = cfik::test::frames_at<Chain>(q);
    Eigen::Matrix<double, 6, Chain::kDof> J;
    cfik::test::poison(J);
    Chain::jacobian(f, J);
    ASSERT_TRUE(J.allFinite()) << Chain::kName;
    const auto J_fd = cfik::test::fd_jacobian<Chain>(q);
    EXPECT_LE((J - J_fd).cwiseAbs().maxCoeff(), kFdTol) << Chain::kName << " config " << n << "\n"
                                                         << J << "\n"
                                                         << J_fd;
    if (::testing::Test::HasFailure()) return;
  }
}

/// p(q) of a point fixed to link k at p_L (coordinates in frame k).
template <typename Chain>
Vec3 point_at(const cfik::test::JointVec<Chain>& q, int link, const Vec3& p_L) {
  const auto f = cfik::test::frames_at<Chain>(q);
  const auto k = static_cast<std::size_t>(link);
  return f.p_BL[k] + f.R_BL[k] * p_L;
}

template <typename Chain>
void check_point_jacobians() {
  std::mt19937_64 rng(cfik::test::kSeed + 1);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (int n = 0; n < kConfigs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    const auto f = cfik::test::frames_at<Chain>(q);
    for (int link = 0; link <= Chain::kDof; ++link) {
      const Vec3 p_L(offset(rng), offset(rng), offset(rng));
      const Vec3 p_BP = point_at<Chain>(q, link, p_L);
      Eigen::Matrix<double, 3, Chain::kDof> J, J_fd;
      cfik::test::poison(J);
      Chain::point_jacobian(f, link, p_BP, J);
      for (int j = 0; j < Chain::kDof; ++j) {
        auto qp = q, qm = q;
        qp[j] += cfik::test::kFdStep;
        qm[j] -= cfik::test::kFdStep;
        J_fd.col(j) = (point_at<Chain>(qp, link, p_L) - point_at<Chain>(qm, link, p_L)) / (2 * cfik::test::kFdStep);
        if (j >= link) {
          EXPECT_TRUE((J.col(j).array() == 0.0).all()) << Chain::kName << " link " << link << " column " << j;
        }
      }
      EXPECT_LE((J - J_fd).cwiseAbs().maxCoeff(), kFdTol) << Chain::kName << " link " << link << " config " << n;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

/// point_jacobian of the named points equals the FD of points::position.
template <typename Chain>
void check_named_points() {
  std::mt19937_64 rng(cfik::test::kSeed + 2);
  for (int n = 0; n < kConfigs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    const auto f = cfik::test::frames_at<Chain>(q);
    for (int i = 0; i < Chain::kPoints; ++i) {
      Vec3 p;
      Chain::point(f, i, p);
      Eigen::Matrix<double, 3, Chain::kDof> J, J_fd;
      cfik::test::poison(J);
      Chain::point_jacobian(f, Chain::point_link(i), p, J);
      ASSERT_TRUE(J.allFinite()) << Chain::kName << " point " << i << ": an entry was not written";
      for (int j = Chain::point_link(i); j < Chain::kDof; ++j) {
        EXPECT_TRUE((J.col(j).array() == 0.0).all()) << Chain::kName << " point " << i << ": column " << j << " must be exactly 0";
      }
      for (int j = 0; j < Chain::kDof; ++j) {
        auto qp = q, qm = q;
        qp[j] += cfik::test::kFdStep;
        qm[j] -= cfik::test::kFdStep;
        Vec3 pp, pm;
        Chain::point(cfik::test::frames_at<Chain>(qp), i, pp);
        Chain::point(cfik::test::frames_at<Chain>(qm), i, pm);
        J_fd.col(j) = (pp - pm) / (2 * cfik::test::kFdStep);
      }
      EXPECT_LE((J - J_fd).cwiseAbs().maxCoeff(), kFdTol) << Chain::kName << " point " << i << " config " << n;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

template <typename Chain, typename Set>
void check_sphere_set() {
  constexpr int kS = Set::kSpheres;
  using Centres = Eigen::Matrix<double, 3, kS>;
  using Jacobians = std::array<Eigen::Matrix<double, 3, Chain::kDof>, kS>;
  const auto centres_at = [](const cfik::test::JointVec<Chain>& q) {
    Centres p;
    Set::centres(cfik::test::frames_at<Chain>(q), p);
    return p;
  };
  std::mt19937_64 rng(cfik::test::kSeed + 3);
  for (int n = 0; n < kConfigs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    const auto f = cfik::test::frames_at<Chain>(q);
    Centres p_BS;
    cfik::test::poison(p_BS);
    Set::centres(f, p_BS);
    ASSERT_TRUE(p_BS.allFinite()) << Chain::kName << " " << Set::kName;
    Jacobians J_BS;
    for (auto& J : J_BS) cfik::test::poison(J);
    Set::jacobians(f, p_BS, J_BS);
    std::array<Eigen::Matrix<double, 3, Chain::kDof>, kS> J_fd;
    for (int j = 0; j < Chain::kDof; ++j) {
      auto qp = q, qm = q;
      qp[j] += cfik::test::kFdStep;
      qm[j] -= cfik::test::kFdStep;
      const Centres d = (centres_at(qp) - centres_at(qm)) / (2 * cfik::test::kFdStep);
      for (std::size_t s = 0; s < static_cast<std::size_t>(kS); ++s) J_fd[s].col(j) = d.col(static_cast<int>(s));
    }
    for (std::size_t s = 0; s < static_cast<std::size_t>(kS); ++s) {
      const std::string what = std::string(Chain::kName) + " " + Set::kName + " sphere " + std::to_string(s);
      ASSERT_TRUE(J_BS[s].allFinite()) << what;
      EXPECT_LE((J_BS[s] - J_fd[s]).cwiseAbs().maxCoeff(), kFdTol) << what << " config " << n << "\n"
                                                                   << J_BS[s] << "\n"
                                                                   << J_fd[s];
      for (int j = Set::kLink[s]; j < Chain::kDof; ++j) {
        EXPECT_TRUE((J_BS[s].col(j).array() == 0.0).all()) << what << ": column " << j << " must be exactly 0";
      }
      // The same Jacobian through the generic point_jacobian.
      Eigen::Matrix<double, 3, Chain::kDof> J_point;
      cfik::test::poison(J_point);
      Chain::point_jacobian(f, Set::kLink[s], Vec3(p_BS.col(static_cast<int>(s))), J_point);
      ASSERT_TRUE(J_point.allFinite()) << what << ": point_jacobian left an entry unwritten";
      EXPECT_LE((J_point - J_BS[s]).cwiseAbs().maxCoeff(), 1e-15) << what;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(GeometricJacobianVsFd, EveryArm) {
  check_geometric_jacobian<cfik::model::baxter_right::Chain>();
  check_geometric_jacobian<cfik::model::baxter_left::Chain>();
  check_geometric_jacobian<cfik::model::iiwa7::Chain>();
  check_geometric_jacobian<cfik::model::iiwa14::Chain>();
  check_geometric_jacobian<cfik::model::baxter_right_modified::Chain>();
  check_geometric_jacobian<cfik::model::iiwa7_modified::Chain>();
  check_geometric_jacobian<cfik::model::iiwa7_urdf::Chain>();
}

TEST(GeometricJacobianVsFd, JacobianOfQEqualsJacobianOfFrames) {
  namespace m = cfik::model::baxter_right;
  std::mt19937_64 rng(cfik::test::kSeed);
  const auto q = cfik::test::random_q<m::Chain>(rng);
  m::Jacobian<double> J_q, J_f;
  m::jacobian(q, J_q);
  m::jacobian(cfik::test::frames_at<m::Chain>(q), J_f);
  EXPECT_EQ(J_q, J_f);
}

TEST(PointJacobianVsFd, EveryLinkOfEveryArm) {
  check_point_jacobians<cfik::model::baxter_right::Chain>();
  check_point_jacobians<cfik::model::baxter_left::Chain>();
  check_point_jacobians<cfik::model::iiwa7::Chain>();
  check_point_jacobians<cfik::model::iiwa14::Chain>();
  check_point_jacobians<cfik::model::baxter_right_modified::Chain>();
  check_point_jacobians<cfik::model::iiwa7_urdf::Chain>();
}

TEST(PointJacobianVsFd, NamedPoints) {
  static_assert(cfik::model::baxter_right::Chain::kPoints == 3);
  static_assert(cfik::model::iiwa7::Chain::kPoints == 3);
  check_named_points<cfik::model::baxter_right::Chain>();
  check_named_points<cfik::model::baxter_left::Chain>();
  check_named_points<cfik::model::iiwa7::Chain>();
  check_named_points<cfik::model::iiwa14::Chain>();
}

TEST(SphereJacobianVsFd, BaxterRightEverySet) {
  namespace m = cfik::model::baxter_right;
  check_sphere_set<m::Chain, m::spheres_compact::Set>();
  check_sphere_set<m::Chain, m::spheres_gripper::Set>();
  check_sphere_set<m::Chain, m::spheres_compact_gripper::Set>();
  check_sphere_set<m::Chain, m::spheres_dense::Set>();
  check_sphere_set<m::Chain, m::spheres_dense_gripper::Set>();
}

TEST(SphereJacobianVsFd, BaxterLeftEverySet) {
  namespace m = cfik::model::baxter_left;
  check_sphere_set<m::Chain, m::spheres_compact::Set>();
  check_sphere_set<m::Chain, m::spheres_gripper::Set>();
  check_sphere_set<m::Chain, m::spheres_compact_gripper::Set>();
  check_sphere_set<m::Chain, m::spheres_dense::Set>();
  check_sphere_set<m::Chain, m::spheres_dense_gripper::Set>();
}

TEST(SphereJacobianVsFd, IiwaEverySet) {
  check_sphere_set<cfik::model::iiwa7::Chain, cfik::model::iiwa7::spheres_compact::Set>();
  check_sphere_set<cfik::model::iiwa7::Chain, cfik::model::iiwa7::spheres_dense::Set>();
  check_sphere_set<cfik::model::iiwa14::Chain, cfik::model::iiwa14::spheres_dense::Set>();
}

TEST(SphereJacobianVsFd, TestModels) {
  check_sphere_set<cfik::model::baxter_right_modified::Chain, cfik::model::baxter_right_modified::spheres_ee_only::Set>();
  check_sphere_set<cfik::model::iiwa7_modified::Chain, cfik::model::iiwa7_modified::spheres_ee_only::Set>();
  check_sphere_set<cfik::model::iiwa7_urdf::Chain, cfik::model::iiwa7_urdf::spheres_placeholder::Set>();
}

TEST(SphereSets, IncludedSetsAreTheUnionInOrder) {
  // docs/model-format.md: a set with `include` is the union, in order, then its own spheres.
  namespace m = cfik::model::baxter_right;
  static_assert(m::spheres_compact_gripper::kSpheres == m::spheres_compact::kSpheres + m::spheres_gripper::kSpheres);
  static_assert(m::spheres_dense_gripper::kSpheres == m::spheres_dense::kSpheres + m::spheres_gripper::kSpheres);
  static_assert(m::spheres_dense::kSpheres == 29);
  for (std::size_t i = 0; i < static_cast<std::size_t>(m::spheres_compact_gripper::kSpheres); ++i) {
    const bool own = i < static_cast<std::size_t>(m::spheres_compact::kSpheres);
    const std::size_t k = own ? i : i - static_cast<std::size_t>(m::spheres_compact::kSpheres);
    EXPECT_EQ(std::string(m::spheres_compact_gripper::kNames[i]),
              own ? m::spheres_compact::kNames[k] : m::spheres_gripper::kNames[k]);
    EXPECT_EQ(m::spheres_compact_gripper::kRadius[i], own ? m::spheres_compact::kRadius[k] : m::spheres_gripper::kRadius[k]);
  }
}

}  // namespace
