// `python3 -m model_gen import-urdf tests/model_gen/data/iiwa7.urdf --root iiwa_link_0
// --tip iiwa_link_ee` runs at build time (tests/model_gen/CMakeLists.txt) and its model
// (convention `chain`) is generated into cfik/model/iiwa7_urdf.hpp. Its end-effector FK and its
// Jacobian must equal those of the DH model iiwa7 at 1000 random configurations. The URDF link
// frames are not the DH frames, but the joint axes are the same physical lines.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cfik/model/iiwa7.hpp"
#include "cfik/model/iiwa7_urdf.hpp"
#include "kinematics_testing.hpp"

namespace {

namespace dh = cfik::model::iiwa7;
namespace urdf = cfik::model::iiwa7_urdf;

constexpr double kTol = 1e-9;

TEST(UrdfImport, ModelConstants) {
  static_assert(urdf::kDof == dh::kDof);
  EXPECT_EQ(std::string(urdf::kConvention), "chain");
  EXPECT_EQ(std::string(urdf::kTool), "tip");
  for (std::size_t i = 0; i < static_cast<std::size_t>(dh::kDof); ++i) {
    EXPECT_EQ(std::string(urdf::kJointNames[i]), dh::kJointNames[i]);
    // The importer writes 15 decimals.
    EXPECT_NEAR(urdf::kQMin[i], dh::kQMin[i], 1e-14) << i;
    EXPECT_NEAR(urdf::kQMax[i], dh::kQMax[i], 1e-14) << i;
    EXPECT_NEAR(urdf::kVMax[i], dh::kVMax[i], 1e-14) << i;
    EXPECT_EQ(urdf::kOffset[i], 0.0);
    EXPECT_EQ(urdf::kAxis[i][2], 1.0);
  }
  // iiwa_joint_ee (fixed, 0.045 along z) becomes the tool.
  EXPECT_TRUE(cfik::test::from_row_major(urdf::kX_NE).isApprox(
      cfik::test::pose(cfik::test::Mat3::Identity(), cfik::test::Vec3(0, 0, 0.045)), 1e-15));
}

TEST(UrdfImport, FkAndJacobianEqualTheDhModel) {
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < cfik::test::kRandomConfigs; ++n) {
    const auto q = cfik::test::random_q<dh::Chain>(rng);
    const auto fd = cfik::test::frames_at<dh::Chain>(q);
    urdf::Frames<double> fu;
    cfik::test::poison_frames(fu);
    urdf::link_frames(q, fu);
    ASSERT_TRUE(cfik::test::frames_all_finite(fu));

    cfik::test::Mat4 X_dh, X_urdf;
    dh::ee_pose(q, X_dh);
    urdf::ee_pose(q, X_urdf);
    EXPECT_LE((X_urdf - X_dh).cwiseAbs().maxCoeff(), kTol) << "config " << n << "\n" << X_urdf << "\n" << X_dh;

    dh::Jacobian<double> J_dh;
    urdf::Jacobian<double> J_urdf;
    dh::jacobian(fd, J_dh);
    urdf::jacobian(fu, J_urdf);
    EXPECT_LE((J_urdf - J_dh).cwiseAbs().maxCoeff(), kTol) << "config " << n << "\n" << J_urdf << "\n" << J_dh;
    // jacobian(q, J) is the same as jacobian(link_frames(q), J).
    urdf::Jacobian<double> J_q;
    urdf::jacobian(q, J_q);
    EXPECT_EQ(J_q, J_urdf);

    for (std::size_t j = 0; j < static_cast<std::size_t>(dh::kDof); ++j) {
      EXPECT_LE((fu.w_BJ[j] - fd.w_BJ[j]).cwiseAbs().maxCoeff(), kTol) << "axis " << j << " config " << n;
      EXPECT_LE(fd.w_BJ[j].cross(fu.p_BJ[j] - fd.p_BJ[j]).norm(), kTol) << "axis line " << j << " config " << n;
    }
    // The DH shoulder, elbow and wrist points (frames 1, 3, 5 origins) are the URDF joint 2, 4
    // and 6 origins, which the chain convention puts at link frames 2, 4 and 6.
    EXPECT_LE((fu.p_BL[2] - fd.p_BL[1]).norm(), kTol) << "shoulder, config " << n;
    EXPECT_LE((fu.p_BL[4] - fd.p_BL[3]).norm(), kTol) << "elbow, config " << n;
    EXPECT_LE((fu.p_BL[6] - fd.p_BL[5]).norm(), kTol) << "wrist, config " << n;
    if (HasFailure()) return;
  }
}

}  // namespace
