// Generated FK against the published check values of /work/shared/facts/robots.md (§1.6, §2.4,
// §3.2(a), §3.3(a)). Those values were computed independently from the vendors' URDFs, so they
// check the model files (numbers, signs, base transforms) as well as the generator.
//
// robots.md prints positions and rotations with 6 decimals (rounding error <= 5e-7), so 1e-6 is
// the default tolerance. Sphere centres are printed with 4 decimals: 1e-4.
#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cfik/model/baxter_left.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa14.hpp"
#include "cfik/model/iiwa7.hpp"
#include "kinematics_testing.hpp"

namespace {

using cfik::test::Mat3;
using cfik::test::Mat4;
using cfik::test::Vec3;

constexpr double kTol6 = 1e-6;  // 6 published decimals
constexpr double kTol4 = 1e-4;  // 4 published decimals
constexpr double kPi = 3.14159265358979323846;

const std::array<double, 7> kQZero = {0, 0, 0, 0, 0, 0, 0};
const std::array<double, 7> kQTest = {0.3, -0.5, 0.2, 1.0, -0.4, 0.8, 0.1};
const std::array<double, 7> kQPaper = {-0.18, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50};

template <typename Chain>
cfik::test::JointVec<Chain> to_q(const std::array<double, 7>& a) {
  static_assert(Chain::kDof == 7, "the check values are for 7-DOF arms");
  cfik::test::JointVec<Chain> q;
  for (int i = 0; i < 7; ++i) q[i] = a[static_cast<std::size_t>(i)];
  return q;
}

void expect_point(const Vec3& got, const Vec3& want, double tol, const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got[i], want[i], tol) << what << ", coordinate " << i << "\n got  " << got.transpose()
                                      << "\n want " << want.transpose();
  }
}

void expect_rotation(const Mat3& got, const Mat3& want, double tol, const std::string& what) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got(r, c), want(r, c), tol) << what << ", entry (" << r << ", " << c << ")\n got\n"
                                              << got << "\n want\n"
                                              << want;
    }
  }
}

/// One row of robots.md §1.6 / §2.4: the end-effector (hand or flange), elbow (F3) and wrist (F5).
struct Row {
  const char* label;
  std::array<double, 7> q;
  Vec3 ee, elbow, wrist;
  double tol = kTol6;
};

/// Checks a row through every access path: Frames, ee_pose (4x4), the named points.
template <typename Chain, typename EePose, typename Point>
void check_row(const Row& row, EePose ee_pose, Point point, int k_elbow, int k_wrist) {
  SCOPED_TRACE(std::string(Chain::kName) + " " + row.label);
  const auto q = to_q<Chain>(row.q);
  const auto f = cfik::test::frames_at<Chain>(q);
  expect_point(f.p_BE, row.ee, row.tol, "end-effector (Frames::p_BE)");
  expect_point(f.p_BL[3], row.elbow, row.tol, "elbow (origin of link frame 3)");
  expect_point(f.p_BL[5], row.wrist, row.tol, "wrist (origin of link frame 5)");
  Mat4 X_BE;
  ee_pose(q, X_BE);
  expect_point(X_BE.topRightCorner<3, 1>(), row.ee, row.tol, "end-effector (ee_pose)");
  EXPECT_EQ(X_BE.row(3), Eigen::RowVector4d(0, 0, 0, 1));
  Vec3 p;
  point(f, k_elbow, p);
  expect_point(p, row.elbow, row.tol, "point 'elbow'");
  point(f, k_wrist, p);
  expect_point(p, row.wrist, row.tol, "point 'wrist'");
}

// robots.md §1.6, 6 decimals. The generated FK differs from these by up to 7.9e-7 (left hand at
// q_paper; right hand at q = 0: 7.5e-7), more than the 5e-7 of the rounding: the model files give
// the base translation rounded to 6 decimals as robots.md §1.2 prints it, (0.064027, -+0.259027),
// while the check values were computed from the unrounded URDF composition (0.06402724,
// -+0.25902738), 2.4e-7 / 3.8e-7 away. With the unrounded base every value is within 4.9e-7. The
// sum stays inside 1e-6, so no row needs a looser tolerance.
const std::vector<Row> kBaxterRight = {
    {"q = 0", kQZero, {0.797462, -0.992465, 0.320976}, {0.370501, -0.565502, 0.330976}, {0.635163, -0.830166, 0.320976}},
    {"q_test", kQTest, {0.809254, -0.591503, 0.115586}, {0.442996, -0.443432, 0.515342}, {0.755116, -0.540528, 0.332733}},
    {"q_paper", kQPaper, {0.574301, -0.313811, 0.271152}, {0.280299, -0.458958, 0.692769}, {0.563317, -0.307116, 0.500317}},
};
const std::vector<Row> kBaxterLeft = {
    {"q = 0", kQZero, {0.797462, 0.992465, 0.320976}, {0.370501, 0.565502, 0.330976}, {0.635163, 0.830166, 0.320976}},
    {"q_test", kQTest, {0.396500, 1.004255, 0.115586}, {0.248431, 0.637996, 0.515342}, {0.345525, 0.950117, 0.332733}},
    {"q_paper", kQPaper, {0.118809, 0.769302, 0.271152}, {0.263957, 0.475300, 0.692769}, {0.112114, 0.758317, 0.500317}},
};

TEST(BaxterCheckValues, RightArmHandElbowWrist) {
  namespace m = cfik::model::baxter_right;
  for (const auto& row : kBaxterRight) {
    check_row<m::Chain>(row, [](const auto& q, Mat4& X) { m::ee_pose(q, X); }, m::points::position<double>,
                        m::points::k_elbow, m::points::k_wrist);
  }
}

TEST(BaxterCheckValues, LeftArmHandElbowWrist) {
  namespace m = cfik::model::baxter_left;
  for (const auto& row : kBaxterLeft) {
    check_row<m::Chain>(row, [](const auto& q, Mat4& X) { m::ee_pose(q, X); }, m::points::position<double>,
                        m::points::k_elbow, m::points::k_wrist);
  }
}

TEST(BaxterCheckValues, RightHandOrientationAtQTest) {
  namespace m = cfik::model::baxter_right;
  Mat4 X_BE;
  m::ee_pose(to_q<m::Chain>(kQTest), X_BE);
  Mat3 R_want;
  R_want << -0.927442, 0.290204, 0.235868,  //
      0.239281, 0.945209, -0.222089,        //
      -0.287395, -0.149536, -0.946067;
  expect_rotation(X_BE.topLeftCorner<3, 3>(), R_want, kTol6, "R_torso_hand at q_test");
}

TEST(BaxterCheckValues, RightHandPointsDownAtQPaper) {
  // robots.md §1.6 gives the hand's z axis at q_paper with 3 decimals only.
  namespace m = cfik::model::baxter_right;
  const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQPaper));
  expect_point(f.R_BE.col(2), Vec3(0.048, -0.029, -0.998), 1e-3, "hand z axis at q_paper");
}

TEST(BaxterCheckValues, BothArmsAgreeInTheirOwnFrame0) {
  // robots.md §1.6: in its own frame 0 either arm's hand is at the same place.
  const Vec3 want_zero(1.037235, 0, 0.191350);
  const Vec3 want_test(0.762050, 0.291860, -0.014040);
  const auto in_frame0 = [](const Mat4& X_B0, const Vec3& p_B) -> Vec3 {
    return X_B0.topLeftCorner<3, 3>().transpose() * (p_B - X_B0.topRightCorner<3, 1>());
  };
  {
    namespace m = cfik::model::baxter_right;
    const Mat4 X_B0 = cfik::test::from_row_major(m::kX_B0);
    expect_point(in_frame0(X_B0, cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQZero)).p_BE), want_zero, kTol6,
                 "right hand in frame 0, q = 0");
    expect_point(in_frame0(X_B0, cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQTest)).p_BE), want_test, kTol6,
                 "right hand in frame 0, q_test");
  }
  {
    namespace m = cfik::model::baxter_left;
    const Mat4 X_B0 = cfik::test::from_row_major(m::kX_B0);
    expect_point(in_frame0(X_B0, cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQZero)).p_BE), want_zero, kTol6,
                 "left hand in frame 0, q = 0");
    expect_point(in_frame0(X_B0, cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQTest)).p_BE), want_test, kTol6,
                 "left hand in frame 0, q_test");
  }
}

TEST(BaxterCheckValues, ToolFramesAtQPaper) {
  // robots.md §1.5/§1.6: the right q_paper hand point moved along z7 by the gripper tools.
  namespace m = cfik::model::baxter_right;
  const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQPaper));
  const Mat4 X_BN = cfik::test::pose(f.R_BL[7], f.p_BL[7]);
  const Mat4 X_gripper = X_BN * cfik::test::from_row_major(m::tools::kX_N_electric_gripper);
  const Mat4 X_bare = X_BN * cfik::test::from_row_major(m::tools::kX_N_no_gripper);
  expect_point(X_gripper.topRightCorner<3, 1>(), Vec3(0.581848, -0.318412, 0.113700), kTol6, "Tz(0.1577)");
  expect_point(X_bare.topRightCorner<3, 1>(), Vec3(0.575498, -0.314541, 0.246192), kTol6, "Tz(0.025)");
  // The default tool is the hand itself (frame 7).
  EXPECT_EQ(std::string(m::kTool), "hand");
  EXPECT_TRUE(cfik::test::from_row_major(m::kX_NE).isIdentity(0.0));
}

TEST(BaxterCheckValues, CompactSpheresAtQPaper) {
  // robots.md §3.2(a), 4 decimals.
  const std::array<Vec3, 5> right = {Vec3(0.1033, -0.3158, 0.4000), Vec3(0.1600, -0.3977, 0.5552),
                                     Vec3(0.2803, -0.4590, 0.6928), Vec3(0.4907, -0.3456, 0.5581),
                                     Vec3(0.5676, -0.3097, 0.4109)};
  const std::array<Vec3, 5> left = {Vec3(0.1208, 0.2983, 0.4000), Vec3(0.2027, 0.3550, 0.5552),
                                    Vec3(0.2640, 0.4753, 0.6928), Vec3(0.1506, 0.6857, 0.5581),
                                    Vec3(0.1147, 0.7626, 0.4109)};
  {
    namespace m = cfik::model::baxter_right;
    static_assert(m::spheres_compact::kSpheres == 5);
    const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQPaper));
    m::spheres_compact::Centres<double> p_BS;
    m::spheres_compact::centres(f, p_BS);
    for (int i = 0; i < 5; ++i) {
      expect_point(p_BS.col(i), right[static_cast<std::size_t>(i)], kTol4,
                   std::string("right ") + m::spheres_compact::kNames[static_cast<std::size_t>(i)]);
    }
  }
  {
    namespace m = cfik::model::baxter_left;
    static_assert(m::spheres_compact::kSpheres == 5);
    const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQPaper));
    m::spheres_compact::Centres<double> p_BS;
    m::spheres_compact::centres(f, p_BS);
    for (int i = 0; i < 5; ++i) {
      expect_point(p_BS.col(i), left[static_cast<std::size_t>(i)], kTol4,
                   std::string("left ") + m::spheres_compact::kNames[static_cast<std::size_t>(i)]);
    }
  }
}

// robots.md §2.4.
const std::vector<Row> kIiwa7 = {
    {"q = 0", kQZero, {0, 0, 1.266}, {0, 0, 0.74}, {0, 0, 1.14}},
    {"q_test", kQTest, {-0.598788, -0.297340, 0.815426}, {-0.183205, -0.056672, 0.691033}, {-0.538996, -0.236727, 0.722545}},
    {"q2 = pi/2", {0, kPi / 2, 0, 0, 0, 0, 0}, {0.926, 0, 0.340}, {0.400, 0, 0.340}, {0.800, 0, 0.340}},
    {"q4 = pi/2", {0, 0, 0, kPi / 2, 0, 0, 0}, {-0.526, 0, 0.740}, {0, 0, 0.740}, {-0.400, 0, 0.740}},
};
const std::vector<Row> kIiwa14 = {
    {"q = 0", kQZero, {0, 0, 1.306}, {0, 0, 0.78}, {0, 0, 1.18}},
    {"q_test", kQTest, {-0.607949, -0.300173, 0.852978}, {-0.192365, -0.059506, 0.728585}, {-0.548156, -0.239561, 0.760096}},
    {"q2 = pi/2", {0, kPi / 2, 0, 0, 0, 0, 0}, {0.946, 0, 0.360}, {0.420, 0, 0.360}, {0.820, 0, 0.360}},
};

Mat3 iiwa_R_base_flange_q_test() {
  Mat3 R;
  R << 0.734259, -0.485462, -0.474542,  //
      0.245536, 0.841605, -0.481053,    //
      0.632910, 0.236701, 0.737155;
  return R;
}

TEST(IiwaCheckValues, Iiwa7FlangeElbowWrist) {
  namespace m = cfik::model::iiwa7;
  for (const auto& row : kIiwa7) {
    check_row<m::Chain>(row, [](const auto& q, Mat4& X) { m::ee_pose(q, X); }, m::points::position<double>,
                        m::points::k_elbow, m::points::k_wrist);
  }
  const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQTest));
  expect_rotation(f.R_BE, iiwa_R_base_flange_q_test(), kTol6, "iiwa7 R_base_flange at q_test");
}

TEST(IiwaCheckValues, Iiwa14FlangeElbowWrist) {
  namespace m = cfik::model::iiwa14;
  for (const auto& row : kIiwa14) {
    check_row<m::Chain>(row, [](const auto& q, Mat4& X) { m::ee_pose(q, X); }, m::points::position<double>,
                        m::points::k_elbow, m::points::k_wrist);
  }
  const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQTest));
  expect_rotation(f.R_BE, iiwa_R_base_flange_q_test(), kTol6, "iiwa14 R_base_flange at q_test");
}

TEST(IiwaCheckValues, Iiwa7CompactSpheresAtQTest) {
  // robots.md §3.3(a), 4 decimals.
  namespace m = cfik::model::iiwa7;
  static_assert(m::spheres_compact::kSpheres == 7);
  const std::array<Vec3, 7> want = {Vec3(0, 0, 0.08),           Vec3(0, 0, 0.34),
                                    Vec3(-0.1008, -0.0312, 0.5331), Vec3(-0.1832, -0.0567, 0.6910),
                                    Vec3(-0.3433, -0.1377, 0.7052), Vec3(-0.5390, -0.2367, 0.7225),
                                    Vec3(-0.6054, -0.3041, 0.8257)};
  const auto f = cfik::test::frames_at<m::Chain>(to_q<m::Chain>(kQTest));
  m::spheres_compact::Centres<double> p_BS;
  m::spheres_compact::centres(f, p_BS);
  for (int i = 0; i < 7; ++i) {
    expect_point(p_BS.col(i), want[static_cast<std::size_t>(i)], kTol4,
                 std::string("iiwa7 ") + m::spheres_compact::kNames[static_cast<std::size_t>(i)]);
  }
}

TEST(ModelConstants, LimitsMatchRobotsMd) {
  // robots.md §1.4 and §2.3.
  namespace b = cfik::model::baxter_right;
  const std::array<double, 7> bax_max = {1.70167993878, 1.047, 3.05417993878, 2.618, 3.059, 2.094, 3.059};
  const std::array<double, 7> bax_min = {-1.70167993878, -2.147, -3.05417993878, -0.05, -3.059, -1.57079632679, -3.059};
  const std::array<double, 7> bax_v = {1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0};
  const std::array<double, 7> iiwa_deg = {170, 120, 170, 120, 170, 120, 175};
  const std::array<double, 7> iiwa7_vdeg = {98, 98, 100, 130, 140, 180, 180};
  const std::array<double, 7> iiwa14_vdeg = {85, 85, 100, 75, 130, 135, 135};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(b::kQMin[i], bax_min[i]) << i;
    EXPECT_EQ(b::kQMax[i], bax_max[i]) << i;
    EXPECT_EQ(b::kVMax[i], bax_v[i]) << i;
    EXPECT_EQ(cfik::model::baxter_left::kQMin[i], bax_min[i]) << i;
    EXPECT_EQ(cfik::model::baxter_left::kQMax[i], bax_max[i]) << i;
    EXPECT_NEAR(cfik::model::iiwa7::kQMax[i], iiwa_deg[i] * kPi / 180, 1e-12) << i;
    EXPECT_NEAR(cfik::model::iiwa7::kQMin[i], -iiwa_deg[i] * kPi / 180, 1e-12) << i;
    EXPECT_NEAR(cfik::model::iiwa14::kQMax[i], iiwa_deg[i] * kPi / 180, 1e-12) << i;
    EXPECT_NEAR(cfik::model::iiwa7::kVMax[i], iiwa7_vdeg[i] * kPi / 180, 1e-12) << i;
    EXPECT_NEAR(cfik::model::iiwa14::kVMax[i], iiwa14_vdeg[i] * kPi / 180, 1e-12) << i;
  }
}

}  // namespace
